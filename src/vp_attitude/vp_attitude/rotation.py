"""Stage 4: R_cam_world from unordered, unsigned directions (seed §3.2 step 10).

The three directions come in arbitrary order and sign. Of the 24 right-handed signed
permutations, take the one closest to the predicted rotation (the previous estimate,
or /odom composed with the camera mount for the first frame), then project on SO(3).
"""
from __future__ import annotations

import itertools

import numpy as np
from scipy.spatial.transform import Rotation

_SIGNED_PERMUTATIONS: np.ndarray = np.array(
    [
        np.eye(3)[:, list(perm)] * np.array(signs)
        for perm in itertools.permutations(range(3))
        for signs in itertools.product((1.0, -1.0), repeat=3)
        if np.linalg.det(np.eye(3)[:, list(perm)] * np.array(signs)) > 0
    ]
)


def project_to_so3(M: np.ndarray) -> np.ndarray:
    """Nearest rotation (Frobenius) to M, (3, 3) or a stack (..., 3, 3)."""
    U, _, Vt = np.linalg.svd(M)
    U[..., :, 2] *= np.sign(np.linalg.det(U @ Vt))[..., None]
    return U @ Vt


def order_rotation(directions: np.ndarray, R_prior: np.ndarray) -> np.ndarray:
    """Columns of `directions` (camera frame; (3, 3) or a stack (..., 3, 3)) signed and ordered as the
    world axes of R_prior.

    Picks the right-handed signed permutation P maximising trace(P^T D^T R_prior), i.e.
    the labelling closest to the prior, and returns the nearest rotation to D P.
    """
    D = np.array(directions, dtype=float)
    D[..., :, 2] *= np.where(np.linalg.det(D) < 0.0, -1.0, 1.0)[..., None]
    candidates = D[..., None, :, :] @ _SIGNED_PERMUTATIONS
    best = np.einsum("...kij,ij->...k", candidates, R_prior).argmax(axis=-1)
    return project_to_so3(np.take_along_axis(candidates, best[..., None, None, None], axis=-3)[..., 0, :, :])


def rotation_angle_deg(R_a: np.ndarray, R_b: np.ndarray) -> float:
    """Angle of R_a^T R_b in degrees."""
    return float(np.degrees(Rotation.from_matrix(R_a.T @ R_b).magnitude()))
