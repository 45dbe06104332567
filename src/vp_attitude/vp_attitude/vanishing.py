"""Stage 3: vanishing (dominant) directions from projection-plane normals, seed §3.2.

A direction v shared by parallel lines lies in all their projection planes, so
n_i . v = 0 (eq. 3.2). Sequential RANSAC: v = n1 x n2 (eq. 3.1) from random pairs,
votes |n_i . v| < threshold, iterations from eq. 3.3, SVD refit on the votes; the
votes are removed and the next direction is searched orthogonal to the first.
"""
from __future__ import annotations

import math

import numpy as np

from .edges import cross, norm
from .great_circles import smallest_eigvec


def ransac_iterations(confidence: float, inlier_ratio: float, sample_size: int = 2) -> int:
    """k = log(1 - p) / log(1 - w^s), eq. 3.3 (at least 1)."""
    w_s = inlier_ratio**sample_size
    if w_s >= 1.0:
        return 1
    if w_s <= 0.0:
        raise ValueError("inlier_ratio must be positive")
    return max(1, math.ceil(math.log(1.0 - confidence) / math.log(1.0 - w_s)))


def refit_direction(normals: np.ndarray) -> np.ndarray:
    """Least-squares v minimising sum (n_i . v)^2 with |v| = 1 (SVD, seed step 7)."""
    return smallest_eigvec(normals.T @ normals)


def dominant_direction(
    normals: np.ndarray,
    threshold: float,
    confidence: float,
    inlier_ratio: float,
    max_iterations: int,
    min_separation_deg: float,
    rng: np.random.Generator,
) -> tuple[np.ndarray | None, np.ndarray]:
    """RANSAC for the direction most normals are orthogonal to; (v, inlier mask)."""
    n = len(normals)
    none = np.zeros(n, dtype=bool)
    if n < 2:
        return None, none
    k = min(ransac_iterations(confidence, inlier_ratio), max_iterations)
    pairs = rng.integers(0, n, size=(k, 2))
    v = cross(normals.take(pairs[:, 0], axis=0), normals.take(pairs[:, 1], axis=0))
    best = _most_voted(normals, v, threshold, min_separation_deg)
    if best is None:
        return None, none
    return _refit(normals, best, threshold)


def orthogonal_direction(
    normals: np.ndarray, first: np.ndarray, threshold: float, min_separation_deg: float,
    generators: np.ndarray | None = None,
) -> tuple[np.ndarray | None, np.ndarray]:
    """Best direction orthogonal to `first`: every normal n (of `generators`, default all)
    gives v = first x n, voted on by all normals."""
    gen = normals if generators is None else generators
    best = _most_voted(normals, cross(first, gen), threshold, min_separation_deg)
    if best is None:
        return None, np.zeros(len(normals), dtype=bool)
    v2, inl = _refit(normals, best, threshold)
    v2 = v2 - (v2 @ first) * first
    return v2 / np.linalg.norm(v2), inl


def _most_voted(normals: np.ndarray, v: np.ndarray, threshold: float, min_separation_deg: float) -> np.ndarray | None:
    """Of the candidate directions v = n_a x n_b (eq. 3.1), the unit one most normals vote for
    (|n . v| < threshold, eq. 3.2); near-parallel pairs (short v) are discarded."""
    v_norm = norm(v)
    ok = v_norm > math.sin(math.radians(min_separation_deg))
    if not ok.any():
        return None
    v = v.compress(ok, axis=0) / v_norm.compress(ok)[:, None]
    dots = v.astype(np.float32) @ normals.astype(np.float32).T  # votes at ~0.1 need no double precision
    votes = (np.abs(dots, out=dots) < threshold).view(np.uint8).sum(axis=1, dtype=np.int32)
    return v[np.argmax(votes)]


def _refit(normals: np.ndarray, v: np.ndarray, threshold: float) -> tuple[np.ndarray, np.ndarray]:
    """SVD refit of v on its voters, then the voters of the refit."""
    inl = np.abs(normals @ v) < threshold
    if inl.sum() >= 2:
        v = refit_direction(normals[inl])
        inl = np.abs(normals @ v) < threshold
    return v, inl


