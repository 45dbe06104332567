"""In-process tests of vp_attitude_node: outputs, ordering, bad input, run-time parameters."""
from __future__ import annotations

import time

import numpy as np
import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from nav_msgs.msg import Odometry
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from scipy.spatial.transform import Rotation
from sensor_msgs.msg import CameraInfo, Image
from synthetic import camera_rotation, corridor_segments, render_lines

from fisheye_camera.camera import FisheyeModel
from fisheye_camera.lenses import load_lens
from fisheye_camera.mount import R_BASE_CAM
from fisheye_camera.ros import QOS
from vp_attitude.node import VpAttitudeNode
from vp_attitude.rotation import rotation_angle_deg

MODEL = FisheyeModel.default()
R_TRUE = camera_rotation(np.radians(5.0), np.radians(-7.0), np.radians(30.0))
GRAY = render_lines(MODEL, R_TRUE, np.array([10.0, 0.3, 1.5]), corridor_segments())


class Harness:
    """The node under test plus a peer that feeds it and records what it says."""

    def __init__(self) -> None:
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx)
        self.node = VpAttitudeNode(context=self.ctx)
        self.peer = rclpy.create_node("vp_test_peer", context=self.ctx)
        self.pub_info = self.peer.create_publisher(CameraInfo, "/fisheye/camera_info", QOS)
        self.pub_odom = self.peer.create_publisher(Odometry, "/odom", QOS)
        self.pub_image = self.peer.create_publisher(Image, "/fisheye/image_raw", QOS)
        self.received: list[tuple[str, object]] = []
        self.peer.create_subscription(
            PoseStamped, "/vp_attitude/pose", lambda m: self.received.append(("pose", m)), QOS
        )
        self.peer.create_subscription(
            PoseWithCovarianceStamped, "/vp_attitude/pose_cov", lambda m: self.received.append(("pose_cov", m)), QOS
        )
        self.peer.create_subscription(
            DiagnosticArray, "/vp_attitude/status", lambda m: self.received.append(("status", m)), QOS
        )
        self.peer.create_subscription(
            Image, "/vp_attitude/debug_image", lambda m: self.received.append(("debug", m)), QOS
        )
        self.peer.create_subscription(DiagnosticArray, "/diagnostics", lambda m: self.received.append(("diag", m)), QOS)
        self.executor = SingleThreadedExecutor(context=self.ctx)
        self.executor.add_node(self.node)
        self.executor.add_node(self.peer)
        self._wait(
            lambda: min(
                p.get_subscription_count()
                for p in (self.pub_image, self.node.pub_status, self.node.pub_debug, self.node.pub_diag)
            ) > 0
        )

    def _wait(self, done, timeout: float = 10.0) -> None:
        deadline = time.monotonic() + timeout
        while not done():
            assert time.monotonic() < deadline, "timed out"
            self.executor.spin_once(timeout_sec=0.05)

    def frame(
        self, sec: int, image: Image, info: CameraInfo | bool = True, odom: Odometry | bool = True
    ) -> list[tuple[str, object]]:
        """Send (CameraInfo, /odom,) image stamped sec; return what arrived up to its status."""
        stamp = rclpy.time.Time(seconds=sec).to_msg()
        if info is not False:
            info = camera_info(stamp) if info is True else info
            info.header.stamp = stamp
            self.pub_info.publish(info)
        if odom is not False:
            odom = odometry(stamp) if odom is True else odom
            odom.header.stamp = stamp
            self.pub_odom.publish(odom)
        image.header.stamp = stamp
        start = len(self.received)
        self.pub_image.publish(image)
        self._wait(lambda: any(k == "status" and m.header.stamp == stamp for k, m in self.received[start:]))
        return [(k, m) for k, m in self.received[start:] if k in ("pose", "pose_cov", "status")]

    def wait_for(self, kind: str):
        """The next message of a kind ("debug", "diag") after those already consumed."""
        self._wait(lambda: any(k == kind for k, _ in self.received))
        i = next(i for i, (k, _) in enumerate(self.received) if k == kind)
        return self.received.pop(i)[1]

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()
        self.peer.destroy_node()
        rclpy.shutdown(context=self.ctx)


def camera_info(stamp, model: FisheyeModel = MODEL) -> CameraInfo:
    f = model.camera_info_fields()
    msg = CameraInfo(width=f["width"], height=f["height"], distortion_model=f["distortion_model"])
    msg.d, msg.k, msg.r, msg.p = f["d"], f["k"], f["r"], f["p"]
    msg.header.stamp, msg.header.frame_id = stamp, "fisheye_optical_frame"
    return msg


