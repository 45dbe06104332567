"""foxglove_node with the renderer and the vision on test_turn at 320x240: a real WebSocket
client (foxglove.sdk.v1, the SDK's name of foxglove.websocket.v1) gets the server info and
the advertisements, subscribes, and decodes the scene, both images, the frames and the status."""
import asyncio
import json
import threading
import time
from pathlib import Path

import cv2
import numpy as np
import pytest
import rclpy
from foxglove_client import Decoder, collect, double
from nav_msgs.msg import Odometry
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter

from corridor_bringup.foxglove_node import FoxgloveNode
from corridor_bringup.run_options import NODES, parse, parse_params
from corridor_world.boxes import scene_boxes
from corridor_world.scene import load_scene
from fisheye_camera import contract
from fisheye_camera.ros import QOS
from fisheye_render.node import RenderNode
from vp_attitude.node import VpAttitudeNode

REPO = Path(__file__).resolve().parents[3]
WIDTH, HEIGHT = 320, 240
POSITION = (2.0, 0.3, 1.5)
IMAGES = tuple(contract.FOXGLOVE_IMAGES.values())
WANTED = {contract.FOXGLOVE_SCENE: 1, IMAGES[0]: 1, IMAGES[1]: 1, contract.FOXGLOVE_TF: 2,
          contract.VP_STATUS: 1, contract.FOXGLOVE_LATERAL_DEVIATION: 1, contract.FOXGLOVE_TRUTH_PATH: 1}


def odometry(t_ns: int) -> Odometry:
    msg = Odometry(child_frame_id="base_link")
    msg.header.frame_id = "world"
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(t_ns, 10**9)
    msg.pose.pose.position.x, msg.pose.pose.position.y, msg.pose.pose.position.z = POSITION
    msg.pose.pose.orientation.w = 1.0
    return msg


@pytest.fixture
def live(ros_context):
    """The three nodes spinning in a thread; a driver that publishes one vision instant."""
    ctx = ros_context
    fox = FoxgloveNode(context=ctx, parameter_overrides=[Parameter("scene", value="test_turn"),
                                                          Parameter("port", value=0)])
    render = RenderNode(context=ctx, parameter_overrides=[Parameter("scene", value="test_turn"),
                                                          Parameter("width", value=WIDTH),
                                                          Parameter("height", value=HEIGHT)])
    vision = VpAttitudeNode(context=ctx)
    driver = rclpy.create_node("driver", context=ctx)
    pubs = [driver.create_publisher(Odometry, t, QOS) for t in (contract.GROUND_TRUTH, contract.ODOM)]
    executor = SingleThreadedExecutor(context=ctx)
    nodes = (fox, render, vision, driver)
    for node in nodes:
        executor.add_node(node)
    stop = threading.Event()

    def spin() -> None:
        while not stop.is_set():
            executor.spin_once(timeout_sec=0.05)

    spinner = threading.Thread(target=spin)
    spinner.start()

    def publish_vision_instant() -> None:
        view = fox.view
        channels = [*view.images.values(), view.tf, view.status]
        deadline = time.monotonic() + 10.0
        while not all(c.has_sinks() for c in channels) and time.monotonic() < deadline:
            time.sleep(0.01)
        while sum(p.get_subscription_count() for p in pubs) < 4 and time.monotonic() < deadline:
            time.sleep(0.01)  # render, vision (/odom) and the view's two
        for pub in pubs:
            pub.publish(odometry(0))

    yield fox, publish_vision_instant
    stop.set()
    spinner.join()
    executor.shutdown()
    for node in nodes:
        node.destroy_node()


@pytest.fixture
def ros_context():
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    yield ctx
    rclpy.shutdown(context=ctx)


