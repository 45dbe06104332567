"""render_node: renders the true camera pose at every vision instant of /ground_truth/odom
(the seed's simulated camera, §5.3)."""
from __future__ import annotations

import sys

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from nav_msgs.msg import Odometry
from rclpy.node import Node
from rclpy.serialization import deserialize_message
from sensor_msgs.msg import CameraInfo, Image

from corridor_world.scene import load_scene
from fisheye_camera import contract
from fisheye_camera.mount import CAMERA_FRAME
from fisheye_camera.ros import QOS, declare_from_yaml, spin

from .camera_sim import CameraSettings, SimulatedCamera, render_cost
from .frames import FrameRenderer, FrameResult
from .renderer import PovrayMissing, Renderer, RenderQuality

NODE_NAME = "render_node"


class RenderNode(Node):
    """Subscribes /ground_truth/odom; publishes /fisheye/image_raw, /fisheye/camera_info, /diagnostics."""

    def __init__(self, **kwargs) -> None:
        super().__init__(NODE_NAME, **kwargs)
        p = declare_from_yaml(self, "fisheye_render",
                              run=("scene", "width", "height", "vision_period_s", "lens", "sensor"))
        self.camera = SimulatedCamera(CameraSettings(p["lens"], p["sensor"], p["encoding"], p["width"], p["height"],
                                                     p["fov_deg"], p["sensor_seed"]))
        self.model = self.camera.model
        quality = RenderQuality(p["quality"], p["antialias"], p["antialias_threshold"], p["threads"])
        timeout_s = p["render_timeout_s"] * render_cost(self.camera.source)
        renderer = Renderer(load_scene(p["scene"]), self.camera.source, quality, timeout_s, p["povray_executable"])
        self.frames = FrameRenderer(renderer, p["vision_period_s"], self.camera)
        self.info = CameraInfo(**self.model.camera_info_fields())
        self.info.header.frame_id = CAMERA_FRAME
        self.image_pub = self.create_publisher(Image, contract.IMAGE, QOS)
        self.info_pub = self.create_publisher(CameraInfo, contract.CAMERA_INFO, QOS)
        self.diag_pub = self.create_publisher(DiagnosticArray, contract.DIAGNOSTICS, QOS)
        self.create_subscription(Odometry, contract.GROUND_TRUTH, self.on_odom, QOS, raw=True)
        self.get_logger().info(f"rendering scene {p['scene']!r} at {self.model.width}x{self.model.height} "
                               f"({p['encoding']}), lens {p['lens']}, sensor {p['sensor']}, "
                               f"vision period {p['vision_period_s']} s")

    def on_odom(self, raw: bytes) -> None:
        """Only vision instants are decoded: the rest of the 100 Hz stream costs a stamp read (CDR)."""
        stamp_ns = contract.cdr_stamp_ns(raw)
        if not self.frames.wants(stamp_ns):
            return
        msg = deserialize_message(raw, Odometry)
        pos, q, w = msg.pose.pose.position, msg.pose.pose.orientation, msg.twist.twist.angular
        result = self.frames.render(stamp_ns, (pos.x, pos.y, pos.z), (q.x, q.y, q.z, q.w), (w.x, w.y, w.z))
        if result.image is not None:
            self.publish_frame(msg, result)
        else:
            self.get_logger().error(f"render failed at t={stamp_ns} ns: {result.error}")
        self.publish_diagnostics(msg, result)

    def publish_frame(self, odom: Odometry, result: FrameResult) -> None:
        channels = self.camera.channels
        image = Image(height=self.model.height, width=self.model.width, encoding=self.camera.settings.encoding,
                      is_bigendian=0, step=channels * self.model.width, data=result.image.tobytes())
        image.header.stamp, image.header.frame_id = odom.header.stamp, CAMERA_FRAME
        self.info.header.stamp = odom.header.stamp
        self.image_pub.publish(image)
        self.info_pub.publish(self.info)

    def publish_diagnostics(self, odom: Odometry, result: FrameResult) -> None:
        ok = result.error is None
        status = DiagnosticStatus(
            level=DiagnosticStatus.OK if ok else DiagnosticStatus.ERROR,
            name=contract.RENDER_STATUS,
            message="rendered" if ok else f"render failed: {result.error}",
            hardware_id="fisheye_render",
            values=[
                KeyValue(key="render_wall_s", value=f"{result.render_wall_s:.4f}"),
                KeyValue(key="trace_s", value=f"{result.trace_s:.4f}"),
                KeyValue(key="develop_s", value=f"{result.develop_s:.4f}"),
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
    except (PovrayMissing, ValueError) as exc:
        print(f"render_node: {exc}", file=sys.stderr)
        rclpy.try_shutdown()
        return 1
    spin(node)
    return 0


if __name__ == "__main__":
    sys.exit(main())