def odometry(stamp, yaw_error_deg: float = 3.0, sigma_deg: float | None = None) -> Odometry:
    """/odom with the true attitude plus a yaw error, declaring sigma_deg per axis (None: all zeros)."""
    R_world_base = (R_TRUE.T @ R_BASE_CAM.T)
    R_world_base = Rotation.from_euler("z", yaw_error_deg, degrees=True).as_matrix() @ R_world_base
    msg = Odometry()
    msg.header.stamp, msg.header.frame_id, msg.child_frame_id = stamp, "world", "base_link"
    q = Rotation.from_matrix(R_world_base).as_quat()
    o = msg.pose.pose.orientation
    o.x, o.y, o.z, o.w = (float(v) for v in q)
    if sigma_deg is not None:
        cov = np.zeros((6, 6))
        cov[3:, 3:] = np.radians(sigma_deg) ** 2 * np.eye(3)
        msg.pose.covariance = cov.ravel().tolist()
    return msg


def image_msg(array: np.ndarray, encoding: str = "mono8") -> Image:
    ch = 1 if array.ndim == 2 else array.shape[2]
    msg = Image(height=array.shape[0], width=array.shape[1], encoding=encoding, step=array.shape[1] * ch)
    msg.header.frame_id = "fisheye_optical_frame"
    msg.data = np.ascontiguousarray(array).tobytes()
    return msg


@pytest.fixture
def harness():
    h = Harness()
    yield h
    h.close()


def status_of(received) -> tuple[int, str, dict]:
    msg = [m for k, m in received if k == "status"][-1]
    s = msg.status[0]
    return s.level, s.message, {kv.key: kv.value for kv in s.values}


def test_accepted_frame_pose_and_covariance_before_status(harness: Harness) -> None:
    rgb = np.repeat(GRAY[:, :, None], 3, axis=2)
    got = harness.frame(1, image_msg(rgb, "rgb8"))
    assert [k for k, _ in got] == ["pose", "pose_cov", "status"]
    pose = got[0][1]
    assert pose.header.stamp.sec == 1 and pose.header.frame_id == "fisheye_optical_frame"
    o = pose.pose.orientation
    R = Rotation.from_quat([o.x, o.y, o.z, o.w]).as_matrix()
    assert rotation_angle_deg(R, R_TRUE) < 0.5
    assert (pose.pose.position.x, pose.pose.position.y, pose.pose.position.z) == (0.0, 0.0, 0.0)
    with_cov = got[1][1]
    assert with_cov.header == pose.header and with_cov.pose.pose == pose.pose
    cov = np.asarray(with_cov.pose.covariance).reshape(6, 6)
    sigma_deg = np.degrees(np.sqrt(np.diag(cov)[3:]))
    assert np.all(sigma_deg >= 0.19) and np.all(sigma_deg < 0.5)  # the floor (0.5 px), plus the refit's own
    assert np.allclose(cov[3:, 3:], cov[3:, 3:].T) and np.linalg.eigvalsh(cov[3:, 3:])[0] > 0
    assert np.all(np.diag(cov)[:3] == 1.0e6) and not cov[:3, 3:].any()
    level, message, values = status_of(got)
    assert level == DiagnosticStatus.OK and message == "accepted"
    assert int(values["planes"]) > 50 and sum(map(int, values["planes_per_direction"].split(","))) > 50
    assert float(values["ms"]) > 0.0 and 0.0 <= float(values["jump_chi2"]) < 16.27


def test_a_t265_camera_info_and_its_mono8_image_are_accepted(harness: Harness) -> None:
    """A real fisheye's calibration (fx != fy, off-centre principal point, D != 0) at 848x800."""
    t265 = load_lens("t265").model
    gray = render_lines(t265, R_TRUE, np.array([10.0, 0.3, 1.5]), corridor_segments())
    got = harness.frame(1, image_msg(gray), info=camera_info(None, t265))
    assert [k for k, _ in got] == ["pose", "pose_cov", "status"]
    o = got[0][1].pose.orientation
    assert rotation_angle_deg(Rotation.from_quat([o.x, o.y, o.z, o.w]).as_matrix(), R_TRUE) < 0.2
    _, message, values = status_of(got)
    assert message == "accepted" and int(values["planes"]) > 50


def bad_camera_info(case: str) -> CameraInfo:
    """The contract's CameraInfo with one malformed field."""
    msg = camera_info(None)
    if case == "zero_size":
        msg.width = msg.height = 0
    elif case == "zero_k":
        msg.k = [0.0] * 9
    elif case == "negative_focal":
        msg.k = [-v if i in (0, 4) else v for i, v in enumerate(msg.k)]
    elif case == "nan_k":
        msg.k = [float("nan")] + list(msg.k[1:])
    elif case == "distortion_model":
        msg.distortion_model = "plumb_bob"
    elif case == "non_monotonic":
        msg.d = [-0.4, 0.0, 0.0, 0.0]
    return msg


