"""Camera model: mount, projection/lift round trip beyond 90 deg, CameraInfo fields."""
import math

import numpy as np
import pytest

from fisheye_camera.camera import FisheyeModel
from fisheye_camera.mount import R_BASE_CAM, T_BASE_CAM, R_world_cam, p_world_cam


def _pixel(m: FisheyeModel, point_base) -> np.ndarray:
    """Pixel of a point given in base_link (level vehicle at the origin)."""
    R = R_world_cam(np.eye(3))
    return m.project((R.T @ (np.asarray(point_base, float) - p_world_cam(np.eye(3), np.zeros(3))))[None])[0]


def test_the_mount_looks_down_with_forward_at_the_top_of_the_image():
    m = FisheyeModel.default()
    np.testing.assert_allclose(R_world_cam(np.eye(3))[:, 2], [0.0, 0.0, -1.0])  # optical axis straight down
    np.testing.assert_allclose(_pixel(m, [0.0, 0.0, -1.5]), [m.cx, m.cy], atol=1e-9)  # the floor below: centre
    ahead = _pixel(m, [2.0, 0.0, -1.5])  # ahead of and below the vehicle: top half, on the vertical midline
    assert ahead[1] < m.cy - 50 and ahead[0] == pytest.approx(m.cx)
    right = _pixel(m, [0.0, -2.0, -1.5])  # to the vehicle's right (-y_base): right half of the image
    assert right[0] > m.cx + 50 and right[1] == pytest.approx(m.cy)
    level = _pixel(m, [5.0, 0.0, T_BASE_CAM[2]])  # level with the lens, ahead: on the 90 deg circle
    assert m.cy - level[1] == pytest.approx(m.f * math.pi / 2)
    assert np.linalg.det(R_BASE_CAM) == pytest.approx(1.0)


def test_default_model():
    m = FisheyeModel.default()
    assert (m.width, m.height) == (640, 480)
    assert m.f == pytest.approx(240.0 / math.radians(92.5))
    assert (m.cx, m.cy) == (319.5, 239.5)
    assert m.fov_rad == pytest.approx(math.radians(185.0))


def test_project_lift_round_trip_beyond_90_degrees():
    m = FisheyeModel.default()
    rng = np.random.default_rng(0)
    theta = rng.uniform(0.0, math.radians(92.5), 2000)
    phi = rng.uniform(-math.pi, math.pi, 2000)
    rays = np.column_stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)])
    px = m.project(rays * 3.0)
    np.testing.assert_allclose(np.hypot(px[:, 0] - m.cx, px[:, 1] - m.cy), m.f * theta, atol=1e-9)
    np.testing.assert_allclose(m.lift(px), rays, atol=1e-12)
    assert (theta > math.pi / 2).sum() > 30
    assert m.in_circle(px).all()


def test_axis_and_image_directions():
    m = FisheyeModel.default()
    np.testing.assert_allclose(m.project(np.array([[0.0, 0.0, 1.0]])), [[319.5, 239.5]])
    right = m.project(np.array([[1.0, 0.0, 0.0]]))[0]
    assert right[0] == pytest.approx(319.5 + m.f * math.pi / 2) and right[1] == pytest.approx(239.5)
    np.testing.assert_allclose(m.lift(np.array([[319.5, 239.5]])), [[0.0, 0.0, 1.0]])


def test_camera_info_fields_round_trip():
    m = FisheyeModel.default(320, 240, 185.0)
    info = m.camera_info_fields()
    assert info["distortion_model"] == "equidistant" and info["d"] == [0.0] * 4
    assert info["k"][2] == 159.5 and info["k"][5] == 119.5 and len(info["p"]) == 12
    back = FisheyeModel.from_camera_info(info["width"], info["height"], info["k"], info["distortion_model"], info["d"])
    assert back == m
    with pytest.raises(ValueError):
        FisheyeModel.from_camera_info(320, 240, info["k"], "plumb_bob", info["d"])
    with pytest.raises(ValueError, match="non-monotonic"):
        FisheyeModel.from_camera_info(320, 240, info["k"], "equidistant", [-0.5, 0, 0, 0])
    cal = m.calibration_yaml()
    assert cal["image_width"] == 320 and cal["camera_matrix"]["data"] == info["k"]
