"""Plane geometry of the corridor world (pure numpy): the wall outline of a union of
axis-aligned rectangles, and convex-polygon tests for what stands inside or outside it."""
from __future__ import annotations

import numpy as np

EPS = 1e-9


def as_points(xy) -> tuple[np.ndarray, bool]:
    """``xy`` as (N, 2) points, and whether a single (2,) point was given."""
    pts = np.asarray(xy, dtype=float)
    single = pts.ndim == 1
    return pts.reshape(-1, 2), single


def union_boundary(rects: list[np.ndarray], inside_each) -> np.ndarray:
    """Boundary of the union of rectangles (each (4, 2) corners in order) as merged segments.

    Each rectangle edge is split at every other rectangle's edge coordinates; a piece
    is a wall when exactly one of its two sides is free space (``inside_each(points,
    tol)`` -> (M, N) bool).
    """
    xs = np.unique(np.round(np.concatenate([r[:, 0] for r in rects]), 9))
    ys = np.unique(np.round(np.concatenate([r[:, 1] for r in rects]), 9))
    pieces = []
    for r in rects:
        for k in range(4):
            p, q = r[k], r[(k + 1) % 4]
            horizontal = abs(p[1] - q[1]) < EPS
            lo, hi = sorted((p[0], q[0]) if horizontal else (p[1], q[1]))
            cuts = xs if horizontal else ys
            stops = [lo] + [v for v in cuts if lo + EPS < v < hi - EPS] + [hi]
            for s0, s1 in zip(stops[:-1], stops[1:]):
                if horizontal:
                    a, b = np.array([s0, p[1]]), np.array([s1, p[1]])
                else:
                    a, b = np.array([p[0], s0]), np.array([p[0], s1])
                mid = (a + b) / 2.0
                n = np.array([0.0, 1.0]) if horizontal else np.array([1.0, 0.0])
                free = inside_each(np.array([mid + 1e-6 * n, mid - 1e-6 * n]), 0.0).any(axis=0)
                if free[0] != free[1]:
                    pieces.append((a, b))
    return _merge_collinear(pieces)


def _merge_collinear(pieces: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """Merge duplicate and touching collinear axis-aligned pieces."""
    groups: dict[tuple[bool, float], list[tuple[float, float]]] = {}
    for a, b in pieces:
        horizontal = abs(a[1] - b[1]) < EPS
        key = (horizontal, round(float(a[1] if horizontal else a[0]), 9))
        lo, hi = sorted((a[0], b[0]) if horizontal else (a[1], b[1]))
        groups.setdefault(key, []).append((lo, hi))
    out = []
    for (horizontal, c), spans in sorted(groups.items()):
        spans.sort()
        merged = [list(spans[0])]
        for lo, hi in spans[1:]:
            if lo <= merged[-1][1] + 1e-9:
                merged[-1][1] = max(merged[-1][1], hi)
            else:
                merged.append([lo, hi])
        for lo, hi in merged:
            out.append([[lo, c], [hi, c]] if horizontal else [[c, lo], [c, hi]])
    return np.array(out, dtype=float)


def rectangle(centre, length: float, width: float, yaw_rad: float) -> np.ndarray:
    """(4, 2) corners (counter-clockwise) of a ``length`` x ``width`` rectangle whose
    length runs at ``yaw_rad`` from +x."""
    c, s = np.cos(yaw_rad), np.sin(yaw_rad)
    u, v = np.array([c, s]) * length / 2.0, np.array([-s, c]) * width / 2.0
    ctr = np.asarray(centre, dtype=float)
    return np.array([ctr - u - v, ctr + u - v, ctr + u + v, ctr - u + v])


def convex_overlap(a: np.ndarray, b: np.ndarray, tol: float = 1e-6) -> bool:
    """True if convex polygons (or segments) ``a`` and ``b`` ((N, 2) vertices) overlap by
    more than ``tol`` along every separating-axis candidate (touching does not count)."""
    for poly in (a, b):
        edges = np.roll(poly, -1, axis=0) - poly
        for e in edges:
            if np.hypot(*e) < EPS:
                continue
            axis = np.array([-e[1], e[0]]) / np.hypot(*e)
            pa, pb = a @ axis, b @ axis
            if min(pa.max(), pb.max()) - max(pa.min(), pb.min()) <= tol:
                return False
    return True


def grown(poly: np.ndarray, margin: float) -> np.ndarray:
    """An axis-aligned rectangle (4, 2) grown by ``margin`` on every side."""
    lo, hi = poly.min(axis=0) - margin, poly.max(axis=0) + margin
    return np.array([lo, [hi[0], lo[1]], hi, [lo[0], hi[1]]])
