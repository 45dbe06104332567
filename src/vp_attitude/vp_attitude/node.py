"""vp_attitude_node: ROS wiring around the estimator core (topics: docs/INTERFACES.md)."""
from __future__ import annotations

from collections import Counter

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import Pose, PoseStamped, PoseWithCovarianceStamped
from nav_msgs.msg import Odometry
from rcl_interfaces.msg import SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.serialization import deserialize_message
from scipy.spatial.transform import Rotation
from sensor_msgs.msg import CameraInfo, Image

from fisheye_camera import contract
from fisheye_camera.contract import cdr_stamp_ns
from fisheye_camera.messages import image_array, stamp_ns
from fisheye_camera.mount import R_cam_world, mount_rotation
from fisheye_camera.ros import QOS, declare_from_yaml, spin

from .corridor_ros import CorridorPublisher
from .estimator import REJECT_REASONS, VpResult, draw_debug, estimate_attitude, frame_rng
from .pairing import Pairing, camera_model, estimator_image
from .params import MOUNT_PARAMETER, NODE_NAME, PACKAGE, VpParams
from .prediction import AttitudePredictor, OdomAttitude
from .uncertainty import isotropic, odom_attitude_covariance

INPUT_REASONS: tuple[str, ...] = ("no_camera_info", "bad_camera_info", "bad_image", "estimator_error")
"""Rejections before the estimator runs (or when it fails)."""
INPUT_WAIT_S = 0.5
POSITION_VARIANCE_UNKNOWN = 1.0e6
"""/vp_attitude/pose_cov's position variance, m^2: the node estimates no position."""


