"""Offline tuning on the fixture bag, its bad inputs, and live replay = offline estimates."""
import json
import shutil
import time
from pathlib import Path

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from scipy.spatial.transform import Rotation

from corridor_bringup.bag import RunBag
from corridor_bringup.bag_player import BagPlayer
from vp_attitude.bag_frames import load_frames
from vp_attitude.node import VpAttitudeNode
from vp_attitude.params import VpParams
from vp_attitude.tune import main, plane_stage, replay

FIXTURE = Path(__file__).resolve().parents[1] / "bags" / "fixtures" / "test_turn_320x240"
QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)


def test_tuner_finds_the_middle_band(tmp_path, capsys):
    """The seed's sequential scheme (§3.2) over the default vp_threshold grid."""
    thresholds = "0.0005,0.05,0.1,0.15,0.22,0.3,0.6"
    assert main([str(FIXTURE), "--set", f"vp_threshold={thresholds}", "--set", "method=sequential",
                 "--json", str(tmp_path / "t.json"), "--plot", str(tmp_path / "t.png"), "--jobs", "2"]) == 0
    out = json.loads((tmp_path / "t.json").read_text())
    rows = {r["params"]["vp_threshold"]: r for r in out["rows"]}
    assert sorted(rows) == [0.0005, 0.05, 0.1, 0.15, 0.22, 0.3, 0.6]
    frames = len(load_frames(FIXTURE))
    assert all(r["frames"] == frames for r in rows.values())
    # accepted frames = frames - rejected ones; failures also count accepted ones > 5 deg off
    assert all(r["failure_rate"] >= 1.0 - r["accepted"] / frames - 1e-12 for r in rows.values())
    best = out["best"]["params"]["vp_threshold"]
    assert 0.05 <= best <= 0.3
    lowest = rows[best]["failure_rate"]
    assert lowest <= 0.1
    assert rows[0.6]["failure_rate"] > lowest + 0.2          # too large: lines go to the wrong direction
    assert rows[0.0005]["failure_rate"] > lowest             # too small: too few lines per direction
    assert rows[best]["median_error_deg"] < 1.0
    assert (tmp_path / "t.png").stat().st_size > 10_000
    assert (tmp_path / "t_classification.png").stat().st_size > 10_000
    printed = capsys.readouterr().out
    assert "| vp_threshold |" in printed and f"best: vp_threshold={best}" in printed


def test_tuner_grid_over_two_parameters(tmp_path):
    """vp_threshold x method: the triad search holds where the sequential scheme loses frames."""
    assert main([str(FIXTURE), "--set", "vp_threshold=0.1,0.6", "--set", "method=triads,sequential",
                 "--json", str(tmp_path / "t.json"), "--jobs", "1"]) == 0
    rows = json.loads((tmp_path / "t.json").read_text())["rows"]
    assert [tuple(r["params"].values()) for r in rows] == [
        (0.1, "triads"), (0.1, "sequential"), (0.6, "triads"), (0.6, "sequential")]
    frames = rows[0]["frames"]
    assert rows[0]["accepted"] == rows[2]["accepted"] == frames and rows[2]["failure_rate"] == 0.0
    assert rows[3]["failure_rate"] > 0.3


def bag_with(tmp_path, topics):
    """A bag holding one message of each given contract topic (serialised by rosbags)."""
    from rosbags.typesys import Stores, get_typestore
    ts = get_typestore(Stores.ROS2_JAZZY)
    bag = RunBag(tmp_path / "partial")
    header = ts.types["std_msgs/msg/Header"](stamp=ts.types["builtin_interfaces/msg/Time"](sec=0, nanosec=0),
                                             frame_id="world")
    for topic in topics:
        if topic == "/clock":
            msg = ts.types["rosgraph_msgs/msg/Clock"](clock=header.stamp)
        else:
            msg = ts.types["sensor_msgs/msg/Image"](header=header, height=2, width=2, encoding="rgb8",
                                                    is_bigendian=0, step=6, data=np.zeros(12, np.uint8))
        bag.write(topic, ts.serialize_cdr(msg, bag.connections[topic].msgtype))
    bag.close()
    return tmp_path / "partial"


