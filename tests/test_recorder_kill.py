"""recorder_node as its own process: SIGINT finalises the bag, SIGKILL still leaves it readable."""
import signal
import subprocess
import time
from pathlib import Path

import numpy as np
import rclpy
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore
from sensor_msgs.msg import Image

RUN_NODE = Path(__file__).resolve().parents[1] / "scripts" / "run_node.sh"
QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)


def record(ros, bag, frames: int, stop_signal: int) -> None:
    ctx, executor, nodes = ros
    proc = subprocess.Popen([str(RUN_NODE), "corridor_bringup", "recorder_node", "--ros-args",
                             "-p", f"bag_path:={bag}"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    node = rclpy.create_node("image_source", context=ctx)
    nodes.append(node)
    pub = node.create_publisher(Image, "/fisheye/image_raw", QOS)
    deadline = time.monotonic() + 30
    while pub.get_subscription_count() == 0:
        assert time.monotonic() < deadline, "recorder never subscribed"
        time.sleep(0.05)
    time.sleep(0.5)
    rng = np.random.default_rng(0)
    for k in range(frames):
        msg = Image(height=240, width=320, encoding="rgb8", step=960)
        msg.header.stamp.sec = k
        msg.header.frame_id = "fisheye_optical_frame"
        msg.data = rng.integers(0, 255, 320 * 240 * 3, dtype=np.uint8).tobytes()
        pub.publish(msg)
        time.sleep(0.03)
    time.sleep(1.0)
    proc.send_signal(stop_signal)
    proc.wait(timeout=30)
    return proc


def images_in(bag) -> list[int]:
    with AnyReader([bag], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        conns = [c for c in reader.connections if c.topic == "/fisheye/image_raw"]
        return [t for _, t, _ in reader.messages(connections=conns)]


def test_sigint_finalises_the_bag_with_every_message(ros, tmp_path):
    proc = record(ros, tmp_path / "run", 20, signal.SIGINT)
    assert proc.returncode == 0, proc.stdout.read().decode()
    assert images_in(tmp_path / "run") == [k * 10**9 for k in range(20)]


def test_sigkill_leaves_a_bag_readable_up_to_its_last_chunk(ros, tmp_path):
    proc = record(ros, tmp_path / "run", 22, signal.SIGKILL)
    assert proc.returncode == -signal.SIGKILL
    stamps = images_in(tmp_path / "run")
    # Chunks close at 1 MiB (every 5 of these images): all but the last open chunk survive.
    assert 16 <= len(stamps) < 22
    assert stamps == [k * 10**9 for k in range(len(stamps))]