class VpAttitudeNode(Node):
    """Estimates R_cam_world for every image; publishes pose and pose_cov (accepted), status
    (always), debug, counters."""

    def __init__(self, **node_kwargs) -> None:
        super().__init__(NODE_NAME, **node_kwargs)
        values = declare_from_yaml(self, PACKAGE)
        self.R_base_cam = mount_rotation(values.pop(MOUNT_PARAMETER))
        self.params = VpParams.from_dict(values)
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.pairing: Pairing[Image] = Pairing()
        self.predictor = AttitudePredictor(self.R_base_cam)
        self.counts: Counter[str] = Counter()
        self.pub_pose = self.create_publisher(PoseStamped, contract.VP_POSE, QOS)
        self.pub_pose_cov = self.create_publisher(PoseWithCovarianceStamped, contract.VP_POSE_COV, QOS)
        self.pub_status = self.create_publisher(DiagnosticArray, contract.VP_STATUS, QOS)
        self.pub_debug = self.create_publisher(Image, contract.VP_DEBUG_IMAGE, QOS)
        self.pub_diag = self.create_publisher(DiagnosticArray, contract.DIAGNOSTICS, QOS)
        self.corridor = CorridorPublisher(self, self.R_base_cam)
        self.create_subscription(CameraInfo, contract.CAMERA_INFO, self._on_camera_info, QOS)
        self.create_subscription(Odometry, contract.ODOM, self._on_odom, QOS, raw=True)
        self.create_subscription(Image, contract.IMAGE, self._on_image, QOS)
        self.pending_timer = self.create_timer(INPUT_WAIT_S, self._on_wait_over,
                                               clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.pending_timer.cancel()

    def _on_set_parameters(self, changed) -> SetParametersResult:
        known = {p.name: p.value for p in changed if p.name in VpParams.__dataclass_fields__}
        mount = [p.value for p in changed if p.name == MOUNT_PARAMETER]
        try:
            params = self.params.replace(**known)
            R_base_cam = mount_rotation(mount[0]) if mount else self.R_base_cam
        except (TypeError, ValueError) as exc:
            return SetParametersResult(successful=False, reason=str(exc))
        if mount:
            self.R_base_cam, self.predictor = R_base_cam, AttitudePredictor(R_base_cam)
        self.params = params
        return SetParametersResult(successful=True)

    def _on_camera_info(self, msg: CameraInfo) -> None:
        try:
            model = camera_model(msg.width, msg.height, msg.k, msg.distortion_model, msg.d)
        except ValueError as exc:
            self.get_logger().warning(f"invalid CameraInfo: {exc}")
            model = str(exc)
        self._run(self.pairing.camera_info(stamp_ns(msg.header.stamp), model))

    def _on_odom(self, raw: bytes) -> None:
        """Kept serialised (100 Hz): only the sample an image looks up is decoded. The held image
        may be waiting for it."""
        self._run(self.pairing.odometry(cdr_stamp_ns(raw), raw))

    def _on_image(self, msg: Image) -> None:
        """An image whose CameraInfo or /odom sample has not come yet waits for it (at most
        `INPUT_WAIT_S`, or until the next image)."""
        self._run(self.pairing.image(stamp_ns(msg.header.stamp), msg))
        if self.pairing.waiting:
            self.pending_timer.reset()

    def _on_wait_over(self) -> None:
        self._run(self.pairing.release())

    def _run(self, released: list[tuple[int, Image]]) -> None:
        if not self.pairing.waiting:
            self.pending_timer.cancel()
        for t_ns, msg in released:
            self._estimate(t_ns, msg)

    def _odom_attitude(self, t_ns: int) -> OdomAttitude | None:
        """/odom's attitude at t_ns (else the latest) with the camera mount, and its covariance."""
        raw = self.pairing.odom.at(t_ns)
        if raw is None:
            return None
        pose = deserialize_message(raw, Odometry).pose
        q = pose.pose.orientation
        return OdomAttitude(R_cam_world([q.x, q.y, q.z, q.w], self.R_base_cam),
                            odom_attitude_covariance(pose.covariance))

    def _estimate(self, t_ns: int, msg: Image) -> None:
        model = self.pairing.cameras.at(t_ns)
        if model is None:
            return self._reject_input(msg, "no_camera_info", "no CameraInfo received yet")
        if isinstance(model, str):
            return self._reject_input(msg, "bad_camera_info", f"its CameraInfo is invalid: {model}")
        try:
            image = image_array(msg)
        except ValueError as exc:
            return self._reject_input(msg, "bad_image", str(exc))
        if (msg.width, msg.height) != (model.width, model.height):
            return self._reject_input(
                msg, "size_mismatch", f"image {msg.width}x{msg.height}, CameraInfo {model.width}x{model.height}"
            )
        image = estimator_image(image, msg.encoding)
        odom = self._odom_attitude(t_ns)
        prior = self.predictor.predict(odom, isotropic(self.params.default_prior_sigma_deg))
        try:
            result = estimate_attitude(image, model, prior.R_cam_world, self.params,
                                       frame_rng(self.params.seed, t_ns), prior.cov_world)
        except (ValueError, np.linalg.LinAlgError) as exc:
            return self._reject_input(msg, "estimator_error", f"estimator failed: {exc}")
        self.predictor.update(result.as_prior(), odom, self.params.reinit_after_rejections)
        if result.reason == "black_image":
            self.get_logger().warning("all-black image: nothing to estimate from")
        if result.accepted:
            raw = self.pairing.odom.at(t_ns)
            odom_msg = None if raw is None else deserialize_message(raw, Odometry)
            self.corridor.publish(msg.header, result, model, odom_msg)
            self._publish_pose(msg, result)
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
            values |= {k: f"{getattr(result, k):.3f}"
                       for k in ("fit_rms_deg", "orthogonality_deg", "jump_deg", "jump_chi2")}
        status = DiagnosticStatus(
            level=DiagnosticStatus.OK if reason == "accepted" else DiagnosticStatus.WARN,
            name=contract.VISION_FRAME_STATUS,
            message="accepted" if reason == "accepted" else f"rejected: {reason}",
            hardware_id=NODE_NAME,
            values=[KeyValue(key=k, value=v) for k, v in values.items()],
        )
        self.pub_status.publish(DiagnosticArray(header=msg.header, status=[status]))
        counters = DiagnosticStatus(
            level=DiagnosticStatus.OK,
            name=contract.VISION_COUNTERS_STATUS,
            message=f"{self.counts['accepted']} accepted, {self.counts['rejected']} rejected",
            hardware_id=NODE_NAME,
            values=[
                KeyValue(key=k, value=str(self.counts[k]))
                for k in ("frames", "accepted", "rejected", *(f"rejected_{r}" for r in REJECT_REASONS + INPUT_REASONS))
            ],
        )
        self.pub_diag.publish(DiagnosticArray(header=msg.header, status=[counters]))

    def _publish_pose(self, msg: Image, result: VpResult) -> None:
        """/vp_attitude/pose, then /vp_attitude/pose_cov (orientation block: the refit's covariance)."""
        pose = Pose()
        o = pose.orientation
        o.x, o.y, o.z, o.w = (float(v) for v in Rotation.from_matrix(result.R_cam_world).as_quat())
        self.pub_pose.publish(PoseStamped(header=msg.header, pose=pose))
        with_cov = PoseWithCovarianceStamped(header=msg.header)
        with_cov.pose.pose = pose
        cov = np.zeros((6, 6))
        cov[:3, :3] = POSITION_VARIANCE_UNKNOWN * np.eye(3)
        cov[3:, 3:] = result.cov_cam
        with_cov.pose.covariance = cov.ravel().tolist()
        self.pub_pose_cov.publish(with_cov)

    @staticmethod
    def _debug_image(msg: Image, rgb: np.ndarray) -> Image:
        out = Image(header=msg.header, height=rgb.shape[0], width=rgb.shape[1], encoding="rgb8", is_bigendian=0)
        out.step = rgb.shape[1] * 3
        out.data = rgb.tobytes()
        return out


def main(args: list[str] | None = None) -> None:
    """Console entry point."""
    rclpy.init(args=args)
    spin(VpAttitudeNode())
