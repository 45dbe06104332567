"""A bag shaped as a real T265's (mono8 848x800 through its published calibration, a realistic
sensor, the driver's topic names): the vision node and the tuner run on it through remapped
topics, and give the estimates of the live run that recorded it."""
import json
import time
from pathlib import Path

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rosbags.highlevel import AnyReader
from scipy.spatial.transform import Rotation

from corridor_bringup.bag_player import BagPlayer
from vp_attitude.bag_frames import Topics, load_frames
from vp_attitude.node import VpAttitudeNode
from vp_attitude.tune import main

FIXTURE = Path(__file__).resolve().parents[1] / "bags" / "fixtures" / "t265_test_turn_mono8"
DRIVER = Topics(image="/camera/fisheye1/image_raw", camera_info="/camera/fisheye1/camera_info",
                odom="/camera/odom/sample")
REMAP = ["--ros-args", "-r", f"/fisheye/image_raw:={DRIVER.image}", "-r", f"/fisheye/camera_info:={DRIVER.camera_info}",
         "-r", f"/odom:={DRIVER.odom}"]
QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)


def _stamp(h) -> int:
    return h.stamp.sec * 10**9 + h.stamp.nanosec


def recorded_poses() -> dict[int, np.ndarray]:
    """The live run's /vp_attitude/pose, by stamp."""
    out = {}
    with AnyReader([FIXTURE]) as reader:
        conns = [c for c in reader.connections if c.topic == "/vp_attitude/pose"]
        for conn, _, raw in reader.messages(connections=conns):
            msg = reader.deserialize(raw, conn.msgtype)
            q = msg.pose.orientation
            out[_stamp(msg.header)] = Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix()
    return out


def replay_remapped(ros, topics: list[str]) -> tuple[dict, list, BagPlayer]:
    """The fixture's driver topics played into a vp_attitude_node remapped onto them."""
    import rclpy

    ctx, executor, nodes = ros
    vision = VpAttitudeNode(context=ctx, cli_args=REMAP, parameter_overrides=[Parameter("use_sim_time", value=True)])
    sink = rclpy.create_node("sink", context=ctx)
    poses, statuses = {}, []
    sink.create_subscription(PoseStamped, "/vp_attitude/pose", lambda m: poses.update({_stamp(m.header): m}), QOS)
    sink.create_subscription(DiagnosticArray, "/vp_attitude/status",
                             lambda m: statuses.append((_stamp(m.header), m.status[0].message)), QOS)
    player = BagPlayer(FIXTURE, topics=topics, rate=0.0, wait_for="/vp_attitude/status", image_topic=DRIVER.image,
                       context=ctx)
    for node in (vision, sink, player):
        executor.add_node(node)
        nodes.append(node)
    deadline = time.monotonic() + 10
    while player.count_subscribers(DRIVER.image) < 1 and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    player.play(executor)
    player.spin_for(executor, 0.5)
    return poses, statuses, player


def test_remapped_replay_gives_the_live_estimates(ros):
    live = recorded_poses()
    assert len(live) == 6
    poses, statuses, player = replay_remapped(ros, ["/clock", DRIVER.odom, DRIVER.camera_info, DRIVER.image])
    assert [m for _, m in statuses] == ["accepted"] * 6 and player.reply_timeouts == 0
    assert sorted(poses) == sorted(live)
    for t, R in live.items():
        q = poses[t].pose.orientation
        np.testing.assert_allclose(Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix(), R, atol=1e-9)


def test_without_odometry_the_prediction_falls_back(ros):
    truth = {f.stamp_ns: f.R_true for f in load_frames(FIXTURE, DRIVER)}
    poses, statuses, player = replay_remapped(ros, ["/clock", DRIVER.camera_info, DRIVER.image])
    assert len(statuses) == 6 and player.reply_timeouts == 0
    assert len(poses) >= 5
    for t, pose in poses.items():
        q = pose.pose.orientation
        delta = Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix() @ truth[t].T
        assert np.degrees(Rotation.from_matrix(delta).magnitude()) < 0.5


def test_tuner_reads_the_driver_topics(tmp_path):
    assert main([str(FIXTURE), "--image-topic", DRIVER.image, "--camera-info-topic", DRIVER.camera_info,
                 "--odom-topic", DRIVER.odom, "--set", "vp_threshold=0.05,0.1", "--json", str(tmp_path / "t.json"),
                 "--jobs", "1"]) == 0
    rows = json.loads((tmp_path / "t.json").read_text())["rows"]
    assert [r["frames"] for r in rows] == [6, 6]
    assert all(r["failure_rate"] == 0.0 and r["median_error_deg"] < 0.2 for r in rows)
    assert main([str(FIXTURE)]) == 1   # the contract's names are not in this bag
