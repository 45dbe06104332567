"""render_node: renders the true camera pose at every vision instant of /ground_truth/odom."""
from __future__ import annotations

import struct
import sys
from pathlib import Path

import rclpy
import rclpy.executors
import yaml
from ament_index_python.packages import get_package_share_directory
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from nav_msgs.msg import Odometry
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message
from sensor_msgs.msg import CameraInfo, Image

from fisheye_camera.camera import FisheyeModel
from .frames import FrameRenderer, FrameResult
from .renderer import PovrayMissing, Renderer, RenderQuality
from corridor_world.scene import load_scene

NODE_NAME = "render_node"
FRAME_ID = "fisheye_optical_frame"
STATUS_NAME = "render_node: frame"
QOS = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)


def default_parameters() -> dict:
    """The installed config/render_node.yaml parameters (the only copy of the defaults)."""
    path = Path(get_package_share_directory("fisheye_render")) / "config" / f"{NODE_NAME}.yaml"
    return yaml.safe_load(path.read_text())[NODE_NAME]["ros__parameters"]


class RenderNode(Node):
    """Subscribes /ground_truth/odom; publishes /fisheye/image_raw, /fisheye/camera_info, /diagnostics."""

    def __init__(self, **kwargs) -> None:
        super().__init__(NODE_NAME, **kwargs)
        defaults = default_parameters()
        for name, value in defaults.items():
            self.declare_parameter(name, value)
        p = {name: self.get_parameter(name).value for name in defaults}
        self.model = FisheyeModel.default(p["width"], p["height"], p["fov_deg"])
        quality = RenderQuality(p["quality"], p["antialias"], p["antialias_threshold"], p["threads"])
        renderer = Renderer(load_scene(p["scene"]), self.model, quality, p["render_timeout_s"], p["povray_executable"])
        self.frames = FrameRenderer(renderer, p["period"])
        self.info = CameraInfo(**self.model.camera_info_fields())
        self.image_pub = self.create_publisher(Image, "/fisheye/image_raw", QOS)
        self.info_pub = self.create_publisher(CameraInfo, "/fisheye/camera_info", QOS)
        self.diag_pub = self.create_publisher(DiagnosticArray, "/diagnostics", QOS)
        self.create_subscription(Odometry, "/ground_truth/odom", self.on_odom, QOS, raw=True)
        self.get_logger().info(f"rendering scene {p['scene']!r} at {p['width']}x{p['height']}, period {p['period']} s")

    def on_odom(self, raw: bytes) -> None:
        """Only vision instants are decoded: the rest of the 100 Hz stream costs a stamp read (CDR)."""
        sec, nanosec = struct.unpack_from("<iI", raw, 4)
        stamp_ns = sec * 1_000_000_000 + nanosec
        if not self.frames.wants(stamp_ns):
            return
        msg = deserialize_message(raw, Odometry)
        pos, q = msg.pose.pose.position, msg.pose.pose.orientation
        result = self.frames.render(stamp_ns, (pos.x, pos.y, pos.z), (q.x, q.y, q.z, q.w))
        if result.image is not None:
            self.publish_frame(msg, result)
        else:
            self.get_logger().error(f"render failed at t={stamp_ns} ns: {result.error}")
        self.publish_diagnostics(msg, result)

    def publish_frame(self, odom: Odometry, result: FrameResult) -> None:
        image = Image(height=self.model.height, width=self.model.width, encoding="rgb8", is_bigendian=0,
                      step=3 * self.model.width, data=result.image.tobytes())
        image.header.stamp, image.header.frame_id = odom.header.stamp, FRAME_ID
        self.info.header.stamp, self.info.header.frame_id = odom.header.stamp, FRAME_ID
        self.image_pub.publish(image)
        self.info_pub.publish(self.info)

    def publish_diagnostics(self, odom: Odometry, result: FrameResult) -> None:
        ok = result.error is None
        status = DiagnosticStatus(
            level=DiagnosticStatus.OK if ok else DiagnosticStatus.ERROR,
            name=STATUS_NAME,
            message="rendered" if ok else f"render failed: {result.error}",
            hardware_id="fisheye_render",
            values=[
                KeyValue(key="render_wall_s", value=f"{result.render_wall_s:.4f}"),
                KeyValue(key="trace_s", value=f"{result.trace_s:.4f}"),
                KeyValue(key="frames_rendered", value=str(self.frames.frames_rendered)),
                KeyValue(key="render_failures", value=str(self.frames.render_failures)),
                KeyValue(key="render_retries", value=str(self.frames.render_retries)),
            ],
        )
        msg = DiagnosticArray(status=[status])
        msg.header.stamp = odom.header.stamp
        self.diag_pub.publish(msg)

    def destroy_node(self) -> None:
        self.frames.renderer.close()
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    rclpy.init(args=args)
    try:
        node = RenderNode()
    except PovrayMissing as exc:
        print(f"render_node: {exc}", file=sys.stderr)
        rclpy.shutdown()
        return 1
    try:
        executor = EventsExecutor()  # why not rclpy.spin: see the README, 'CPU per message'
        executor.add_node(node)
        while rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
