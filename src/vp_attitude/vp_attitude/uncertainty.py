"""The attitude's uncertainty: the refit's covariance, /odom's declared one, and the jump gate.

The seed bounds the jump to the prediction by a fixed angle (§3.2, step 10); here the
bound is a chi-square gate on the squared Mahalanobis distance between the estimate and
the prediction, under the covariance the prior declares plus the estimate's own.
Orientation errors are rotation vectors about the world's fixed axes (the convention of
Odometry.pose.covariance), in rad^2: R_cam_world_true = R_cam_world exp(-[delta]x).
"""
from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from scipy.spatial.transform import Rotation

from .vanishing import normal_equations


def isotropic(sigma_deg: float) -> np.ndarray:
    """sigma^2 I, sigma in degrees, as rad^2."""
    return math.radians(sigma_deg) ** 2 * np.eye(3)


def odom_attitude_covariance(pose_covariance: Sequence[float]) -> np.ndarray | None:
    """The orientation block (rows and columns 3-5) of a 6x6 row-major pose covariance, or None
    when it declares nothing usable: all zeros, non-finite, or not positive definite."""
    full = np.asarray(pose_covariance, dtype=float).reshape(6, 6)
    block = full[3:, 3:]
    if not np.isfinite(block).all() or not block.any():
        return None
    block = 0.5 * (block + block.T)
    if np.linalg.eigvalsh(block)[0] <= 0.0:
        return None
    return block


def refit_covariance(
    normals: np.ndarray, weights: np.ndarray, labels: np.ndarray, R_cam_world: np.ndarray, floor_deg: float
) -> np.ndarray | None:
    """Covariance of the joint weighted refit (vanishing.refine_rotation) about the camera's axes, rad^2.

    Gauss-Newton at the optimum with weights known up to scale: s^2 (J^T W J)^-1 with
    J_i = r_label(i) x n_i and s^2 = sum w_i r_i^2 / (n - 3) over the n labelled planes, plus
    floor^2 I. Left perturbation R_cam_world <- exp([d]x) R_cam_world, the convention of a pose's
    covariance in its header frame (fisheye_optical_frame). None with fewer than 4 labelled planes
    or on a singular geometry (all planes of one direction).
    """
    system = normal_equations(normals, weights, labels, R_cam_world) if (labels >= 0).sum() >= 4 else None
    if system is None:
        return None
    r, _, JtWJ = system
    s2 = float(weights[labels >= 0] @ (r * r)) / (len(r) - 3)
    return s2 * np.linalg.inv(JtWJ) + isotropic(floor_deg)


def camera_to_world(cov_cam: np.ndarray, R_cam_world: np.ndarray) -> np.ndarray:
    """A camera-frame orientation covariance about the world's axes: R^T cov R."""
    return R_cam_world.T @ cov_cam @ R_cam_world


def attitude_error(R_est: np.ndarray, R_pred: np.ndarray) -> np.ndarray:
    """Rotation vector (world axes, rad) of R_pred^T R_est, both R_cam_world."""
    return Rotation.from_matrix(R_pred.T @ R_est).as_rotvec()


def mahalanobis2(R_est: np.ndarray, R_pred: np.ndarray, cov_world: np.ndarray) -> float:
    """Squared Mahalanobis distance of the estimate from the prediction (chi-square, 3 dof)."""
    e = attitude_error(R_est, R_pred)
    return float(e @ np.linalg.solve(cov_world, e))
