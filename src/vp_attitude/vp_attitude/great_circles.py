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

from .edges import EdgePixels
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
    d = np.abs(np.einsum("ij,ij->i", rays, normals))
    g = np.abs(np.einsum("ij,ij->i", pixel_normals, normals))
    return (d < sin_tol) & (g > cos_grad)


def extract_planes(edges: EdgePixels, params: VpParams, rng: np.random.Generator) -> Planes:
    """Sequential RANSAC for great circles in every edge component."""
    rays, pnorm, component = edges.rays, edges.pixel_normals, edges.component
    n_points, n_comp = len(rays), len(edges.starts) - 1
    sin_tol = math.sin(math.radians(params.plane_inlier_deg))
    cos_grad = math.cos(math.radians(params.gradient_tolerance_deg))
    sin_sep = math.sin(math.radians(params.min_pair_separation_deg))
    min_len = math.radians(params.min_plane_length_deg)
    point_plane = np.full(n_points, -1, dtype=np.int64)
    alive = np.ones(n_comp, dtype=bool)
    normals, support, length = [], [], []
    n_hyp, n_score = params.plane_hypotheses, params.plane_score_points

    for _ in range(params.max_planes_per_component):
        act = np.flatnonzero((point_plane < 0) & alive[component])
        comp_a = component[act]
        counts = np.bincount(comp_a, minlength=n_comp)
        alive &= counts >= params.min_plane_pixels
        cand = np.flatnonzero(alive)
        if cand.size == 0:
            break
        first = np.concatenate([[0], np.cumsum(counts)[:-1]])
        n_c, f_c = counts[cand], first[cand]
        k_all = len(cand)

        pairs = act[f_c[:, None, None] + (rng.random((k_all, n_hyp, 2)) * n_c[:, None, None]).astype(np.int64)]
        h = np.cross(rays[pairs[..., 0]], rays[pairs[..., 1]])
        h_norm = np.linalg.norm(h, axis=-1)
        h /= np.maximum(h_norm, 1e-12)[..., None]
        valid = h_norm > sin_sep
        for end in (0, 1):
            valid &= np.abs(np.einsum("kmj,kmj->km", pnorm[pairs[..., end]], h)) > cos_grad
        sample = act[f_c[:, None] + (rng.random((k_all, n_score)) * n_c[:, None]).astype(np.int64)]
        d = np.abs(h @ rays[sample].transpose(0, 2, 1)) < sin_tol
        g = np.abs(h @ pnorm[sample].transpose(0, 2, 1)) > cos_grad
        score = np.where(valid, (d & g).view(np.uint8).sum(axis=-1, dtype=np.int32), -1)
        best = np.argmax(score, axis=1)
        found = score[np.arange(k_all), best] > 0
        hyp = h[np.arange(k_all), best]

        slot = np.full(n_comp, -1, dtype=np.int64)
        slot[cand] = np.arange(k_all)
        on = slot[comp_a] >= 0
        idx, key = act[on], slot[comp_a[on]]
        near = _inliers(rays[idx], pnorm[idx], hyp[key], 3.0 * sin_tol, cos_grad)
        idx, key = idx[near], key[near]
        r_i, g_i = rays[idx], pnorm[idx]
        for _refit in range(2):
            inl = _inliers(r_i, g_i, hyp[key], sin_tol, cos_grad)
            r_in = r_i[inl]
            outer = (r_in[:, :, None] * r_in[:, None, :]).reshape(-1, 9)
            scatter = _segment_sum(outer, key[inl], k_all).reshape(k_all, 3, 3)
            enough = np.bincount(key[inl], minlength=k_all) >= 2
            hyp = np.where(enough[:, None], smallest_eigvec(scatter), hyp)
        inl = _inliers(r_i, g_i, hyp[key], sin_tol, cos_grad)
        sup = np.bincount(key[inl], minlength=k_all)
        mean = _segment_sum(r_i[inl], key[inl], k_all)
        mean /= np.maximum(np.linalg.norm(mean, axis=1, keepdims=True), 1e-12)
        cos_min = _segment_min(np.einsum("ij,ij->i", r_i[inl], mean[key[inl]]), key[inl], k_all)
        arc = 2.0 * np.arccos(np.clip(cos_min, -1.0, 1.0))
        accept = found & (sup >= params.min_plane_pixels) & (arc >= min_len)

        plane_id = np.full(k_all, -1, dtype=np.int64)
        plane_id[accept] = len(support) + np.arange(int(accept.sum()))
        take = inl & accept[key]
        point_plane[idx[take]] = plane_id[key[take]]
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
