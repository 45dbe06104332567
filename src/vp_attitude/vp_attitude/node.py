"""vp_attitude_node: ROS wiring around the estimator core (topics: INTERFACES.md)."""
from __future__ import annotations

import struct
from collections import Counter, OrderedDict

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.executors import ExternalShutdownException
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message
from scipy.spatial.transform import Rotation
from sensor_msgs.msg import CameraInfo, Image

from fisheye_camera.camera import FisheyeModel

from .corridor_ros import CorridorPublisher
from .estimator import REJECT_REASONS, VpResult, draw_debug, estimate_attitude, frame_rng
from .params import NODE_NAME, VpParams, load_parameter_dict
from .prediction import AttitudePredictor, camera_from_base

QOS = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
INPUT_REASONS: tuple[str, ...] = ("no_camera_info", "bad_encoding", "bad_camera_info", "estimator_error")
CHANNELS = {"rgb8": 3, "mono8": 1}
KEEP_STAMPS = 64
CAMERA_INFO_WAIT_S = 0.5


def stamp_ns(stamp) -> int:
    """builtin_interfaces/Time as integer nanoseconds."""
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def lookup(buffer: OrderedDict, t_ns: int):
    """The entry stamped t_ns, else the latest one (None if empty)."""
    if t_ns in buffer:
        return buffer[t_ns]
    return next(reversed(buffer.values())) if buffer else None


def remember(buffer: OrderedDict, t_ns: int, value) -> None:
    """Insert and drop the oldest entries beyond KEEP_STAMPS."""
    buffer[t_ns] = value
    while len(buffer) > KEEP_STAMPS:
        buffer.popitem(last=False)


def image_array(msg: Image) -> np.ndarray:
    """(H, W) or (H, W, 3) uint8 view of an rgb8/mono8 image (ValueError if malformed)."""
    ch = CHANNELS[msg.encoding]
    if msg.step < msg.width * ch or len(msg.data) < msg.step * msg.height:
        raise ValueError(f"image data ({len(msg.data)} B, step {msg.step}) too short for {msg.width}x{msg.height}")
    rows = np.frombuffer(msg.data, np.uint8, count=msg.step * msg.height).reshape(msg.height, msg.step)
    img = rows[:, : msg.width * ch].reshape(msg.height, msg.width, ch)
    return img[:, :, 0] if ch == 1 else img


