"""render_node in-process: renders only vision instants, with the odom stamp; 640x480 rgb8
with the image circle where CameraInfo puts it; faults reported on /diagnostics."""
import time

import numpy as np
import pytest
import rclpy
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from fake_povray import fake_povray
from nav_msgs.msg import Odometry
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from sensor_msgs.msg import CameraInfo, Image

from fisheye_camera.camera import FisheyeModel
from fisheye_camera.ros import QOS
from fisheye_render.node import RenderNode, main
from fisheye_render.renderer import PovrayMissing


class Harness:
    """One context, the render node and a probe node publishing odom and recording outputs."""

    def __init__(self, **params) -> None:
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx)
        overrides = [Parameter(k, value=v) for k, v in {"scene": "test_turn", **params}.items()]
        self.node = RenderNode(context=self.ctx, parameter_overrides=overrides)
        self.probe = rclpy.create_node("probe", context=self.ctx)
        self.got: dict[str, list] = {"image": [], "info": [], "diag": []}
        self.probe.create_subscription(Image, "/fisheye/image_raw", self.got["image"].append, QOS)
        self.probe.create_subscription(CameraInfo, "/fisheye/camera_info", self.got["info"].append, QOS)
        self.probe.create_subscription(DiagnosticArray, "/diagnostics", self.got["diag"].append, QOS)
        self.odom_pub = self.probe.create_publisher(Odometry, "/ground_truth/odom", QOS)
        self.executor = SingleThreadedExecutor(context=self.ctx)
        self.executor.add_node(self.node)
        self.executor.add_node(self.probe)
        self.spin_until(lambda: self.odom_pub.get_subscription_count() > 0, 5.0)

    def spin_until(self, done, timeout_s: float) -> bool:
        deadline = time.monotonic() + timeout_s
        while not done() and time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.05)
        return done()

    def publish_odom(self, stamp_ns: int, x: float = 2.0) -> None:
        msg = Odometry()
        msg.header.stamp = Time(sec=stamp_ns // 1_000_000_000, nanosec=stamp_ns % 1_000_000_000)
        msg.header.frame_id, msg.child_frame_id = "world", "base_link"
        msg.pose.pose.position.x, msg.pose.pose.position.z = x, 1.2
        msg.pose.pose.orientation.w = 1.0
        self.odom_pub.publish(msg)

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()
        self.probe.destroy_node()
        rclpy.shutdown(context=self.ctx)


@pytest.fixture
def harness_factory():
    made = []

    def make(**params) -> Harness:
        made.append(Harness(**params))
        return made[-1]

    yield make
    for h in made:
        h.close()


def _ns(stamp) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def test_renders_vision_instants_with_the_odom_stamp(harness_factory):
    h = harness_factory()
    for stamp in (500_000_000, 1_000_000_000, 1_000_000_000, 1_250_000_000):
        h.publish_odom(stamp)
    assert h.spin_until(lambda: h.got["image"] and h.got["info"] and h.got["diag"], 30.0)
    h.spin_until(lambda: False, 0.3)
    assert len(h.got["image"]) == 1 and len(h.got["info"]) == 1 and len(h.got["diag"]) == 1
    image, info, diag = h.got["image"][0], h.got["info"][0], h.got["diag"][0]
    assert _ns(image.header.stamp) == _ns(info.header.stamp) == _ns(diag.header.stamp) == 1_000_000_000
    assert image.header.frame_id == info.header.frame_id == "fisheye_optical_frame"
    assert (image.width, image.height, image.encoding, image.step) == (640, 480, "rgb8", 1920)
    assert info.distortion_model == "equidistant" and list(info.d) == [0.0] * 4
    model = FisheyeModel.from_camera_info(info.width, info.height, info.k, info.distortion_model, info.d)
    assert (model.cx, model.cy) == (319.5, 239.5)
    pixels = np.frombuffer(bytes(image.data), np.uint8).reshape(480, 640, 3)
    v, u = np.mgrid[0:480, 0:640]
    r = np.hypot(u - model.cx, v - model.cy)
    assert pixels[r > 241.0].max() == 0
    assert (pixels[r < 238.0].sum(axis=1) > 0).mean() > 0.99
    status = diag.status[0]
    values = {kv.key: kv.value for kv in status.values}
    assert status.name == "render_node: frame" and status.level == DiagnosticStatus.OK
    assert values["frames_rendered"] == "1" and values["render_failures"] == "0"
    assert float(values["trace_s"]) > 0.0 and float(values["render_wall_s"]) >= float(values["trace_s"])


def test_vision_period_s_selects_the_instants(harness_factory):
    h = harness_factory(vision_period_s=0.25, width=64, height=48)
    for stamp in (300_000_000, 500_000_000, 510_000_000, 750_000_000):
        h.publish_odom(stamp)
    assert h.spin_until(lambda: len(h.got["diag"]) >= 2, 30.0)
    h.spin_until(lambda: False, 0.3)
    assert [_ns(m.header.stamp) for m in h.got["image"]] == [500_000_000, 750_000_000]
    assert (h.got["image"][0].width, h.got["image"][0].height) == (64, 48)


def test_corrupt_render_is_reported_and_never_published(harness_factory, tmp_path, monkeypatch):
    exe = fake_povray(tmp_path, "corrupt", monkeypatch)
    h = harness_factory(povray_executable=exe, width=64, height=48)
    h.publish_odom(2_000_000_000)
    assert h.spin_until(lambda: h.got["diag"], 20.0)
    h.spin_until(lambda: False, 0.3)
    status = h.got["diag"][0].status[0]
    assert _ns(h.got["diag"][0].header.stamp) == 2_000_000_000
    assert status.level == DiagnosticStatus.ERROR and status.name == "render_node: frame"
    assert status.message.startswith("render failed: unreadable output image")
    values = {kv.key: kv.value for kv in status.values}
    assert (values["render_failures"], values["render_retries"], values["frames_rendered"]) == ("1", "1", "0")
    assert h.got["image"] == [] and h.got["info"] == []


def test_missing_povray_is_a_clear_start_up_error(capsys):
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    try:
        with pytest.raises(PovrayMissing, match="Debian package 'povray'"):
            RenderNode(context=ctx, parameter_overrides=[Parameter("povray_executable", value="no-povray-here")])
    finally:
        rclpy.shutdown(context=ctx)
    assert main(["render_node", "--ros-args", "-p", "povray_executable:=no-povray-here"]) == 1
    assert "install the Debian package 'povray'" in capsys.readouterr().err


def test_a_bad_scene_is_one_line_at_start_up(capsys, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("width: 2.4\nheight: 3.0\ncorridors:\n- {start: [0, 0], direction: [1, 0], length: 0}\n")
    assert main(["render_node", "--ros-args", "-p", f"scene:={bad}"]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"render_node: scene file {bad}: corridors[0].length must be a finite number in (0, inf], not 0"]
