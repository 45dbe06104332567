"""What a recorded run bag holds, decoded into arrays (no ROS: rosbags only)."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore
from scipy.spatial.transform import Rotation

from fisheye_camera.contract import (
    DIAGNOSTICS,
    GROUND_TRUTH,
    ODOM,
    PLANNER_STATUS,
    RENDER_STATUS,
    SETPOINT,
    SIMULATOR_STATUS,
    VP_POSE,
    VP_STATUS,
)
from fisheye_camera.messages import stamp_ns

ERROR_LEVEL = 2
NS = 1e9


@dataclass
class RunData:
    """What a run bag holds, as arrays (times in seconds of sim time)."""

    t: np.ndarray                 # (N,) ground-truth odometry stamps
    position: np.ndarray          # (N, 3) true base_link position in world
    R_world_base: np.ndarray      # (N, 3, 3) true attitude
    odom_t: np.ndarray            # (L,) /odom stamps
    odom_position: np.ndarray     # (L, 3) the vehicle's own estimate of its position
    odom_R_world_base: np.ndarray  # (L, 3, 3) and of its attitude
    setpoint_t: np.ndarray        # (M,)
    setpoint: np.ndarray          # (M, 3)
    vision_t: np.ndarray          # (K,) stamps of /vp_attitude/status
    vision_accepted: np.ndarray   # (K,) bool
    pose_t: np.ndarray            # (J,) stamps of accepted /vp_attitude/pose
    R_cam_world_est: np.ndarray   # (J, 3, 3)
    render_wall_s: float          # sum of per-frame POV-Ray time reported by render_node
    render_failures: int          # render_node frames reported as ERROR
    turn_position: np.ndarray | None
    mission_complete: bool
    crashed: bool                 # the simulator reported a crash on /diagnostics
    counts: dict[str, int]
    simulator: dict[str, str] = field(default_factory=dict)  # the simulator's last status values
    planner: dict[str, str] = field(default_factory=dict)    # the planner's last status values


def _pose_row(msg) -> tuple:
    p, q = msg.pose.pose.position, msg.pose.pose.orientation
    return stamp_ns(msg.header.stamp), p.x, p.y, p.z, q.x, q.y, q.z, q.w


class _Collector:
    """Accumulates the decoded messages of one bag."""

    def __init__(self) -> None:
        self.gt, self.odom, self.sp, self.status, self.poses = [], [], [], [], []
        self.render_s, self.render_failures = 0.0, 0
        self.turn, self.complete, self.crashed = None, False, False
        self.simulator: dict[str, str] = {}
        self.planner: dict[str, str] = {}

    def add(self, topic: str, msg) -> None:
        if topic == GROUND_TRUTH:
            self.gt.append(_pose_row(msg))
        elif topic == ODOM:
            self.odom.append(_pose_row(msg))
        elif topic == SETPOINT:
            p = msg.pose.position
            self.sp.append((stamp_ns(msg.header.stamp), p.x, p.y, p.z))
        elif topic == VP_STATUS:
            self.status.append((stamp_ns(msg.header.stamp), bool(msg.status) and msg.status[0].level == 0))
        elif topic == VP_POSE:
            q = msg.pose.orientation
            self.poses.append((stamp_ns(msg.header.stamp), q.x, q.y, q.z, q.w))
        else:
            for s in msg.status:
                self.add_status(s)

    def add_status(self, s) -> None:
        values = {kv.key: kv.value for kv in s.values}
        if s.name == RENDER_STATUS:
            self.render_s += float(values.get("render_wall_s", 0.0))
            self.render_failures += s.level == ERROR_LEVEL
        elif s.name == SIMULATOR_STATUS:
            self.simulator.update(values)
            self.crashed = self.crashed or s.level == ERROR_LEVEL
        elif s.name == PLANNER_STATUS:
            self.planner.update(values)
            self.complete = self.complete or s.message == "mission complete"
            if values.get("turn_position"):
                self.turn = np.array([float(v) for v in values["turn_position"].split()])


def _poses(rows: list[tuple]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(t s, position, R_world_base) sorted by stamp."""
    a = np.array(rows, dtype=float).reshape(-1, 8)
    a = a[np.argsort(a[:, 0], kind="stable")]
    R = Rotation.from_quat(a[:, 4:8]).as_matrix() if len(a) else np.zeros((0, 3, 3))
    return a[:, 0] / NS, a[:, 1:4], R


def read_run(bag: Path) -> RunData:
    """Decode the topics a summary needs; a clear error when the bag lacks them."""
    typestore = get_typestore(Stores.ROS2_JAZZY)
    c = _Collector()
    topics = (GROUND_TRUTH, ODOM, SETPOINT, VP_STATUS, VP_POSE, DIAGNOSTICS)
    with AnyReader([Path(bag)], default_typestore=typestore) as reader:
        counts = {conn.topic: conn.msgcount for conn in reader.connections}
        wanted = [conn for conn in reader.connections if conn.topic in topics]
        for conn, _, raw in reader.messages(connections=wanted):
            c.add(conn.topic, reader.deserialize(raw, conn.msgtype))
    if not c.gt:
        raise ValueError(f"{bag}: no {GROUND_TRUTH} messages: cannot summarise the run")
    t, position, R = _poses(c.gt)
    odom_t, odom_position, odom_R = _poses(c.odom)
    sp_a = np.array(c.sp).reshape(-1, 4)
    st_a = np.array(c.status, dtype=float).reshape(-1, 2)
    po_a = np.array(c.poses).reshape(-1, 5)
    return RunData(
        t=t, position=position, R_world_base=R, odom_t=odom_t, odom_position=odom_position, odom_R_world_base=odom_R,
        setpoint_t=sp_a[:, 0] / NS, setpoint=sp_a[:, 1:4],
        vision_t=st_a[:, 0] / NS, vision_accepted=st_a[:, 1].astype(bool),
        pose_t=po_a[:, 0] / NS,
        R_cam_world_est=Rotation.from_quat(po_a[:, 1:5]).as_matrix() if len(po_a) else np.zeros((0, 3, 3)),
        render_wall_s=c.render_s, render_failures=c.render_failures, turn_position=c.turn,
        mission_complete=c.complete, crashed=c.crashed, counts=counts, simulator=c.simulator, planner=c.planner)
