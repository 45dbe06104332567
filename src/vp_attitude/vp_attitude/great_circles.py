"""Stage 2: line projections as great circles (projection planes), seed §3.1.

A 3D line seen by a central camera lies in a plane through the camera centre; on the
unit sphere its edge pixels lie on the great circle of that plane, normal n. In every
edge component planes are found by RANSAC on point pairs (n = p1 x p2), refitted by
SVD on their inliers, and extracted in sequence (a component may join several lines
at junctions). All components are processed together, in NumPy batches.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .edges import EdgePixels, cross, norm
from .params import VpParams


@dataclass(frozen=True)
class Planes:
    """Projection planes of the line projections found in one image."""

    normals: np.ndarray       # (P, 3) unit normals (sign arbitrary)
    support: np.ndarray       # (P,) inlier pixels
    length_deg: np.ndarray    # (P,) angular length of the inlier arc
    point_plane: np.ndarray   # (N,) plane index of every edge pixel, -1 if none


def smallest_eigvec(scatter: np.ndarray) -> np.ndarray:
    """Unit eigenvector of the smallest eigenvalue of each (..., 3, 3) scatter matrix."""
    _, vecs = np.linalg.eigh(scatter)
    return vecs[..., :, 0]


def _segment_sum(values: np.ndarray, keys: np.ndarray, count: int) -> np.ndarray:
    """Sum of (n, d) rows per key in 0..count-1; keys non-decreasing."""
    out = np.zeros((count, values.shape[1]))
    if len(values):
        first = np.flatnonzero(np.r_[True, keys[1:] != keys[:-1]])
        out[keys[first]] = np.add.reduceat(values, first, axis=0)
    return out


def _segment_min(values: np.ndarray, keys: np.ndarray, count: int) -> np.ndarray:
    """Minimum of values per key (inf for empty keys); keys non-decreasing."""
    out = np.full(count, np.inf)
    if values.size:
        first = np.flatnonzero(np.r_[True, keys[1:] != keys[:-1]])
        out[keys[first]] = np.minimum.reduceat(values, first)
    return out


def _inliers(rays, pixel_normals, normals, sin_tol, cos_grad) -> np.ndarray:
    """Rays within the angular tolerance of their plane with a consistent gradient."""
    d = np.einsum("ij,ij->i", rays, normals)
    inlier = np.abs(d, out=d) < sin_tol
    np.einsum("ij,ij->i", pixel_normals, normals, out=d)
    inlier &= np.abs(d, out=d) > cos_grad
    return inlier


@dataclass(frozen=True)
class _Tolerances:
    """The angular tolerances of one extraction, as sines and cosines."""

    sin_tol: float
    cos_grad: float
    sin_sep: float
    min_len: float

    @classmethod
    def of(cls, params: VpParams) -> _Tolerances:
        return cls(
            sin_tol=math.sin(math.radians(params.plane_inlier_deg)),
            cos_grad=math.cos(math.radians(params.gradient_tolerance_deg)),
            sin_sep=math.sin(math.radians(params.min_pair_separation_deg)),
            min_len=math.radians(params.min_plane_length_deg),
        )


def extract_planes(edges: EdgePixels, params: VpParams, rng: np.random.Generator) -> Planes:
    """Sequential RANSAC for great circles in every edge component: per round, hypothesise one
    plane per live component, refit it on its inliers, and accept or retire it."""
    tol = _Tolerances.of(params)
    n_comp = len(edges.starts) - 1
    point_plane = np.full(len(edges.rays), -1, dtype=np.int64)
    alive = np.ones(n_comp, dtype=bool)
    normals, support, length = [], [], []
    for _ in range(params.max_planes_per_component):
        act = np.flatnonzero((point_plane < 0) & alive.take(edges.component))
        counts = np.bincount(edges.component.take(act), minlength=n_comp)
        alive &= counts >= params.min_plane_pixels
        cand = np.flatnonzero(alive)
        if cand.size == 0:
            break
        hyp, found = _hypothesise(edges, act, counts, cand, params, tol, rng)
        idx, r_i, key, inl, hyp = _refit(edges, act, cand, hyp, tol)
        accept, sup, arc = _accept(r_i, key, inl, found, len(cand), params, tol)
        plane_id = np.full(len(cand), -1, dtype=np.int64)
        plane_id[accept] = len(support) + np.arange(int(accept.sum()))
        take = inl & accept.take(key)
        point_plane[idx.compress(take)] = plane_id.take(key.compress(take))
        normals.append(hyp[accept])
        support.extend(sup[accept].tolist())
        length.extend(np.degrees(arc[accept]).tolist())
        alive[cand[~accept]] = False
    return Planes(
        normals=np.concatenate(normals) if normals else np.zeros((0, 3)),
        support=np.asarray(support, dtype=np.int64),
        length_deg=np.asarray(length, dtype=float),
        point_plane=point_plane,
    )


def _hypothesise(
    edges: EdgePixels, act: np.ndarray, counts: np.ndarray, cand: np.ndarray, params: VpParams,
    tol: _Tolerances, rng: np.random.Generator,
) -> tuple[np.ndarray, np.ndarray]:
    """Best point-pair hypothesis n = p1 x p2 of every candidate component, scored on sampled
    pixels; (normals (K, 3), found (K,): some hypothesis had support)."""
    rays, pnorm = edges.rays, edges.pixel_normals
    n_hyp, n_score, k_all = params.plane_hypotheses, params.plane_score_points, len(cand)
    first = np.concatenate([[0], np.cumsum(counts)[:-1]])
    n_c, f_c = counts[cand], first[cand]
    pairs = act.take(f_c[:, None, None] + (rng.random((k_all, n_hyp, 2)) * n_c[:, None, None]).astype(np.int64))
    h = cross(rays.take(pairs[..., 0], axis=0), rays.take(pairs[..., 1], axis=0))
    h_norm = norm(h)
    h /= np.maximum(h_norm, 1e-12)[..., None]
    valid = h_norm > tol.sin_sep
    for end in (0, 1):
        valid &= np.abs(np.einsum("kmj,kmj->km", pnorm.take(pairs[..., end], axis=0), h)) > tol.cos_grad
    sample = act.take(f_c[:, None] + (rng.random((k_all, n_score)) * n_c[:, None]).astype(np.int64))
    dots = h @ rays.take(sample, axis=0).transpose(0, 2, 1)  # one (K, hyp, score) buffer reused in place
    hit = np.abs(dots, out=dots) < tol.sin_tol
    np.matmul(h, pnorm.take(sample, axis=0).transpose(0, 2, 1), out=dots)
    hit &= np.abs(dots, out=dots) > tol.cos_grad
    score = np.where(valid, hit.astype(np.float32) @ np.ones(n_score, np.float32), -1.0)  # counts, by BLAS
    best = np.argmax(score, axis=1)
    return h[np.arange(k_all), best].astype(np.float64), score[np.arange(k_all), best] > 0


def _refit(
    edges: EdgePixels, act: np.ndarray, cand: np.ndarray, hyp: np.ndarray, tol: _Tolerances
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Two least-squares refits of each hypothesis on its inliers among its component's free pixels
    (the second only where the first moved the inliers: the same inliers give the same refit).

    Returns (pixel indices near a hypothesis, their rays, their hypothesis, inlier mask, refitted
    normals)."""
    k_all = len(cand)
    slot = np.full(len(edges.starts) - 1, -1, dtype=np.int64)
    slot[cand] = np.arange(k_all)
    key = slot.take(edges.component.take(act))
    on = key >= 0
    idx, key = act.compress(on), key.compress(on)
    r_i, g_i = edges.rays.take(idx, axis=0), edges.pixel_normals.take(idx, axis=0)
    h_i = hyp.astype(r_i.dtype).take(key, axis=0)
    dist = np.abs(np.einsum("ij,ij->i", r_i, h_i))
    near = (dist < 3.0 * tol.sin_tol) & (np.abs(np.einsum("ij,ij->i", g_i, h_i)) > tol.cos_grad)
    idx, key, inl = idx.compress(near), key.compress(near), dist.compress(near) < tol.sin_tol
    r_i, g_i = r_i.compress(near, axis=0), g_i.compress(near, axis=0)
    redo, hyp = np.ones(k_all, dtype=bool), hyp.copy()
    for _refit_round in range(2):
        use = inl & redo.take(key)
        r_in, k_in = r_i.compress(use, axis=0).astype(np.float64), key.compress(use)
        moments = _segment_sum(r_in[:, _UPPER_I] * r_in[:, _UPPER_J], k_in, k_all)
        redo &= np.bincount(k_in, minlength=k_all) >= 2
        hyp[redo] = _null_vector(moments[redo], hyp[redo])
        was, inl = inl, _inliers(r_i, g_i, hyp.astype(r_i.dtype).take(key, axis=0), tol.sin_tol, tol.cos_grad)
        redo = np.bincount(key.compress(was != inl), minlength=k_all) > 0  # same inliers: same refit
    return idx, r_i, key, inl, hyp