class VpAttitudeNode(Node):
    """Estimates R_cam_world for every image; publishes pose (accepted), status (always), debug, counters."""

    def __init__(self, **node_kwargs) -> None:
        super().__init__(NODE_NAME, **node_kwargs)
        self.declare_parameters("", list(load_parameter_dict().items()))
        self.params = VpParams.from_dict({n: self.get_parameter(n).value for n in load_parameter_dict()})
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.models: OrderedDict[int, FisheyeModel] = OrderedDict()
        self.odom: OrderedDict[int, bytes] = OrderedDict()
        self.predictor = AttitudePredictor()
        self.counts: Counter[str] = Counter()
        self.pub_pose = self.create_publisher(PoseStamped, "/vp_attitude/pose", QOS)
        self.pub_status = self.create_publisher(DiagnosticArray, "/vp_attitude/status", QOS)
        self.pub_debug = self.create_publisher(Image, "/vp_attitude/debug_image", QOS)
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", QOS)
        self.corridor = CorridorPublisher(self)
        self.create_subscription(CameraInfo, "/fisheye/camera_info", self._on_camera_info, QOS)
        self.create_subscription(Odometry, "/odom", self._on_odom, QOS, raw=True)
        self.create_subscription(Image, "/fisheye/image_raw", self._on_image, QOS)
        self.pending: Image | None = None
        self.pending_timer = self.create_timer(CAMERA_INFO_WAIT_S, self._process_pending,
                                               clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.pending_timer.cancel()

    def _on_set_parameters(self, changed) -> SetParametersResult:
        known = {n: p.value for p in changed if (n := p.name) in VpParams.__dataclass_fields__}
        try:
            self.params = self.params.replace(**known)
        except (TypeError, ValueError) as exc:
            return SetParametersResult(successful=False, reason=str(exc))
        return SetParametersResult(successful=True)

    def _on_camera_info(self, msg: CameraInfo) -> None:
        try:
            model = FisheyeModel.from_camera_info(msg.width, msg.height, msg.k, msg.distortion_model, msg.d)
        except ValueError as exc:
            self.get_logger().warning(f"ignoring CameraInfo: {exc}")
            self.counts["bad_camera_info"] += 1
            return
        t_ns = stamp_ns(msg.header.stamp)
        remember(self.models, t_ns, model)
        if self.pending is not None and stamp_ns(self.pending.header.stamp) == t_ns:
            self._process_pending()

    def _process_pending(self) -> None:
        """The held image, with its own CameraInfo if it came, else the latest (or none)."""
        msg, self.pending = self.pending, None
        self.pending_timer.cancel()
        self._estimate(msg)

    def _on_odom(self, raw: bytes) -> None:
        """Kept serialised (100 Hz): only the sample an image looks up is decoded."""
        sec, nanosec = struct.unpack_from("<iI", raw, 4)
        remember(self.odom, sec * 1_000_000_000 + nanosec, raw)

    def _odom_attitude(self, t_ns: int) -> np.ndarray | None:
        """/odom's attitude at t_ns (else the latest) composed with the camera mount."""
        raw = lookup(self.odom, t_ns)
        if raw is None:
            return None
        q = deserialize_message(raw, Odometry).pose.pose.orientation
        return camera_from_base(Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix())

    def _on_image(self, msg: Image) -> None:
        """Image and CameraInfo come on two topics in either order: an image whose CameraInfo has
        not come yet waits for it (at most `CAMERA_INFO_WAIT_S`, or until the next image)."""
        if self.pending is not None:
            self._process_pending()
        if stamp_ns(msg.header.stamp) in self.models:
            return self._estimate(msg)
        self.pending = msg
        self.pending_timer.reset()

    def _estimate(self, msg: Image) -> None:
        t_ns = stamp_ns(msg.header.stamp)
        model = lookup(self.models, t_ns)
        if model is None:
            return self._reject_input(msg, "no_camera_info", "no CameraInfo received yet")
        if msg.encoding not in CHANNELS:
            return self._reject_input(msg, "bad_encoding", f"encoding {msg.encoding!r}, expected rgb8 or mono8")
        if (msg.width, msg.height) != (model.width, model.height):
            return self._reject_input(
                msg, "size_mismatch", f"image {msg.width}x{msg.height}, CameraInfo {model.width}x{model.height}"
            )
        try:
            image = image_array(msg)
        except ValueError as exc:
            return self._reject_input(msg, "size_mismatch", str(exc))
        R_odom = self._odom_attitude(t_ns)
        prior = self.predictor.predict(R_odom)
        try:
            result = estimate_attitude(image, model, prior, self.params, frame_rng(self.params.seed, t_ns))
        except (ValueError, np.linalg.LinAlgError) as exc:
            return self._reject_input(msg, "estimator_error", f"estimator failed: {exc}")
        self.predictor.update(result.accepted, result.R_cam_world, R_odom, self.params.reinit_after_rejections)
        if result.reason == "black_image":
            self.get_logger().warning("all-black image: nothing to estimate from")
        if result.accepted:
            raw = lookup(self.odom, t_ns)
            self.corridor.publish(msg.header, result, model, None if raw is None else deserialize_message(raw, Odometry))
            self.pub_pose.publish(self._pose(msg, result.R_cam_world))
        self._publish_status(msg, result.reason, result)
        if self.pub_debug.get_subscription_count() > 0:
            self.pub_debug.publish(self._debug_image(msg, draw_debug(image, model, result)))

    def _reject_input(self, msg: Image, reason: str, text: str) -> None:
        self.get_logger().warning(f"rejected image at {msg.header.stamp.sec}.{msg.header.stamp.nanosec:09d}: {text}")
        self._publish_status(msg, reason, None)

    def _publish_status(self, msg: Image, reason: str, result: VpResult | None) -> None:
        self.counts["frames"] += 1
        self.counts["accepted" if reason == "accepted" else "rejected"] += 1
        if reason != "accepted":
            self.counts[f"rejected_{reason}"] += 1
        per_dir = result.planes_per_direction if result else (0, 0, 0)
        values = {
            "planes": str(result.planes if result else 0),
            "planes_per_direction": ",".join(str(c) for c in per_dir),
            "ms": f"{result.ms if result else 0.0:.2f}",
        }
        if result is not None:
            values |= {k: f"{getattr(result, k):.3f}" for k in ("fit_rms_deg", "orthogonality_deg", "jump_deg")}
        status = DiagnosticStatus(
            level=DiagnosticStatus.OK if reason == "accepted" else DiagnosticStatus.WARN,
            name=f"{NODE_NAME}: frame",
            message="accepted" if reason == "accepted" else f"rejected: {reason}",
            hardware_id=NODE_NAME,
            values=[KeyValue(key=k, value=v) for k, v in values.items()],
        )
        self.pub_status.publish(DiagnosticArray(header=msg.header, status=[status]))
        counters = DiagnosticStatus(
            level=DiagnosticStatus.OK,
            name=f"{NODE_NAME}: counters",
            message=f"{self.counts['accepted']} accepted, {self.counts['rejected']} rejected",
            hardware_id=NODE_NAME,
            values=[
                KeyValue(key=k, value=str(self.counts[k]))
                for k in ("frames", "accepted", "rejected", *(f"rejected_{r}" for r in REJECT_REASONS + INPUT_REASONS))
            ],
        )
        self.pub_diag.publish(DiagnosticArray(header=msg.header, status=[counters]))

    @staticmethod
    def _pose(msg: Image, R_cam_world: np.ndarray) -> PoseStamped:
        pose = PoseStamped(header=msg.header)
        x, y, z, w = Rotation.from_matrix(R_cam_world).as_quat()
        pose.pose.orientation.x, pose.pose.orientation.y, pose.pose.orientation.z, pose.pose.orientation.w = (
            float(x), float(y), float(z), float(w))
        return pose

    @staticmethod
    def _debug_image(msg: Image, rgb: np.ndarray) -> Image:
        out = Image(header=msg.header, height=rgb.shape[0], width=rgb.shape[1], encoding="rgb8", is_bigendian=0)
        out.step = rgb.shape[1] * 3
        out.data = rgb.tobytes()
        return out


def main(args: list[str] | None = None) -> None:
    """Console entry point."""
    rclpy.init(args=args)
    node = VpAttitudeNode()
    try:
        executor = EventsExecutor()  # why not rclpy.spin: see the README, 'CPU per message'
        executor.add_node(node)
        while rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