def bad_image(case: str) -> Image:
    """A mono8 image of the contract's size with one malformed field."""
    msg = image_msg(GRAY)
    if case == "encoding":
        msg.encoding = "rgba8"
    elif case == "zero_size":
        msg.width = msg.height = 0
        msg.step, msg.data = 0, b""
    elif case == "step":
        msg.step = msg.width - 1
    elif case == "buffer":
        msg.data = msg.data[: len(msg.data) // 2]
    return msg


@pytest.mark.parametrize(
    "case, reason",
    [("no_info", "no_camera_info"), ("size", "size_mismatch"), ("black", "black_image")]
    + [(f"image_{c}", "bad_image") for c in ("encoding", "zero_size", "step", "buffer")]
    + [(f"info_{c}", "bad_camera_info")
       for c in ("zero_size", "zero_k", "negative_focal", "nan_k", "distortion_model", "non_monotonic")],
)
def test_bad_input_warns_publishes_no_pose_and_keeps_running(harness: Harness, case: str, reason: str) -> None:
    info: CameraInfo | bool = case != "no_info"
    if case.startswith("info_"):
        image, info = image_msg(GRAY), bad_camera_info(case[5:])
    elif case.startswith("image_"):
        image = bad_image(case[6:])
    else:
        image = {"no_info": image_msg(GRAY), "size": image_msg(GRAY[:240, :320]),
                 "black": image_msg(np.zeros_like(GRAY))}[case]
    got = harness.frame(1, image, info=info)
    assert [k for k, _ in got] == ["status"]
    level, message, _ = status_of(got)
    assert level == DiagnosticStatus.WARN and message == f"rejected: {reason}"
    got = harness.frame(2, image_msg(GRAY))
    assert [k for k, _ in got] == ["pose", "pose_cov", "status"]
    assert harness.node.counts[f"rejected_{reason}"] == 1 and harness.node.counts["accepted"] == 1


@pytest.mark.parametrize("sigma_deg, yaw_error_deg, expected", [
    (5.0, 15.0, "accepted"),     # 3 sigma off in yaw: inside the gate
    (0.5, 15.0, "rejected: jump"),   # 30 sigma off: outside
    (None, 6.0, "accepted"),     # no declared covariance: default 2 deg, 3 sigma
    (None, 15.0, "rejected: jump"),  # no declared covariance: 7.5 default sigma
])
def test_first_frame_gated_by_the_declared_odom_covariance(
    harness: Harness, sigma_deg: float | None, yaw_error_deg: float, expected: str
) -> None:
    stamp = rclpy.time.Time(seconds=1).to_msg()
    got = harness.frame(1, image_msg(GRAY), odom=odometry(stamp, yaw_error_deg, sigma_deg))
    level, message, values = status_of(got)
    assert message == expected
    chi2 = float(values["jump_chi2"])
    sigma = sigma_deg or 2.0
    assert chi2 == pytest.approx((yaw_error_deg / sigma) ** 2, rel=0.25)


def test_parameters_change_at_run_time(harness: Harness) -> None:
    assert harness.node.set_parameters([Parameter("max_fit_rms_deg", value=0.001)])[0].successful
    got = harness.frame(1, image_msg(GRAY))
    assert status_of(got)[1] == "rejected: poor_fit"
    assert not harness.node.set_parameters([Parameter("vp_threshold", value="wide")])[0].successful
    assert harness.node.set_parameters([Parameter("max_fit_rms_deg", value=0.6)])[0].successful
    got = harness.frame(2, image_msg(GRAY))
    assert status_of(got)[1] == "accepted"


def test_debug_image_and_counters(harness: Harness) -> None:
    harness.frame(1, image_msg(GRAY))
    debug = harness.wait_for("debug")
    assert (debug.width, debug.height, debug.encoding) == (MODEL.width, MODEL.height, "rgb8")
    rgb = np.frombuffer(debug.data, np.uint8).reshape(debug.height, debug.width, 3)
    assert (rgb == [255, 40, 40]).all(axis=2).sum() > 100  # world-x lines in red
    harness.frame(2, image_msg(np.zeros_like(GRAY)))
    counters = {}
    while counters.get("frames") != "2":
        diag = harness.wait_for("diag")
        counters = {kv.key: kv.value for kv in diag.status[0].values}
    assert counters["accepted"] == "1" and counters["rejected"] == "1" and counters["rejected_black_image"] == "1"
    assert counters["rejected_jump"] == "0" and diag.status[0].name == "vp_attitude_node: counters"


def test_the_mount_parameter_composes_odom_into_the_prior(harness: Harness) -> None:
    """A mount 20 deg off in yaw turns an exact /odom (0.5 deg declared) into a prior 20 deg off."""
    stamp = rclpy.time.Time(seconds=1).to_msg()
    assert harness.node.set_parameters([Parameter("mount_rpy_deg", value=[180.0, 0.0, -70.0])])[0].successful
    got = harness.frame(1, image_msg(GRAY), odom=odometry(stamp, 0.0, 0.5))
    level, message, values = status_of(got)
    assert message == "rejected: jump" and abs(float(values["jump_deg"]) - 20.0) < 1.0
    assert not harness.node.set_parameters([Parameter("mount_rpy_deg", value=[1.0, 2.0])])[0].successful
    assert harness.node.set_parameters([Parameter("mount_rpy_deg", value=[180.0, 0.0, -90.0])])[0].successful
    stamp = rclpy.time.Time(seconds=2).to_msg()
    assert status_of(harness.frame(2, image_msg(GRAY), odom=odometry(stamp, 0.0, 0.5)))[1] == "accepted"