_UPPER_I, _UPPER_J = np.array([0, 0, 0, 1, 1, 2]), np.array([0, 1, 2, 1, 2, 2])
"""Row and column of the 6 distinct entries of a symmetric 3x3 matrix."""

NULL_VECTOR_STEPS = 3
"""Power steps of _null_vector: each shrinks the error by the ratio of the two smallest eigenvalues
(inlier scatter across the circle over its spread along the arc: below 1/8 for 20 pixels in the
inlier band, 1/100 and less for most planes)."""


def _null_vector(moments: np.ndarray, guess: np.ndarray) -> np.ndarray:
    """Unit eigenvector of the smallest eigenvalue of each scatter matrix given by its 6 distinct
    entries (K, 6) (xx, xy, xz, yy, yz, zz), by power iteration on its adjugate from `guess` (K, 3).

    adj(S) = sum_i (prod_{j != i} lambda_j) v_i v_i^T has S's eigenvectors with the smallest
    eigenvalue's the largest; the same least-squares plane as an SVD (seed §3.1), without a LAPACK
    call per plane."""
    a, b, c, d, e, f = moments.T
    adj = np.stack([d * f - e * e, c * e - b * f, b * e - c * d, a * f - c * c, b * c - a * e, a * d - b * b], axis=1)
    A = adj[:, [0, 1, 2, 1, 3, 4, 2, 4, 5]].reshape(-1, 3, 3)
    x = guess
    for _ in range(NULL_VECTOR_STEPS):
        x = np.einsum("kij,kj->ki", A, x)
        x = x / np.maximum(norm(x), 1e-300)[:, None]
    return x


def _accept(
    r_i: np.ndarray, key: np.ndarray, inl: np.ndarray, found: np.ndarray, k_all: int, params: VpParams,
    tol: _Tolerances,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Planes with enough inlier pixels over a long enough arc; (accept, support, arc in rad)."""
    r_in, k_in = r_i.compress(inl, axis=0), key.compress(inl)
    sup = np.bincount(k_in, minlength=k_all)
    mean = _segment_sum(r_in, k_in, k_all)
    mean /= np.maximum(norm(mean), 1e-12)[:, None]
    cos_min = _segment_min(np.einsum("ij,ij->i", r_in, mean.astype(r_in.dtype).take(k_in, axis=0)), k_in, k_all)
    arc = 2.0 * np.arccos(np.clip(cos_min, -1.0, 1.0))
    return found & (sup >= params.min_plane_pixels) & (arc >= tol.min_len), sup, arc
