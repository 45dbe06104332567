"""The orthogonal-triad search and the jump gate on synthetic plane normals (distractor families)."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation
from synthetic import camera_rotation

from vp_attitude.estimator import VpResult, attitude_from_planes
from vp_attitude.params import VpParams
from vp_attitude.rotation import rotation_angle_deg
from vp_attitude.uncertainty import isotropic, mahalanobis2, odom_attitude_covariance, refit_covariance

PARAMS = VpParams.load()
R_TRUE = camera_rotation(np.radians(4.0), np.radians(-6.0), np.radians(25.0))


def family(direction_world: np.ndarray, count: int, rng: np.random.Generator, noise_deg: float = 0.1) -> np.ndarray:
    """Camera-frame normals of `count` lines along a world direction (projection planes through it)."""
    d = R_TRUE @ (direction_world / np.linalg.norm(direction_world))
    n = np.cross(d, rng.standard_normal((count, 3)))
    n += np.radians(noise_deg) * rng.standard_normal((count, 3)) * np.linalg.norm(n, axis=1, keepdims=True)
    return n / np.linalg.norm(n, axis=1, keepdims=True)


def evidence(normals: np.ndarray) -> VpResult:
    """line_planes' output for these normals, from a 640x480 image (0.386 deg per pixel), every
    plane of 40 pixels over 15 deg (equal weights)."""
    return VpResult(accepted=False, reason="planes", planes=len(normals), plane_normals=normals,
                    plane_labels=np.full(len(normals), -1, np.int64), plane_support=np.full(len(normals), 40),
                    plane_length_deg=np.full(len(normals), 15.0), pixel_deg=0.386)


def distractor_scene(rng: np.random.Generator, yaw_deg: float = 35.0) -> np.ndarray:
    """World x with 4 lines, y 40, z 60, and a horizontal family at yaw_deg with 90 lines plus 15
    of its perpendicular (an exterior building), and 20 random clutter planes."""
    yaw = np.radians(yaw_deg)
    parts = [
        family(np.array([1.0, 0.0, 0.0]), 4, rng),
        family(np.array([0.0, 1.0, 0.0]), 40, rng),
        family(np.array([0.0, 0.0, 1.0]), 60, rng),
        family(np.array([np.cos(yaw), np.sin(yaw), 0.0]), 90, rng),
        family(np.array([-np.sin(yaw), np.cos(yaw), 0.0]), 15, rng),
    ]
    clutter = rng.standard_normal((20, 3))
    return rng.permutation(np.concatenate(parts + [clutter / np.linalg.norm(clutter, axis=1, keepdims=True)]))


@pytest.mark.parametrize("seed", range(5))
def test_distractor_with_more_support_than_a_true_direction_still_gives_the_right_triad(seed: int) -> None:
    rng = np.random.default_rng(seed)
    normals = distractor_scene(rng)
    prior = Rotation.from_rotvec(np.radians([1.5, -2.0, 4.0])).as_matrix() @ R_TRUE  # ~1.5 sigma off
    cov = isotropic(3.0)
    triads = attitude_from_planes(evidence(normals), prior, PARAMS, np.random.default_rng(seed), cov)
    assert triads.accepted, triads.reason
    assert rotation_angle_deg(triads.R_cam_world, R_TRUE) < 0.2
    x, y, z = triads.planes_per_direction  # the families, plus the clutter planes that happen to fit
    assert 4 <= x <= 10 and 40 <= y <= 48 and 60 <= z <= 68
    sequential = attitude_from_planes(evidence(normals), prior, PARAMS.replace(method="sequential"),
                                      np.random.default_rng(seed), cov)
    assert rotation_angle_deg(sequential.R_cam_world, R_TRUE) > 20.0  # the seed's scheme takes the distractor
    assert sequential.reason == "jump"


def test_an_uninformative_prior_lets_support_decide() -> None:
    """With a 45 deg sigma the gate holds every triad: the better-supported distractor wins."""
    normals = distractor_scene(np.random.default_rng(7))
    res = attitude_from_planes(evidence(normals), R_TRUE, PARAMS, np.random.default_rng(7), isotropic(45.0))
    assert abs(rotation_angle_deg(res.R_cam_world, R_TRUE) - 35.0) < 1.0


def test_a_prior_three_sigma_off_is_accepted_and_a_wrong_triad_outside_the_gate_rejected() -> None:
    rng = np.random.default_rng(3)
    normals = np.concatenate([family(np.eye(3)[j], 40, rng) for j in range(3)])
    sigma = 3.0
    off = Rotation.from_rotvec(np.radians(3.0 * sigma) * np.array([0.0, 0.6, 0.8])).as_matrix() @ R_TRUE
    ok = attitude_from_planes(evidence(normals), off, PARAMS, np.random.default_rng(0), isotropic(sigma))
    assert ok.accepted and rotation_angle_deg(ok.R_cam_world, R_TRUE) < 0.2
    assert ok.jump_chi2 == pytest.approx(9.0, rel=0.05)
    far = Rotation.from_euler("z", 30.0, degrees=True).as_matrix() @ R_TRUE  # every triad ~30 deg = 15 sigma
    wrong = attitude_from_planes(evidence(normals), far, PARAMS, np.random.default_rng(0), isotropic(2.0))
    assert wrong.reason == "jump" and wrong.jump_chi2 > 200.0


def test_refit_covariance_matches_the_scatter_of_repeated_fits() -> None:
    """Monte Carlo: 300 fits with 0.3 deg normal noise and floor 0; the predicted per-axis sigma
    is within 20 % of the observed one."""
    params = PARAMS.replace(attitude_sigma_floor_px=0.0)
    errors, predicted = [], []
    for k in range(300):
        rng = np.random.default_rng(100 + k)
        normals = np.concatenate([family(np.eye(3)[j], 30, rng, noise_deg=0.3) for j in range(3)])
        res = attitude_from_planes(evidence(normals), R_TRUE, params, rng, isotropic(2.0))
        errors.append(Rotation.from_matrix(res.R_cam_world @ R_TRUE.T).as_rotvec())
        predicted.append(np.diag(res.cov_cam))
    observed = np.std(errors, axis=0)
    assert np.allclose(np.sqrt(np.mean(predicted, axis=0)), observed, rtol=0.2)


def test_odom_covariance_block_and_fallbacks() -> None:
    cov = np.zeros((6, 6))
    assert odom_attitude_covariance(cov.ravel()) is None                      # all zeros: undeclared
    cov[3:, 3:] = np.diag([1e-4, 2e-4, 3e-4])
    cov[0, 0] = 5.0                                                          # position: ignored
    np.testing.assert_allclose(odom_attitude_covariance(cov.ravel()), np.diag([1e-4, 2e-4, 3e-4]))
    cov[5, 5] = -1.0
    assert odom_attitude_covariance(cov.ravel()) is None                      # not positive definite
    cov[5, 5] = np.nan
    assert odom_attitude_covariance(cov.ravel()) is None


def test_gate_distance_and_degenerate_refit() -> None:
    R = Rotation.from_euler("x", 6.0, degrees=True).as_matrix() @ R_TRUE
    assert mahalanobis2(R, R_TRUE, isotropic(2.0)) == pytest.approx(9.0, rel=1e-6)
    normals = family(np.eye(3)[2], 20, np.random.default_rng(0))
    assert refit_covariance(normals, np.ones(20), np.full(20, 2), R_TRUE, 0.2) is None  # one family: singular
