"""bag_player: publish a recorded bag's topics with their recorded stamps (docs/INTERFACES.md, "Bags").

`ros2 bag play` is missing with the pip wheels. Every message once, in log-time order, stamps
unchanged; /clock from the bag's time; --rate or as fast as possible; --topics; --remap;
--loop; --wait-for TOPIC gates each image on a reply stamped with the previous image's stamp;
--foxglove serves what is played to the Foxglove app (foxglove_node in this process).
"""
from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rosbags.highlevel import AnyReaderError
from rosbags.rosbag2 import ReaderError

from corridor_bringup.bag import CONTRACT_TOPICS
from corridor_bringup.foxglove_node import FoxgloveNode
from corridor_bringup.playback import Pacer, bag_topics, read_messages
from corridor_bringup.recorder_node import message_class
from fisheye_camera.contract import cdr_stamp_ns
from fisheye_camera.ros import QOS

# Keep-all on the player's side: replayed as fast as possible, nothing may be dropped before a
# reader takes it. Readers use the contract's profile.
PUB_QOS = QoSProfile(history=HistoryPolicy.KEEP_ALL, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.VOLATILE)


class BagPlayer(Node):
    """Publishes a bag's messages; the playing itself is `play()`, called by the owner."""

    def __init__(self, bag: Path, topics: list[str] | None = None, remap: dict[str, str] | None = None,
                 rate: float = 1.0, wait_for: str | None = None, wait_timeout_s: float = 10.0,
                 image_topic: str = "/fisheye/image_raw", **kwargs) -> None:
        super().__init__("bag_player", **kwargs)
        self.bag = Path(bag)
        available = bag_topics(self.bag)
        missing = [t for t in topics or [] if t not in available]
        if missing:
            raise ValueError(f"{self.bag}: no topic {', '.join(missing)} (it has {', '.join(sorted(available))})")
        self.topics = topics or sorted(t for t, (_, count) in available.items() if count)
        self.remap = remap or {}
        self.rate = rate
        self.image_topic = image_topic
        self.wait_timeout_s = wait_timeout_s
        self.pubs = {t: self.create_publisher(message_class(available[t][0]), self.remap.get(t, t), PUB_QOS)
                     for t in self.topics}
        self.clock_pub = None
        if "/clock" not in self.topics:
            self.clock_pub = self.create_publisher(message_class("rosgraph_msgs/msg/Clock"), "/clock", PUB_QOS)
        self.replies: set[int] = set()
        self.wait_for = wait_for
        if wait_for:
            reply_type = CONTRACT_TOPICS.get(wait_for) or available.get(wait_for, (None,))[0]
            if reply_type is None:
                raise ValueError(f"--wait-for {wait_for}: unknown type (not a contract topic, not in the bag)")
            self.create_subscription(message_class(reply_type), wait_for,
                                     lambda raw: self.replies.add(cdr_stamp_ns(raw)), QOS, raw=True)
        self.published = dict.fromkeys(self.topics, 0)
        self.reply_timeouts = 0

    def play(self, executor, loop: bool = False) -> None:
        """Publish every selected message once (each pass with --loop), spinning `executor`."""
        while True:
            self._play_once(executor)
            if not loop:
                return

    def _play_once(self, executor) -> None:
        pacer = Pacer(self.rate)
        pending_image: int | None = None
        last_clock = None
        for msg in read_messages(self.bag, self.topics):
            if msg.topic == self.image_topic and self.wait_for and pending_image is not None:
                pacer.shift(self._wait_reply(executor, pending_image))
            self.spin_for(executor, pacer.delay_s(msg.log_ns, time.monotonic()))
            if self.clock_pub is not None and msg.log_ns != last_clock:
                self._publish_clock(msg.log_ns)
                last_clock = msg.log_ns
            self.pubs[msg.topic].publish(msg.data)
            self.published[msg.topic] += 1
            if msg.topic == self.image_topic:
                pending_image = cdr_stamp_ns(msg.data)
        if self.wait_for and pending_image is not None:
            self._wait_reply(executor, pending_image)

    def _publish_clock(self, log_ns: int) -> None:
        clock = message_class("rosgraph_msgs/msg/Clock")()
        clock.clock.sec, clock.clock.nanosec = divmod(log_ns, 1_000_000_000)
        self.clock_pub.publish(clock)

    def _wait_reply(self, executor, stamp_ns: int) -> float:
        """Spin until a reply stamped `stamp_ns` arrived (or the timeout); the seconds waited."""
        start = time.monotonic()
        while stamp_ns not in self.replies and time.monotonic() - start < self.wait_timeout_s:
            executor.spin_once(timeout_sec=0.01)
        if stamp_ns not in self.replies:
            self.reply_timeouts += 1
            self.get_logger().warning(f"no reply on {self.wait_for} for the image stamped {stamp_ns * 1e-9:.3f} s")
        self.replies.discard(stamp_ns)
        return time.monotonic() - start

    @staticmethod
    def spin_for(executor, seconds: float) -> None:
        end = time.monotonic() + seconds
        executor.spin_once(timeout_sec=0)
        while (left := end - time.monotonic()) > 0:
            executor.spin_once(timeout_sec=min(left, 0.05))