def test_bad_bags_are_clear_errors(tmp_path, capsys):
    assert main([str(tmp_path / "nope")]) == 1
    assert "no metadata.yaml" in capsys.readouterr().err
    assert main([str(bag_with(tmp_path, ["/clock"]))]) == 1
    assert "no /fisheye/image_raw messages" in capsys.readouterr().err
    shutil.rmtree(tmp_path / "partial")
    assert main([str(bag_with(tmp_path, ["/fisheye/image_raw"]))]) == 1
    assert "no /ground_truth/odom messages" in capsys.readouterr().err
    cut = tmp_path / "cut"
    shutil.copytree(FIXTURE, cut)
    mcap = cut / f"{FIXTURE.name}.mcap"
    mcap.write_bytes(mcap.read_bytes()[: mcap.stat().st_size // 2])
    assert main([str(cut)]) == 1
    assert "unreadable or truncated" in capsys.readouterr().err
    assert main([str(FIXTURE), "--set", "nonsense=1"]) == 1
    assert "not a vp_attitude parameter" in capsys.readouterr().err


def replay_live(ros, bag: Path) -> tuple[dict, list, BagPlayer]:
    """Play ``bag``'s /clock, /odom, CameraInfo and images into a vp_attitude_node, each image once
    the previous one is answered; the poses by stamp, the status stamps, and the player."""
    import rclpy

    ctx, executor, nodes = ros
    vision = VpAttitudeNode(context=ctx, parameter_overrides=[Parameter("use_sim_time", value=True)])
    sink = rclpy.create_node("sink", context=ctx)
    poses, statuses = {}, []

    def stamp(h):
        return h.stamp.sec * 10**9 + h.stamp.nanosec

    sink.create_subscription(PoseStamped, "/vp_attitude/pose", lambda m: poses.update({stamp(m.header): m}), QOS)
    sink.create_subscription(DiagnosticArray, "/vp_attitude/status", lambda m: statuses.append(stamp(m.header)), QOS)
    player = BagPlayer(bag, topics=["/clock", "/odom", "/fisheye/camera_info", "/fisheye/image_raw"],
                       rate=0.0, wait_for="/vp_attitude/status", context=ctx)
    for node in (vision, sink, player):
        executor.add_node(node)
        nodes.append(node)
    deadline = time.monotonic() + 10
    while player.count_subscribers("/fisheye/image_raw") < 1 and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    player.play(executor)
    player.spin_for(executor, 0.5)
    return poses, statuses, player


def test_live_replay_gives_the_offline_estimates(ros):
    frames = load_frames(FIXTURE)
    params = VpParams.load()
    offline = replay(frames, plane_stage(frames, params, None), params)

    poses, statuses, player = replay_live(ros, FIXTURE)

    assert statuses == [f.stamp_ns for f in frames] and player.reply_timeouts == 0
    accepted = {f.stamp_ns: r for f, r in zip(frames, offline) if r.accepted}
    assert sorted(poses) == sorted(accepted)
    for t, result in accepted.items():
        q = poses[t].pose.orientation
        live = Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix()
        np.testing.assert_allclose(live, result.R_cam_world, atol=1e-9)


def drifting_copy(tmp_path: Path, deg_per_min: float) -> Path:
    """The fixture bag with its /odom attitude turned about z by a yaw drift growing at
    ``deg_per_min`` (as the drifting navigation estimate drifts), and its declared yaw variance
    grown to match (at least 1 deg)."""
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    ts = get_typestore(Stores.ROS2_JAZZY)
    out = RunBag(tmp_path / "drifting")
    with AnyReader([FIXTURE], default_typestore=ts) as reader:
        for conn, _, raw in reader.messages():
            if conn.topic == "/odom":
                msg = reader.deserialize(raw, conn.msgtype)
                t_s = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
                drift = np.radians(deg_per_min * t_s / 60.0)
                q = msg.pose.pose.orientation
                turned = Rotation.from_euler("z", drift) * Rotation.from_quat([q.x, q.y, q.z, q.w])
                q.x, q.y, q.z, q.w = turned.as_quat()
                cov = np.zeros(36)
                cov[21] = cov[28] = np.radians(0.5) ** 2
                cov[35] = max(np.radians(1.0), drift) ** 2
                msg.pose.covariance = cov
                raw = ts.serialize_cdr(msg, conn.msgtype)
            out.write(conn.topic, raw)
    out.close()
    return tmp_path / "drifting"


def test_labels_hold_through_the_turn_on_a_drifting_odom(ros, tmp_path):
    """The fixture's 90-degree turn replayed with /odom drifting 20 deg/min in yaw (ten times the
    mems profile): every frame is answered, the estimates stay on the true axes."""
    truth = {f.stamp_ns: f.R_true for f in load_frames(FIXTURE)}
    poses, statuses, player = replay_live(ros, drifting_copy(tmp_path, 20.0))

    assert statuses == sorted(truth) and player.reply_timeouts == 0
    assert len(poses) >= 0.9 * len(truth)
    errors = []
    for t, pose in poses.items():
        q = pose.pose.orientation
        delta = Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix() @ truth[t].T
        errors.append(np.degrees(Rotation.from_matrix(delta).magnitude()))
    assert max(errors) < 2.0, sorted(errors)[-3:]
