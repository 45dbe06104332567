"""Stage 4: R_cam_world from unordered, unsigned directions (seed §3.2 step 10).

The three directions come in arbitrary order and sign. Of the 24 right-handed signed
permutations, take the one closest to the predicted rotation (the previous estimate,
or /odom composed with the camera mount for the first frame), then project on SO(3).
"""
from __future__ import annotations

import itertools

import numpy as np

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
    return float(np.degrees(np.linalg.norm(log_map(R_a.T @ R_b))))


def exp_map(w: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 3, 3) of rotation vectors (..., 3), Rodrigues' formula
    I + sin(t)/t [w]x + (1 - cos t)/t^2 [w]x^2 (series below 1e-4 rad)."""
    w = np.asarray(w, dtype=float)
    t2 = np.einsum("...i,...i->...", w, w)
    t = np.sqrt(t2)
    small = t < 1e-4
    safe = np.where(small, 1.0, t)
    a = np.where(small, 1.0 - t2 / 6.0, np.sin(safe) / safe)
    b = np.where(small, 0.5 - t2 / 24.0, (1.0 - np.cos(safe)) / (safe * safe))
    zero = np.zeros_like(t)
    K = np.stack([zero, -w[..., 2], w[..., 1], w[..., 2], zero, -w[..., 0], -w[..., 1], w[..., 0], zero], axis=-1)
    K = K.reshape(*w.shape[:-1], 3, 3)
    return np.eye(3) + a[..., None, None] * K + b[..., None, None] * (K @ K)


def log_map(R: np.ndarray) -> np.ndarray:
    """Rotation vectors (..., 3) of rotation matrices (..., 3, 3), angle in [0, pi], through the unit
    quaternion taken from the largest of trace and diagonal (Shepperd's method, exact near pi)."""
    R = np.asarray(R, dtype=float)
    r = {(i, j): R[..., i, j] for i in range(3) for j in range(3)}
    tr = r[0, 0] + r[1, 1] + r[2, 2]
    cases = np.stack([
        np.stack([1.0 + tr, r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]], axis=-1),
        np.stack([r[2, 1] - r[1, 2], 1.0 + 2.0 * r[0, 0] - tr, r[0, 1] + r[1, 0], r[0, 2] + r[2, 0]], axis=-1),
        np.stack([r[0, 2] - r[2, 0], r[0, 1] + r[1, 0], 1.0 + 2.0 * r[1, 1] - tr, r[1, 2] + r[2, 1]], axis=-1),
        np.stack([r[1, 0] - r[0, 1], r[0, 2] + r[2, 0], r[1, 2] + r[2, 1], 1.0 + 2.0 * r[2, 2] - tr], axis=-1),
    ], axis=-2)
    pick = np.stack([tr, r[0, 0], r[1, 1], r[2, 2]], axis=-1).argmax(axis=-1)
    q = np.take_along_axis(cases, pick[..., None, None], axis=-2)[..., 0, :]
    q *= np.where(q[..., :1] < 0.0, -1.0, 1.0) / np.linalg.norm(q, axis=-1, keepdims=True)
    s = np.linalg.norm(q[..., 1:], axis=-1)
    scale = np.where(s > 1e-12, 2.0 * np.arctan2(s, q[..., 0]) / np.maximum(s, 1e-300), 2.0)
    return q[..., 1:] * scale[..., None]