def parse_remap(items: list[str]) -> dict[str, str]:
    out = {}
    for item in items:
        src, sep, dst = item.partition(":=")
        if not sep or not src or not dst:
            raise ValueError(f"--remap {item!r}: expected FROM:=TO")
        out[src] = dst
    return out


def run_scene(bag: Path, scene: str | None) -> str:
    """``scene``, or the scene of the run's summary.json."""
    summary = Path(bag) / "summary.json"
    if scene:
        return scene
    if not summary.exists():
        raise ValueError(f"--foxglove: {bag} has no summary.json; give --scene")
    return json.loads(summary.read_text())["scene"]


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    parser = argparse.ArgumentParser(prog="bag_player", description=__doc__.splitlines()[0])
    parser.add_argument("bag", type=Path)
    parser.add_argument("--rate", type=float, default=1.0, help="rate factor (default 1.0)")
    parser.add_argument("--fast", action="store_true", help="as fast as possible")
    parser.add_argument("--topics", nargs="+", help="topics to play (default: all)")
    parser.add_argument("--remap", nargs="+", default=[], metavar="FROM:=TO")
    parser.add_argument("--loop", action="store_true")
    parser.add_argument("--wait-for", metavar="TOPIC", help="gate each image on a reply stamped like the last one")
    parser.add_argument("--wait-timeout", type=float, default=10.0, help="seconds to wait for a reply")
    parser.add_argument("--image-topic", default="/fisheye/image_raw")
    parser.add_argument("--delay", type=float, default=1.0, help="seconds before playing (discovery)")
    parser.add_argument("--foxglove", action="store_true", help="serve the played run on the Foxglove WebSocket")
    parser.add_argument("--scene", help="with --foxglove: the run's scene (default: from its summary.json)")
    args, ros_args = parser.parse_known_args(argv)
    try:
        remap = parse_remap(args.remap)
        rclpy.init(args=ros_args)
        player = BagPlayer(args.bag, args.topics, remap, 0.0 if args.fast else args.rate, args.wait_for,
                           args.wait_timeout, args.image_topic)
        nodes = [player]
        if args.foxglove:
            nodes.append(FoxgloveNode(parameter_overrides=[Parameter("scene", value=run_scene(args.bag, args.scene))]))
    except (ValueError, OSError, AnyReaderError, ReaderError) as e:
        print(f"error: {e}", file=sys.stderr)
        rclpy.try_shutdown()
        return 1
    executor = SingleThreadedExecutor()
    for node in nodes:
        executor.add_node(node)
    try:
        player.spin_for(executor, args.delay)
        player.play(executor, loop=args.loop)
        counts = ", ".join(f"{t} {n}" for t, n in player.published.items())
        player.get_logger().info(f"played {args.bag}: {counts}; reply timeouts {player.reply_timeouts}")
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (AnyReaderError, ReaderError) as e:
        print(f"error: {args.bag}: {e}", file=sys.stderr)
        return 1
    finally:
        executor.shutdown()
        for node in nodes:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0
