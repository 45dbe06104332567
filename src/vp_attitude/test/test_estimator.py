"""estimate_attitude end to end on synthetic fisheye images, the predictor and the CLI."""
from __future__ import annotations

import cv2
import numpy as np
import pytest
import yaml
from scipy.spatial.transform import Rotation
from synthetic import camera_rotation, corridor_segments, render_lines

from fisheye_camera.camera import FisheyeModel
from fisheye_camera.mount import R_BASE_CAM
from vp_attitude.estimate_cli import main as estimate_main
from vp_attitude.estimator import draw_debug, estimate_attitude, frame_rng
from vp_attitude.params import VpParams
from vp_attitude.prediction import AttitudePredictor, OdomAttitude, Prior
from vp_attitude.rotation import rotation_angle_deg
from vp_attitude.uncertainty import isotropic

MODEL = FisheyeModel.default()
PARAMS = VpParams.load()
SEGMENTS = corridor_segments()


def flight_pose(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Random flight-like R_cam_world and camera position."""
    roll, pitch = np.radians(rng.uniform(-12.0, 12.0, 2))
    R = camera_rotation(roll, pitch, rng.uniform(-np.pi, np.pi))
    return R, np.array([rng.uniform(0.0, 30.0), rng.uniform(-0.6, 0.6), rng.uniform(0.8, 2.2)])


def test_accuracy_on_synthetic_corridor() -> None:
    rng = np.random.default_rng(11)
    errors = []
    for k in range(6):
        R, pos = flight_pose(rng)
        prior = Rotation.from_euler("xyz", rng.uniform(-4, 4, 3), degrees=True).as_matrix() @ R
        res = estimate_attitude(render_lines(MODEL, R, pos, SEGMENTS), MODEL, prior, PARAMS, frame_rng(0, k))
        assert res.accepted, res.reason
        errors.append(rotation_angle_deg(res.R_cam_world, R))
        assert min(res.planes_per_direction) >= 3
    assert np.median(errors) < 0.3 and max(errors) < 0.6


def test_deterministic_for_a_seed_and_debug_colours() -> None:
    R, pos = flight_pose(np.random.default_rng(12))
    img = render_lines(MODEL, R, pos, SEGMENTS)
    a = estimate_attitude(img, MODEL, R, PARAMS, frame_rng(3, 100))
    b = estimate_attitude(img, MODEL, R, PARAMS, frame_rng(3, 100))
    assert np.array_equal(a.R_cam_world, b.R_cam_world) and a.planes == b.planes
    dbg = draw_debug(img, MODEL, a)
    assert dbg.shape == (MODEL.height, MODEL.width, 3)
    for colour in ([255, 40, 40], [40, 230, 40], [60, 120, 255]):
        assert (dbg == colour).all(axis=2).sum() > 100


def test_rejections() -> None:
    R, pos = flight_pose(np.random.default_rng(13))
    img = render_lines(MODEL, R, pos, SEGMENTS)
    rng = np.random.default_rng(0)
    assert estimate_attitude(np.zeros_like(img), MODEL, R, PARAMS, rng).reason == "black_image"
    assert estimate_attitude(img[:200], MODEL, R, PARAMS, rng).reason == "size_mismatch"
    far = Rotation.from_euler("z", 20.0, degrees=True).as_matrix() @ R
    res = estimate_attitude(img, MODEL, far, PARAMS, rng)
    assert res.reason == "jump" and not res.accepted
    assert rotation_angle_deg(res.R_cam_world, R) < 0.5  # still labelled right: within 45 deg
    flat = np.full_like(img, 128)
    assert estimate_attitude(flat, MODEL, R, PARAMS, rng).reason == "few_planes"


def test_predictor_carries_estimate_with_odom_and_restarts() -> None:
    bias = Rotation.from_euler("z", 4.0, degrees=True).as_matrix()  # /odom's constant yaw error (world side)
    R0, R1 = camera_rotation(0.02, 0.0, 0.3), camera_rotation(0.05, -0.03, 0.6)
    odom_cov, est_cov, default = isotropic(1.0), isotropic(0.3), isotropic(2.0)
    pred = AttitudePredictor()
    first = pred.predict(OdomAttitude(R0 @ bias, odom_cov), default)
    assert rotation_angle_deg(first.R_cam_world, R0 @ bias) < 1e-6  # first frame: /odom
    np.testing.assert_allclose(first.cov_world, odom_cov)
    pred.update(Prior(R0, est_cov), OdomAttitude(R0 @ bias, odom_cov), reinit_after=3)
    carried = pred.predict(OdomAttitude(R1 @ bias, None), default)
    assert rotation_angle_deg(carried.R_cam_world, R1) < 1e-6  # the bias cancels
    np.testing.assert_allclose(carried.cov_world, default + odom_cov + est_cov)  # no declared covariance now
    for _ in range(3):
        pred.update(None, OdomAttitude(R1 @ bias), reinit_after=3)
    assert rotation_angle_deg(pred.predict(OdomAttitude(R1 @ bias), default).R_cam_world, R1 @ bias) < 1e-6
    level = AttitudePredictor().predict(None, default)
    assert rotation_angle_deg(level.R_cam_world, R_BASE_CAM.T) < 1e-6
    np.testing.assert_allclose(level.cov_world, default)


def test_estimate_cli(tmp_path, capsys) -> None:
    R = camera_rotation(np.radians(4.0), np.radians(-6.0), np.radians(20.0))
    img = render_lines(MODEL, R, np.array([12.0, 0.2, 1.4]), SEGMENTS)
    cv2.imwrite(str(tmp_path / "frame.png"), img)
    (tmp_path / "cam.yaml").write_text(yaml.safe_dump(MODEL.calibration_yaml()))
    code = estimate_main(
        [str(tmp_path / "frame.png"), "--camera-info", str(tmp_path / "cam.yaml"),
         "--prior-rpy", "0", "0", "40", "--debug", str(tmp_path / "dbg.png")]
    )
    out = capsys.readouterr().out
    assert code == 0 and "result: accepted" in out
    rpy = [float(v) for v in out.split("vehicle roll pitch yaw (deg):")[1].split()[:3]]
    assert np.allclose(rpy, [4.0, -6.0, 20.0], atol=0.5)
    assert cv2.imread(str(tmp_path / "dbg.png")).shape == (480, 640, 3)
    with pytest.raises(SystemExit):
        estimate_main([str(tmp_path / "missing.png"), "--camera-info", str(tmp_path / "cam.yaml")])


def test_labels_stay_right_through_a_90_degree_turn() -> None:
    """Frames every 15 deg of yaw from 0 to 90 (a left turn); prior from the predictor with an /odom
    that has a constant 5 deg yaw error: every estimate is accepted and equals the truth, labels included."""
    bias = Rotation.from_euler("z", 5.0, degrees=True).as_matrix()
    pred = AttitudePredictor()
    for k, yaw in enumerate(np.radians(np.arange(0.0, 91.0, 15.0))):
        R = camera_rotation(np.radians(3.0), np.radians(-4.0), yaw)
        odom = OdomAttitude(R @ bias, isotropic(3.0))
        prior = pred.predict(odom, isotropic(PARAMS.default_prior_sigma_deg))
        img = render_lines(MODEL, R, np.array([20.0, 0.3, 1.4]), SEGMENTS)
        res = estimate_attitude(img, MODEL, prior.R_cam_world, PARAMS, frame_rng(0, k), prior.cov_world)
        pred.update(res.as_prior(), odom, PARAMS.reinit_after_rejections)
        assert res.accepted, (k, res.reason)
        assert rotation_angle_deg(res.R_cam_world, R) < 0.5
    assert res.R_cam_world[0, 0] > 0.99  # facing +y after the turn: world +x is the camera's +x
