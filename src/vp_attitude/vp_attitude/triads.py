"""Vanishing directions as the best orthogonal triad (the Manhattan frame among distractors).

The seed's sequential scheme (§3.2) takes the most-voted direction, then the most-voted one
orthogonal to it. A strong non-Manhattan family (an exterior building at another yaw, blind
slats, shadow stripes) can outvote a true direction and take its place. Here several
directions are taken by sequential RANSAC (eq. 3.1-3.3, each removing its voters); every
near-orthogonal pair of them, every candidate with its best orthogonal partner, and the
prediction itself seed an orthogonal triad. The distinct triads are refined on all normals
at once (Gauss-Newton, `refine_all`) and scored on all three axes: sum_j log(1 + n_j), n_j
the planes of axis j at the refit's threshold (eq. 3.2), so a strong family without
orthogonal partners (slanted slats, shadow stripes, an askew building's edges with the
verticals) does not outweigh a complete Manhattan frame. Of the triads inside the jump gate
(squared Mahalanobis distance <= gate_chi2) the best-scored is kept, so the prior
disambiguates only as far as its covariance allows; with none inside the gate the best of
all is returned, for the gate to reject.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.spatial.transform import Rotation

from .edges import cross
from .params import VpParams
from .rotation import order_rotation
from .vanishing import dominant_direction, orthogonal_direction


def candidate_directions(normals: np.ndarray, params: VpParams, rng: np.random.Generator) -> list[np.ndarray]:
    """Up to `triad_candidates` directions, each the most voted among the normals left by the previous."""
    found, left = [], normals
    for _ in range(params.triad_candidates):
        v, inl = dominant_direction(
            left, params.vp_threshold, params.vp_confidence, params.vp_inlier_ratio,
            params.vp_max_iterations, params.min_normal_separation_deg, rng,
        )
        if v is None or inl.sum() < params.min_planes_per_direction:
            break
        found.append(v)
        left = left[~inl]
    return found


ORTHOGONAL_GENERATORS = 128
"""At most this many normals (a random subset) propose a candidate's orthogonal partners: any
member of a family proposes the family's direction, so a family of 1 % of the planes or more
is almost surely proposed, at a fixed cost however cluttered the frame."""


def triad_seeds(
    normals: np.ndarray, candidates: list[np.ndarray], params: VpParams, rng: np.random.Generator
) -> list[np.ndarray]:
    """(3, 3) orthonormal column triads: near-orthogonal candidate pairs, and each candidate with
    its best orthogonal direction among the normals that do not vote for it."""
    seeds = []
    max_dot = math.sin(math.radians(params.max_orthogonality_error_deg))
    for i, a in enumerate(candidates):
        for b in candidates[i + 1:]:
            if abs(float(a @ b)) < max_dot:
                seeds.append(_orthonormal(a, b))
        rest = normals[np.abs(normals @ a) >= params.vp_threshold]
        gen = rest[rng.permutation(len(rest))[:ORTHOGONAL_GENERATORS]]
        b, _ = orthogonal_direction(rest, a, params.vp_threshold, params.min_normal_separation_deg, gen)
        if b is not None:
            seeds.append(_orthonormal(a, b))
    return seeds


def _orthonormal(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Columns a, b made orthogonal to a, a x b."""
    b = b - (b @ a) * a
    b = b / np.sqrt(b @ b)
    c = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    return np.column_stack([a, b, c])


def best_triad(
    normals: np.ndarray, R_prior: np.ndarray, cov_gate: np.ndarray, params: VpParams, rng: np.random.Generator
) -> np.ndarray | None:
    """R_cam_world of the best triad inside the gate (labelled after the prior), or None.
    `cov_gate`: the prior's covariance plus the estimate's (world axes, rad^2)."""
    candidates = candidate_directions(normals, params, rng)
    triads = triad_seeds(normals, candidates, params, rng)
    seeds = np.concatenate([order_rotation(np.stack(triads), R_prior), R_prior[None]]) if triads else R_prior[None]
    R = refine_all(normals, _distinct(seeds), params.vp_threshold, 1)
    R = refine_all(normals, R, params.refine_threshold, 1)
    d = np.abs(normals @ R)
    label = np.where(d.min(axis=2) < params.refine_threshold, d.argmin(axis=2), 3)
    support = (label[..., None] == np.arange(3)).sum(axis=1)
    e = Rotation.from_matrix(R_prior.T @ R).as_rotvec()
    inside = np.einsum("si,si->s", e, np.linalg.solve(cov_gate, e.T).T) <= params.gate_chi2
    score = np.log1p(support).sum(axis=1)
    best = int(np.lexsort((score, inside))[-1])
    return R[best] if score[best] > 0.0 else None


def _distinct(R: np.ndarray, min_deg: float = 1.0) -> np.ndarray:
    """The (S, 3, 3) rotations without those within min_deg of an earlier one."""
    flat = R.reshape(len(R), 9)
    near = flat @ flat.T > 1.0 + 2.0 * np.cos(np.radians(min_deg))  # trace(R_a^T R_b)
    keep = [i for i in range(len(R)) if not near[i, :i].any()]
    return R[keep]


def refine_all(normals: np.ndarray, R: np.ndarray, threshold: float, iterations: int) -> np.ndarray:
    """vanishing.refine_rotation on a stack of (S, 3, 3) rotations at once: Gauss-Newton on the
    normals each labels (|n . r_j| < threshold, the nearest axis), left perturbation; a rotation
    with fewer than 3 labelled normals or a singular system keeps its value."""
    for _ in range(iterations):
        d = normals @ R  # (S, n, 3): n_i . r_j
        label = np.abs(d).argmin(axis=2)
        r = np.take_along_axis(d, label[..., None], axis=2)[..., 0]
        used = np.abs(r) < threshold
        c = np.take_along_axis(R.transpose(0, 2, 1), label[..., None], axis=1)  # (S, n, 3): r_label(i)
        J = cross(c, normals[None]) * used[..., None]
        JtJ = J.transpose(0, 2, 1) @ J
        eig = np.linalg.eigvalsh(JtJ)
        ok = (used.sum(axis=1) >= 3) & (eig[:, 0] > 1e-8 * eig[:, 2])
        step = np.zeros((len(R), 3))
        if ok.any():
            g = np.einsum("sni,sn->si", J[ok], r[ok] * used[ok])
            step[ok] = -np.linalg.solve(JtJ[ok], g[..., None])[..., 0]
        R = Rotation.from_rotvec(step).as_matrix() @ R
    return R