def three_directions(
    normals: np.ndarray,
    threshold: float,
    confidence: float,
    inlier_ratio: float,
    max_iterations: int,
    min_separation_deg: float,
    rng: np.random.Generator,
) -> np.ndarray | None:
    """(3, 3) columns v1, v2, v3 = v1 x v2 (arbitrary order and sign), or None."""
    v1, inl1 = dominant_direction(
        normals, threshold, confidence, inlier_ratio, max_iterations, min_separation_deg, rng
    )
    if v1 is None:
        return None
    rest = normals[~inl1]
    v2, _ = orthogonal_direction(rest, v1, threshold, min_separation_deg)
    if v2 is None:
        return None
    return np.column_stack([v1, v2, np.cross(v1, v2)])


def label_planes(normals: np.ndarray, R: np.ndarray, threshold: float) -> np.ndarray:
    """Column j of R each normal is orthogonal to (|n . r_j| < threshold, the nearest), else -1."""
    if len(normals) == 0:
        return np.zeros(0, dtype=np.int64)
    d = np.abs(normals @ R)
    label = np.argmin(d, axis=1)
    label[d[np.arange(len(normals)), label] >= threshold] = -1
    return label


CAUCHY_C = 2.385
"""Scale of the Cauchy weights in refine_rotation (95 % efficiency on Gaussian residuals)."""


def refine_rotation(
    normals: np.ndarray, weights: np.ndarray, R: np.ndarray, threshold: float, iterations: int = 4
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Joint robust least squares: min sum w_i rho(n_i . R e_label(i)) over R in SO(3), by Gauss-Newton
    iteratively reweighted (each step weighs plane i by cauchy_weights).

    Returns the refined R, the labels of its inliers and the weights of the last step (0 for the
    unlabelled). Left perturbation R <- exp([d]x) R: the residual changes by d . (r_j x n_i).
    """
    labels = label_planes(normals, R, threshold)
    used = weights
    for _ in range(iterations):
        system = normal_equations(normals, weights, labels, R)
        if system is None:
            break
        r, J, _ = system
        w = cauchy_weights(weights[labels >= 0], r)
        d = -np.linalg.solve((J * w[:, None]).T @ J, J.T @ (w * r))
        used = np.zeros(len(normals))
        used[labels >= 0] = w
        R = _exp(d) @ R
        labels = label_planes(normals, R, threshold)
    return R, labels, used


def cauchy_weights(weights: np.ndarray, residuals: np.ndarray) -> np.ndarray:
    """w_i / (1 + z_i^2 / CAUCHY_C^2), z_i^2 = w_i r_i^2 / s^2: each plane's residual against the scale
    its weight implies (s^2 = sum w r^2 / n). A plane far off for its weight (a long distractor line
    within the threshold of an axis) loses its pull."""
    wr2 = weights * residuals * residuals
    s2 = float(wr2.sum()) / max(1, len(wr2))
    return weights / (1.0 + wr2 / (CAUCHY_C**2 * s2)) if s2 > 0.0 else weights


def normal_equations(
    normals: np.ndarray, weights: np.ndarray, labels: np.ndarray, R: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """Residuals r_i = n_i . r_label(i) of the labelled normals, their Jacobian J_i = r_label(i) x n_i
    for R <- exp([d]x) R, and J^T W J (W = diag of their weights); None with fewer than 3 labelled
    normals or a near-singular J^T W J (smallest eigenvalue below 1e-8 of the largest, as
    triads.refine_all)."""
    use = labels >= 0
    if use.sum() < 3:
        return None
    n = normals[use]
    c = R[:, labels[use]].T
    J = cross(c, n)
    JtWJ = (J * weights[use][:, None]).T @ J
    eig = np.linalg.eigvalsh(JtWJ)
    if not eig[0] > 1e-8 * eig[2]:
        return None
    return np.einsum("ij,ij->i", n, c), J, JtWJ


def _exp(w: np.ndarray) -> np.ndarray:
    """Rodrigues' formula."""
    theta = float(np.linalg.norm(w))
    K = np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])
    if theta < 1e-12:
        return np.eye(3) + K
    K /= theta
    return np.eye(3) + math.sin(theta) * K + (1.0 - math.cos(theta)) * K @ K
