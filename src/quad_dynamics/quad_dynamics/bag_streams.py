"""A recorded flight's navigation streams, read from its bag (rosbags, no ROS): the sensors'
period means, the vision's measurements, /odom with its covariances, the ground truth and
the simulator's last status."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

from fisheye_camera import contract

from .imu import PeriodSample
from .measurements import VisionAttitude, VisionCorridor
from .vision_inputs import period_sample, stamp_of, vision_attitude, vision_corridor

TOPICS = (contract.IMU, contract.FLOW, contract.RANGE_DOWN, contract.VP_POSE_COV, contract.VP_CORRIDOR,
          contract.ODOM, contract.GROUND_TRUTH, contract.DIAGNOSTICS)


@dataclass
class OdomRecord:
    """One /odom message: position, orientation (x, y, z, w), twist (linear, angular) and the two
    6x6 covariances."""

    position: tuple[float, float, float]
    orientation: tuple[float, float, float, float]
    twist: tuple[float, ...]
    pose_cov: np.ndarray
    twist_cov: np.ndarray

    def same(self, other: OdomRecord) -> bool:
        """Bit for bit the same message content."""
        return (self.position == other.position and self.orientation == other.orientation
                and self.twist == other.twist and np.array_equal(self.pose_cov, other.pose_cov)
                and np.array_equal(self.twist_cov, other.twist_cov))


@dataclass
class NavigationLog:
    """What the replay and the navigation's error tables need from a bag."""

    samples: list[PeriodSample]
    vision: list[VisionAttitude | VisionCorridor]
    odom: dict[int, OdomRecord]
    truth_t: np.ndarray                  # (N,) ns
    truth_position: np.ndarray           # (N, 3)
    truth_q: np.ndarray                  # (N, 4) x, y, z, w
    corridor_frames: list[tuple[int, str]]  # (stamp, frame id) of every corridor pose
    simulator: dict[str, str] = field(default_factory=dict)


def _odom(msg) -> OdomRecord:
    p, q = msg.pose.pose.position, msg.pose.pose.orientation
    v, w = msg.twist.twist.linear, msg.twist.twist.angular
    cov = np.asarray(msg.pose.covariance, dtype=float).reshape(6, 6)
    return OdomRecord((p.x, p.y, p.z), (q.x, q.y, q.z, q.w), (v.x, v.y, v.z, w.x, w.y, w.z), cov,
                      np.asarray(msg.twist.covariance, dtype=float).reshape(6, 6))


def read_navigation(bag: Path | str) -> NavigationLog:
    """Decode the bag's navigation streams; a clear error if it has no sensor streams."""
    imu, flow, rng, vision, odom, truth, frames, sim = {}, {}, {}, [], {}, [], [], {}
    with AnyReader([Path(bag)], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        wanted = [c for c in reader.connections if c.topic in TOPICS]
        for conn, _, raw in reader.messages(connections=wanted):
            msg = reader.deserialize(raw, conn.msgtype)
            topic = conn.topic
            if topic in (contract.IMU, contract.FLOW, contract.RANGE_DOWN):
                {contract.IMU: imu, contract.FLOW: flow, contract.RANGE_DOWN: rng}[topic][stamp_of(msg)] = msg
            elif topic == contract.VP_POSE_COV:
                vision.append(vision_attitude(msg))
            elif topic == contract.VP_CORRIDOR:
                frames.append((stamp_of(msg), msg.header.frame_id))
                m = vision_corridor(msg)
                if m is not None:
                    vision.append(m)
            elif topic == contract.ODOM:
                odom[stamp_of(msg)] = _odom(msg)
            elif topic == contract.GROUND_TRUTH:
                p, q = msg.pose.pose.position, msg.pose.pose.orientation
                truth.append((stamp_of(msg), p.x, p.y, p.z, q.x, q.y, q.z, q.w))
            else:
                for s in msg.status:
                    if s.name == contract.SIMULATOR_STATUS:
                        sim.update({kv.key: kv.value for kv in s.values})
    if not imu:
        raise ValueError(f"{bag}: no {contract.IMU} messages (a bag recorded before the sensor streams, "
                         "or with the 'ideal' profile): nothing to replay")
    stamps = sorted(set(imu) & set(flow) & set(rng))
    samples = [period_sample(imu[t], flow[t], rng[t]) for t in stamps]
    vision.sort(key=lambda m: (m.t_ns, 0 if isinstance(m, VisionAttitude) else 1))
    tr = np.array(sorted(truth), dtype=float).reshape(-1, 8)
    return NavigationLog(samples, vision, odom, tr[:, 0].astype(np.int64), tr[:, 1:4], tr[:, 4:8], sorted(frames), sim)
