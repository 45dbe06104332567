"""foxglove_node: the flight, live, in the Foxglove app (the SDK's WebSocket server).

Thin: decodes what the view shows and hands it to ``FoxgloveView``. Of the 100 Hz
odometry only the sampled instants are decoded (the rest costs a stamp read), and an image
only while a client subscribes to it.
"""
from __future__ import annotations

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from rclpy.node import Node
from rclpy.serialization import deserialize_message
from sensor_msgs.msg import Image

from corridor_bringup.foxglove_view import FoxgloveView
from corridor_world.scene import load_scene
from fisheye_camera import contract
from fisheye_camera.contract import cdr_stamp_ns, period_ns
from fisheye_camera.messages import image_array, stamp_ns
from fisheye_camera.ros import QOS, declare_from_yaml, spin


def _position(p) -> tuple[float, float, float]:
    return (p.x, p.y, p.z)


def _quaternion(q) -> tuple[float, float, float, float]:
    return (q.x, q.y, q.z, q.w)


class FoxgloveNode(Node):
    """Subscribes the contract topics the view shows; serves them on ``host:port``."""

    def __init__(self, **kwargs) -> None:
        super().__init__("foxglove_node", **kwargs)
        p = declare_from_yaml(self, "corridor_bringup")
        self.view = FoxgloveView(load_scene(p["scene"]), p["host"], p["port"], period_ns(p["sample_period_s"]),
                                 p["path_spacing_m"], p["jpeg_quality"])
        self.create_subscription(Odometry, contract.GROUND_TRUTH, self.on_truth, QOS, raw=True)
        self.create_subscription(Odometry, contract.ODOM, self.on_odom, QOS, raw=True)
        for topic in contract.FOXGLOVE_IMAGES:
            self.create_subscription(Image, topic, lambda raw, topic=topic: self.on_image(topic, raw), QOS, raw=True)
        self.create_subscription(PoseStamped, contract.SETPOINT, self.on_setpoint, QOS)
        self.create_subscription(PoseStamped, contract.VP_POSE, self.on_vision_pose, QOS)
        self.create_subscription(DiagnosticArray, contract.VP_STATUS, self.on_status, QOS)
        self.get_logger().info(f"Foxglove WebSocket on ws://{p['host']}:{self.view.server.port}, scene {p['scene']!r}")

    def _sampled_pose(self, raw: bytes) -> tuple[int, Odometry] | None:
        t_ns = cdr_stamp_ns(raw)
        return (t_ns, deserialize_message(raw, Odometry)) if self.view.wants_pose(t_ns) else None

    def on_truth(self, raw: bytes) -> None:
        if sampled := self._sampled_pose(raw):
            t_ns, msg = sampled
            self.view.truth(t_ns, _position(msg.pose.pose.position), _quaternion(msg.pose.pose.orientation))

    def on_odom(self, raw: bytes) -> None:
        if sampled := self._sampled_pose(raw):
            t_ns, msg = sampled
            self.view.estimate(t_ns, _position(msg.pose.pose.position), _quaternion(msg.pose.pose.orientation))

    def on_image(self, topic: str, raw: bytes) -> None:
        if self.view.wants_image(topic):
            msg = deserialize_message(raw, Image)
            self.view.image(topic, stamp_ns(msg.header.stamp), msg.header.frame_id, image_array(msg))

    def on_setpoint(self, msg: PoseStamped) -> None:
        self.view.setpoint(stamp_ns(msg.header.stamp), _position(msg.pose.position), _quaternion(msg.pose.orientation))

    def on_vision_pose(self, msg: PoseStamped) -> None:
        self.view.vision_pose(stamp_ns(msg.header.stamp), _quaternion(msg.pose.orientation))

    def on_status(self, msg: DiagnosticArray) -> None:
        accepted = bool(msg.status) and msg.status[0].level == DiagnosticStatus.OK
        self.view.vision_status(stamp_ns(msg.header.stamp), accepted, msg.status[0].message if msg.status else "")

    def destroy_node(self) -> None:
        self.view.close()
        super().destroy_node()


def main(args: list[str] | None = None) -> None:
    rclpy.init(args=args)
    spin(FoxgloveNode())
