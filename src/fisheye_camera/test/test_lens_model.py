"""The Kannala-Brandt model against OpenCV's cv2.fisheye, round trips beyond 90 deg, the ideal
case unchanged, calibration files and refusals."""
import math

import cv2
import numpy as np
import pytest
import yaml

from fisheye_camera.camera import FisheyeModel
from fisheye_camera.lenses import corner_field_deg, load_lens, profile_names


def _rays(theta_max: float, n: int = 3000, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    theta = rng.uniform(0.0, theta_max, n)
    phi = rng.uniform(-math.pi, math.pi, n)
    return np.column_stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)]), theta


def _opencv_k(m: FisheyeModel) -> np.ndarray:
    return np.array([[m.fx, 0.0, m.cx], [0.0, m.fy, m.cy], [0.0, 0.0, 1.0]])


def test_profiles_are_the_published_calibrations():
    assert profile_names() == ["t265", "tumvi", "uzhfpv"]
    t265 = load_lens("t265")
    assert (t265.model.width, t265.model.height) == (848, 800) and t265.field_deg == 163.0
    assert t265.model.fx != t265.model.fy and not t265.model.is_ideal
    tumvi = load_lens("tumvi")
    assert (tumvi.model.width, tumvi.model.height) == (512, 512) and tumvi.field_deg == 190.0
    uzh = load_lens("uzhfpv")
    assert uzh.field_deg == pytest.approx(corner_field_deg(uzh.model))


@pytest.mark.parametrize("name", ["t265", "tumvi", "uzhfpv"])
def test_project_matches_opencv_fisheye(name):
    m = load_lens(name).model
    rays, _ = _rays(math.radians(85.0))
    ours = m.project(rays)
    theirs, _ = cv2.fisheye.projectPoints(rays[:, None, :].astype(np.float64), np.zeros(3), np.zeros(3),
                                          _opencv_k(m), np.array(m.d))
    np.testing.assert_allclose(ours, theirs[:, 0, :], atol=1e-6)
    undist = cv2.fisheye.undistortPoints(ours[:, None, :], _opencv_k(m), np.array(m.d),
                                         criteria=(cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 50, 1e-14))
    lifted = m.lift(ours)
    np.testing.assert_allclose(lifted[:, :2] / lifted[:, 2:], undist[:, 0, :], rtol=1e-6, atol=1e-7)


@pytest.mark.parametrize("name", ["t265", "tumvi", "uzhfpv"])
def test_lift_project_round_trip_out_to_the_field_beyond_90_deg(name):
    lens = load_lens(name)
    m = lens.model
    theta_max = math.radians(max(lens.field_deg / 2.0, 100.0))
    rays, theta = _rays(theta_max)
    px = m.project(rays * 2.5)
    np.testing.assert_allclose(m.lift(px), rays, atol=1e-12)
    back = m.project(m.lift(px))
    assert np.abs(back - px).max() < 1e-6
    assert (theta > math.pi / 2).sum() > 100


def test_ideal_case_is_the_seed_model_bit_for_bit():
    m = FisheyeModel.from_camera_info(640, 480, FisheyeModel.default().camera_info_fields()["k"], "equidistant",
                                      [0.0, 0.0, 0.0, 0.0])
    assert m == FisheyeModel.default() and m.is_ideal and m.f == m.fx
    rays, _ = _rays(math.radians(92.5))
    rho = np.hypot(rays[:, 0], rays[:, 1])
    scale = m.f * np.arctan2(rho, rays[:, 2]) / rho
    np.testing.assert_array_equal(m.project(rays), np.column_stack([m.cx + scale * rays[:, 0],
                                                                   m.cy + scale * rays[:, 1]]))
    px = m.project(rays)
    du, dv = px[:, 0] - m.cx, px[:, 1] - m.cy
    r = np.hypot(du, dv)
    s = np.sin(r / m.f) / r
    np.testing.assert_array_equal(m.lift(px), np.column_stack([s * du, s * dv, np.cos(r / m.f)]))
    assert m.fov_rad == 480 / m.f
    assert m.theta_max == pytest.approx(math.radians(92.5), abs=1e-12)


@pytest.mark.parametrize("name", ["t265", "tumvi", "uzhfpv"])
def test_image_circle_is_the_largest_centred_ellipse_in_the_image(name):
    m = load_lens(name).model
    s, c = math.sin(m.theta_max), math.cos(m.theta_max)
    rim = m.project(np.array([[s, 0.0, c], [-s, 0.0, c], [0.0, s, c], [0.0, -s, c]]))
    gaps = np.array([rim[0, 0] - (m.width - 0.5), -0.5 - rim[1, 0], rim[2, 1] - (m.height - 0.5), -0.5 - rim[3, 1]])
    assert gaps.max() == pytest.approx(0.0, abs=1e-9)
    inward = rim + (np.array([m.cx, m.cy]) - rim) * 1e-3
    assert m.in_circle(inward).all() and not m.in_circle(rim + (rim - np.array([m.cx, m.cy])) * 1e-3).any()
    assert not m.in_circle(inward, margin_px=5.0).any()


def test_calibration_files_round_trip(tmp_path):
    m = load_lens("t265").model
    path = tmp_path / "cal.yaml"
    path.write_text(yaml.safe_dump(m.calibration_yaml("t265")))
    back = load_lens(str(path))
    assert back.model == m and back.name == "cal"
    kalibr = {"cam0": {"camera_model": "pinhole", "distortion_model": "equidistant",
                       "intrinsics": [m.fx, m.fy, m.cx, m.cy], "distortion_coeffs": list(m.d),
                       "resolution": [m.width, m.height], "rostopic": "/cam0/image_raw"}}
    assert FisheyeModel.from_calibration(kalibr) == m


@pytest.mark.parametrize("fields, message", [
    (dict(distortion_model="plumb_bob"), "must be 'equidistant'"),
    (dict(K=[0.0, 0, 320, 0, 200, 240, 0, 0, 1]), "focal lengths must be positive"),
    (dict(K=[-200.0, 0, 320, 0, 200, 240, 0, 0, 1]), "focal lengths must be positive"),
    (dict(D=[-0.4, 0.0, 0.0, 0.0]), "non-monotonic"),
    (dict(D=[0.0, 0.0, 0.0, 0.0, 0.1]), "four coefficients"),
    (dict(K=[200.0, 1.0, 320, 0, 200, 240, 0, 0, 1]), "zero skew"),
    (dict(K=[200.0, 0, 900, 0, 200, 240, 0, 0, 1]), "outside"),
    (dict(D=[float("nan"), 0, 0, 0]), "finite"),
])
def test_unusable_cameras_are_refused_with_one_line(fields, message):
    args = dict(width=640, height=480, K=[200.0, 0, 319.5, 0, 200, 239.5, 0, 0, 1], distortion_model="equidistant",
                D=[0.0] * 4) | fields
    with pytest.raises(ValueError, match=message) as info:
        FisheyeModel.from_camera_info(**args)
    assert "\n" not in str(info.value)


def test_kalibr_models_other_than_pinhole_equi_are_refused():
    with pytest.raises(ValueError, match="pinhole-equi"):
        FisheyeModel.from_calibration({"camera_model": "omni", "distortion_model": "radtan", "intrinsics": [1, 2, 3, 4],
                                       "distortion_coeffs": [0, 0, 0, 0], "resolution": [640, 480]})
    with pytest.raises(ValueError, match="neither"):
        load_lens("no_such_lens")