def test_a_websocket_client_sees_the_scene_the_images_and_the_frames(live):
    fox, publish = live
    url = f"ws://127.0.0.1:{fox.view.server.port}"
    got = asyncio.run(collect(url, set(WANTED), WANTED, publish, timeout_s=60.0))
    assert got["subprotocol"] == "foxglove.sdk.v1"
    assert got["info"]["op"] == "serverInfo" and got["info"]["name"] == "corridor fisheye"
    assert "time" in got["info"]["capabilities"]
    by_topic = {c["topic"]: c for c in got["channels"].values()}
    assert {t: by_topic[t]["schemaName"] for t in (*IMAGES, contract.FOXGLOVE_SCENE)} == {
        IMAGES[0]: "foxglove.CompressedImage", IMAGES[1]: "foxglove.CompressedImage",
        contract.FOXGLOVE_SCENE: "foxglove.SceneUpdate"}
    assert got["subscribed"] == set(WANTED)
    messages = got["messages"]
    assert {t: len(messages[t]) >= n for t, n in WANTED.items()} == dict.fromkeys(WANTED, True)
    decoder = Decoder()
    for c in got["channels"].values():
        if c["encoding"] == "protobuf":
            decoder.add(c["schema"])

    # The scene, once: a box per wall segment of test_turn (6), its 2 floors, 2 doors and 3 windows.
    assert len(messages[contract.FOXGLOVE_SCENE]) == 1
    update = decoder.decode("foxglove.SceneUpdate", messages[contract.FOXGLOVE_SCENE][0])
    cubes = {e["id"][0].decode(): len(e["cubes"]) for e in update["entities"]}
    scene = load_scene("test_turn")
    assert cubes == {"scene/wall": len(scene.wall_segments()), "scene/floor": 2, "scene/door": 2, "scene/window": 3}
    assert cubes["scene/wall"] == 6 and sum(cubes.values()) == len(scene_boxes(scene)) == 13

    # Both images: JPEG at the rendered size, stamped at the vision instant t_0 = 0.
    for topic in IMAGES:
        image = decoder.decode("foxglove.CompressedImage", messages[topic][0])
        assert image["format"] == [b"jpeg"]
        pixels = cv2.imdecode(np.frombuffer(image["data"][0], np.uint8), cv2.IMREAD_COLOR)
        assert pixels.shape == (HEIGHT, WIDTH, 3), topic
        assert pixels.max() > 50, topic  # a lit corridor, not a black frame

    # The truth and the estimate as two frame trees; the body at the published position.
    frames = {}
    for raw in messages[contract.FOXGLOVE_TF]:
        for tf in decoder.decode("foxglove.FrameTransforms", raw)["transforms"]:
            frames[tf["child_frame_id"][0].decode()] = (tf["parent_frame_id"][0].decode(), tf["translation"][0])
    assert {k: v[0] for k, v in frames.items()} == {
        "base_link": "world", "fisheye_optical_frame": "base_link",
        "odom_base_link": "world", "odom_fisheye_optical_frame": "odom_base_link"}
    for child in ("base_link", "odom_base_link"):
        t = frames[child][1]
        assert [double(t[k][0]) for k in ("x", "y", "z")] == pytest.approx(POSITION, abs=1e-9)
    mount = frames["fisheye_optical_frame"][1]
    assert double(mount["z"][0]) == pytest.approx(-0.10, abs=1e-9) and mount["x"] == [] and mount["y"] == []

    status = decoder.decode("foxglove.Log", messages[contract.VP_STATUS][0])
    assert status["message"][0].decode().split(":")[0] in ("accepted", "rejected")
    assert json.loads(messages[contract.FOXGLOVE_LATERAL_DEVIATION][0]) == {"value": pytest.approx(0.3, abs=1e-9)}
    path = decoder.decode("foxglove.PosesInFrame", messages[contract.FOXGLOVE_TRUTH_PATH][0])
    assert path["frame_id"] == [b"world"] and len(path["poses"]) == 1


def test_sim_foxglove_starts_the_view_with_the_recorder_and_the_simulator_last():
    with_view = [exe for exe, _ in parse(["--run-node", "run_node.sh", "--foxglove"]).nodes()]
    assert with_view == ["recorder_node", "foxglove_node", "planner_node", "vp_attitude_node", "render_node",
                         "dynamics_node"]
    assert parse(["--run-node", "run_node.sh"]).nodes() == NODES
    assert parse_params(["foxglove_node:port:=9000"]) == {"foxglove_node": {"port": "9000"}}


def test_the_layout_shows_the_view_channels_and_the_bag_topics():
    layout = json.loads((REPO / "docs" / "foxglove_layout.json").read_text())
    panels = layout["configById"]
    images = {c["imageMode"]["imageTopic"] for k, c in panels.items() if k.startswith("Image!")}
    assert images == set(contract.FOXGLOVE_IMAGES.values())
    plotted = {p["value"].split(".")[0] for k, c in panels.items() if k.startswith("Plot!") for p in c["paths"]}
    assert plotted == {contract.FOXGLOVE_ATTITUDE_ERROR, contract.FOXGLOVE_LATERAL_DEVIATION}
    assert panels["RosOut!vision_status"]["topicToRender"] == contract.VP_STATUS
    shown = {t for t, s in panels["3D!corridor"]["topics"].items() if s["visible"]}
    assert shown == {contract.FOXGLOVE_SCENE, contract.SCENE_MARKERS, contract.FOXGLOVE_TRUTH_PATH,
                     contract.FOXGLOVE_ODOM_PATH, contract.FOXGLOVE_SETPOINT_PATH, contract.SETPOINT,
                     contract.GROUND_TRUTH, contract.ODOM}
    # Every panel of configById is placed in the mosaic, once.
    def leaves(node):
        return [node] if isinstance(node, str) else leaves(node["first"]) + leaves(node["second"])
    assert sorted(leaves(layout["layout"])) == sorted(panels)
