"""A recorded bag carries the scene for Foxglove: a MarkerArray on the latched /scene/markers,
frame world, a CUBE marker per wall (and per floor, door and window), read with the mcap reader."""
import asyncio
import json
import socket
import subprocess
import sys
import time
from collections import Counter

import numpy as np
import pytest
import rclpy
import yaml
from foxglove_client import Decoder, collect, double
from mcap.reader import make_reader
from rclpy.parameter import Parameter
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

from corridor_bringup.bag import RunBag
from corridor_bringup.recorder_node import RecorderNode
from corridor_world.boxes import scene_boxes
from corridor_world.scene import load_scene
from fisheye_camera.contract import FOXGLOVE_SCENE, FOXGLOVE_TF, GROUND_TRUTH, SCENE_MARKERS

TS = get_typestore(Stores.ROS2_JAZZY)
CUBE = 1


@pytest.fixture
def recorded(tmp_path):
    """A bag recorded on test_turn (no traffic: the markers are written at the start)."""
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = RecorderNode(context=ctx, parameter_overrides=[Parameter("bag_path", value=str(tmp_path / "run")),
                                                          Parameter("scene", value="test_turn")])
    node.close()
    node.destroy_node()
    rclpy.shutdown(context=ctx)
    return tmp_path / "run"


def test_the_bag_has_one_marker_per_wall_on_a_latched_topic(recorded):
    with open(recorded / "run.mcap", "rb") as f:
        found = [(schema, channel, TS.deserialize_cdr(message.data, schema.name))
                 for schema, channel, message in make_reader(f).iter_messages(topics=[SCENE_MARKERS])]
    assert len(found) == 1
    schema, channel, markers = found[0]
    assert (schema.name, schema.encoding, channel.message_encoding) == (
        "visualization_msgs/msg/MarkerArray", "ros2msg", "cdr")
    qos = yaml.safe_load(channel.metadata["offered_qos_profiles"])
    assert [q["durability"] for q in qos] == ["transient_local"] and [q["depth"] for q in qos] == [1]

    scene = load_scene("test_turn")
    walls = scene.wall_segments()
    assert Counter(m.ns for m in markers.markers) == {"wall": len(walls), "floor": 2, "door": 2, "window": 3}
    assert len(walls) == 6 and len(markers.markers) == len(scene_boxes(scene))
    assert {m.header.frame_id for m in markers.markers} == {"world"}
    assert {m.type for m in markers.markers} == {CUBE}
    wall_markers = [m for m in markers.markers if m.ns == "wall"]
    assert sorted(m.id for m in wall_markers) == list(range(len(walls)))
    # Each wall marker spans its wall segment: its length along the segment, centred 5 cm behind it.
    lengths = sorted(round(float(((b - a) ** 2).sum() ** 0.5), 6) for a, b in walls)
    assert sorted(round(m.scale.x, 6) for m in wall_markers) == lengths == [2.4, 2.4, 4.8, 5.6, 7.2, 8.0]
    assert all(m.scale.y == pytest.approx(0.10) and m.scale.z == pytest.approx(scene.height) for m in wall_markers)
    for m in wall_markers:
        assert scene.wall_clearance([m.pose.position.x, m.pose.position.y]) == pytest.approx(-0.05, abs=1e-9)

    with AnyReader([recorded], default_typestore=TS) as reader:
        counts = {c.topic: c.msgcount for c in reader.connections}
    assert counts[SCENE_MARKERS] == 1


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def odometry(t_ns: int, x: float) -> bytes:
    Time, Header = TS.types["builtin_interfaces/msg/Time"], TS.types["std_msgs/msg/Header"]
    zero = TS.types["geometry_msgs/msg/Vector3"](x=0.0, y=0.0, z=0.0)
    msg = TS.types["nav_msgs/msg/Odometry"](
        header=Header(stamp=Time(sec=t_ns // 10**9, nanosec=t_ns % 10**9), frame_id="world"),
        child_frame_id="base_link",
        pose=TS.types["geometry_msgs/msg/PoseWithCovariance"](
            pose=TS.types["geometry_msgs/msg/Pose"](position=TS.types["geometry_msgs/msg/Point"](x=x, y=0.0, z=1.5),
                                                    orientation=TS.types["geometry_msgs/msg/Quaternion"](
                                                        x=0.0, y=0.0, z=0.0, w=1.0)),
            covariance=np.zeros(36)),
        twist=TS.types["geometry_msgs/msg/TwistWithCovariance"](
            twist=TS.types["geometry_msgs/msg/Twist"](linear=zero, angular=zero), covariance=np.zeros(36)))
    return TS.serialize_cdr(msg, "nav_msgs/msg/Odometry")


async def _connect_and_collect(url: str) -> dict:
    deadline = time.monotonic() + 30
    while True:
        try:
            return await collect(url, {FOXGLOVE_SCENE, FOXGLOVE_TF}, {FOXGLOVE_SCENE: 1, FOXGLOVE_TF: 4},
                                 lambda: None, timeout_s=30.0)
        except OSError:
            if time.monotonic() > deadline:
                raise
            await asyncio.sleep(0.1)


def decode(got: dict, type_name: str, data: bytes) -> dict:
    """A protobuf message of ``got``'s advertised channels."""
    decoder = Decoder()
    for c in got["channels"].values():
        if c["encoding"] == "protobuf":
            decoder.add(c["schema"])
    return decoder.decode(type_name, data)


def test_bag_player_serves_a_recorded_run_to_the_live_view(tmp_path):
    """bag_player --foxglove: the scene of the run's summary.json and the played truth as frames."""
    bag = RunBag(tmp_path / "run")
    for k in range(20):
        bag.write(GROUND_TRUTH, odometry(k * 10**7, 1.0 + 0.01 * k))
    bag.close()
    (tmp_path / "run" / "summary.json").write_text(json.dumps({"scene": "test_turn"}))
    port = free_port()
    player = subprocess.Popen(
        [sys.executable, "-c", "import sys; from corridor_bringup.bag_player import main; sys.exit(main())",
         str(tmp_path / "run"), "--foxglove", "--delay", "3", "--rate", "0.2", "--ros-args", "-p", f"port:={port}"],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        got = asyncio.run(_connect_and_collect(f"ws://127.0.0.1:{port}"))
        assert player.wait(timeout=60) == 0
    finally:
        player.kill()
    update = decode(got, "foxglove.SceneUpdate", got["messages"][FOXGLOVE_SCENE][0])
    assert {e["id"][0].decode(): len(e["cubes"]) for e in update["entities"]}["scene/wall"] == 6
    # 20 odometry messages at 100 Hz: the 0.05 s sampling shows t = 0, 0.05, 0.10, 0.15 s.
    xs = []
    for raw in got["messages"][FOXGLOVE_TF]:
        tf = decode(got, "foxglove.FrameTransforms", raw)["transforms"][0]
        xs.append(double(tf["translation"][0]["x"][0]))
    assert xs == pytest.approx([1.0, 1.05, 1.10, 1.15])
