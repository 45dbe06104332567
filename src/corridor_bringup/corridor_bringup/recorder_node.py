"""recorder_node: every contract topic, as raw CDR, into a run bag (docs/INTERFACES.md, "Bags")."""
from __future__ import annotations

import importlib
import os
import signal
import threading
import time

import rclpy
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from rclpy.serialization import serialize_message
from rclpy.signals import SignalHandlerOptions
from visualization_msgs.msg import Marker, MarkerArray

from corridor_bringup.bag import CONTRACT_TOPICS, RunBag
from corridor_world.boxes import KINDS, Box, scene_boxes
from corridor_world.scene import load_scene
from fisheye_camera.contract import SCENE_MARKERS
from fisheye_camera.mount import WORLD_FRAME
from fisheye_camera.ros import QOS, declare_from_yaml

DRAIN_QUIET_S = 0.5


def message_class(msgtype: str) -> type:
    """'pkg/msg/Name' -> the rclpy message class."""
    pkg, _, name = msgtype.split("/")
    return getattr(importlib.import_module(f"{pkg}.msg"), name)


def scene_markers(boxes: list[Box]) -> MarkerArray:
    """The scene's boxes as CUBE markers in ``world``, namespace = the kind, ids 0.. per kind."""
    markers = []
    for kind in KINDS:
        for i, box in enumerate(b for b in boxes if b.kind == kind):
            m = Marker(ns=kind, id=i, type=Marker.CUBE, action=Marker.ADD)
            m.header.frame_id = WORLD_FRAME
            m.pose.position.x, m.pose.position.y, m.pose.position.z = box.centre
            o = m.pose.orientation
            o.x, o.y, o.z, o.w = box.quaternion
            m.scale.x, m.scale.y, m.scale.z = box.size
            m.color.r, m.color.g, m.color.b, m.color.a = box.colour
            markers.append(m)
    return MarkerArray(markers=markers)


class RecorderNode(Node):
    """Subscribes raw to every contract topic and appends each message to the bag."""

    def __init__(self, **kwargs) -> None:
        super().__init__("recorder_node", **kwargs)
        p = declare_from_yaml(self, "corridor_bringup")
        bag_path = p["bag_path"] or os.path.join("bags", time.strftime("%Y%m%d-%H%M%S"))
        self.bag = RunBag(bag_path)
        if p["scene"]:
            markers = scene_markers(scene_boxes(load_scene(p["scene"])))
            self.bag.write_latched(SCENE_MARKERS, "visualization_msgs/msg/MarkerArray", serialize_message(markers), 0)
        for topic, msgtype in CONTRACT_TOPICS.items():
            self.create_subscription(message_class(msgtype), topic,
                                     lambda data, topic=topic: self.bag.write(topic, data), QOS, raw=True)
        self.get_logger().info(f"recording {len(CONTRACT_TOPICS)} topics to {bag_path}")

    def close(self) -> None:
        """Finalise the bag and log what it holds."""
        self.bag.close()
        counts = ", ".join(f"{t} {n}" for t, n in self.bag.counts.items())
        self.get_logger().info(f"bag {self.bag.path} closed: {counts}")


def main(args=None) -> None:
    """Record until SIGINT/SIGTERM, then take what is still queued (quiet for `DRAIN_QUIET_S`)
    before finalising the bag, so the messages published just before the stop are kept."""
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())
    node = RecorderNode()
    executor = EventsExecutor()  # why not rclpy.spin_once: see the README, 'CPU per message'
    executor.add_node(node)
    try:
        while not stop.is_set():
            executor.spin_once(timeout_sec=0.1)
        written, quiet_since = sum(node.bag.counts.values()), time.monotonic()
        while time.monotonic() - quiet_since < DRAIN_QUIET_S:
            executor.spin_once(timeout_sec=0.05)
            if (now := sum(node.bag.counts.values())) != written:
                written, quiet_since = now, time.monotonic()
    finally:
        node.close()
        node.destroy_node()
        rclpy.try_shutdown()
