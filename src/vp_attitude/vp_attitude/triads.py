"""Vanishing directions as the best orthogonal triad (the Manhattan frame among distractors).

The seed's sequential scheme (§3.2) takes the most-voted direction, then the most-voted one
orthogonal to it. A strong non-Manhattan family (an exterior building at another yaw, blind
slats, shadow stripes) can outvote a true direction and take its place. Here several
directions are taken by sequential RANSAC (eq. 3.1-3.3, each removing its voters); every
near-orthogonal pair of them, every candidate with its best orthogonal partner, and the
prediction itself seed an orthogonal triad, refined on all normals (Gauss-Newton). Each
triad is refined on the normals and scored by its support on all three axes (triad_score,
eq. 3.2 at the refit's threshold); of the triads inside the jump gate (squared Mahalanobis
distance <= gate_chi2) the best-scored is kept, so the prior disambiguates only as far as
its covariance allows. With none inside the gate the best of all is returned, for the gate
to reject.
"""
from __future__ import annotations

import math

import numpy as np
from scipy.spatial.transform import Rotation

from .params import VpParams
from .rotation import order_rotation
from .vanishing import dominant_direction, orthogonal_direction, refine_rotation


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
    b = b / np.linalg.norm(b)
    return np.column_stack([a, b, np.cross(a, b)])


def best_triad(
    normals: np.ndarray, R_prior: np.ndarray, cov_gate: np.ndarray, params: VpParams, rng: np.random.Generator
) -> np.ndarray | None:
    """R_cam_world of the best triad inside the gate (labelled after the prior), or None.
    `cov_gate`: the prior's covariance plus the estimate's (world axes, rad^2)."""
    candidates = candidate_directions(normals, params, rng)
    seeds = [order_rotation(s, R_prior) for s in triad_seeds(normals, candidates, params, rng)] + [R_prior]
    best, best_key = None, None
    for seed in _distinct(seeds):
        R, _ = refine_rotation(normals, seed, params.vp_threshold, iterations=2)
        R, labels = refine_rotation(normals, R, params.refine_threshold, iterations=2)
        support = np.bincount(labels[labels >= 0], minlength=3)
        e = Rotation.from_matrix(R_prior.T @ R).as_rotvec()
        key = (bool(e @ np.linalg.solve(cov_gate, e) <= params.gate_chi2), triad_score(support))
        if best_key is None or key > best_key:
            best, best_key = R, key
    return best if best_key is not None and best_key[1] > 0.0 else None


def triad_score(support: np.ndarray) -> float:
    """sum_j log(1 + n_j) over the triad's three axes (n_j: planes of direction j at the refit's
    threshold): a triad is judged on the evidence of all three of its directions, so a strong
    family without orthogonal partners (slanted slats, shadow stripes, an askew building's
    edges with the verticals) does not outweigh a complete Manhattan frame."""
    return float(np.log1p(support).sum())


def _distinct(seeds: list[np.ndarray], min_deg: float = 1.0) -> list[np.ndarray]:
    """The seeds, without those within min_deg of an earlier one."""
    kept: list[np.ndarray] = []
    for s in seeds:
        if all(Rotation.from_matrix(k.T @ s).magnitude() > np.radians(min_deg) for k in kept):
            kept.append(s)
    return kept
