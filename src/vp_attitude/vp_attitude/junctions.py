"""Which long floor line along the corridor is a side wall's floor junction (seed §3.1, §5.3).

A wall stands on its junction: beyond the line (away from the corridor's centre) the camera
sees the wall's foot, not floor. A painted lane line, a guide stripe or a rug's border lies on
the floor, and the floor's joints run on across it. The floor's texture shows as edge pixels
on no line along the corridor and on no vertical line, placed on the floor plane z = -h; the
joints across the corridor inside a line have great circles, and pixels beyond the line on
them mean the joints continue (`verdict`; told over frames by corridor_track.MarkingEvidence).
Furniture against a wall stands on the floor too: its foot is told from the wall by the
tracked width (corridor_track) and by the wall's skirting.

A skirting's top edge, placed on the floor, lies outside its junction by h / (h - s), s the
skirting's height; the pair measures s, which the end wall's model uses (corridor.py).
Pure NumPy, no ROS.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .corridor_track import CorridorParams

BAND_M = (0.06, 0.4)
"""The bands beside a line, from this far to this far from it on the floor plane, metres (the
floor tiles are 0.5 m: a band crosses a tile joint wherever it runs)."""

BAND_ALONG_M = 3.0
"""The bands run along the line within this distance of the camera, metres."""

MIN_TEXTURE = 12
"""Edge pixels a band needs to count as floor texture, at the reference focal length (params.py
REFERENCE_F; in proportion to f below it: an edge's pixels)."""

MIN_CONTINUED = 8
"""Pixels beyond a line on the floor joints seen inside it that make the line a marking, at the
reference focal length (scaled as MIN_TEXTURE)."""

CONTINUED_PX = 1.3
"""A pixel lies on a floor joint's great circle within this many pixels' angle."""

STRIPE_M = 0.08
"""A line this close inside a marking is the same stripe's other edge, metres."""

SKIRTING_TOLERANCE = 0.015
"""Once the skirting's height is measured, its top edge lies within this share of h / (h - s)."""

SKIRTING_FACE_SHARE = 0.3
"""A skirting's face has under this share of the floor texture of the floor beside it."""

SKIRTING_RATIO = (1.03, 1.16)
"""An along line this many times a junction's distance away, on its side, is the skirting's
top edge (skirting heights 0.05-0.2 m at flight heights)."""


@dataclass(frozen=True)
class FloorTexture:
    """Edge pixels below the horizon within BAND_ALONG_M of the camera along the corridor, on no
    line along it and on no vertical line, sorted by their floor-plane y (C): the floor's texture
    if they lie on the floor. `joint`: on a line across the corridor (a floor joint, if on the floor)."""

    y: np.ndarray
    x: np.ndarray
    rays: np.ndarray
    plane: np.ndarray
    joint: np.ndarray


@dataclass(frozen=True)
class Verdict:
    """What the floor says of one line in one frame: 'marking' (floor joints continue beyond it),
    'junction' (floor texture inside it, none continuing) or 'unknown'; `joints`: whether any floor
    joint was seen inside it (without one the frame says nothing of a marking)."""

    kind: str
    joints: bool


def floor_texture(rays_C: np.ndarray, point_plane: np.ndarray, labels: np.ndarray, along_label: int,
                  h: float, min_depression: float) -> FloorTexture:
    """The frame's `FloorTexture` (C rays, the camera at height h)."""
    plane_label = np.where(point_plane >= 0, labels[np.maximum(point_plane, 0)], -1)
    keep = (rays_C[:, 2] < -min_depression) & (plane_label != along_label) & (plane_label != 2)
    r = rays_C[keep]
    scale = h / -r[:, 2]
    near = np.flatnonzero(np.abs(r[:, 0] * scale) <= BAND_ALONG_M)
    order = near[np.argsort(r[near, 1] * scale[near], kind="stable")]
    return FloorTexture(r[order, 1] * scale[order], r[order, 0] * scale[order], r[order], point_plane[keep][order],
                        plane_label[keep][order] == 1 - along_label)


def band(texture: FloorTexture, side: float, near: float, far: float) -> slice:
    """The texture pixels of one side between |y| = near and far."""
    lo, hi = (near, far) if side > 0.0 else (-far, -near)
    return slice(int(np.searchsorted(texture.y, lo, "left")), int(np.searchsorted(texture.y, hi, "right")))


def band_count(texture: FloorTexture, side: float, near: float, far: float) -> int:
    """Floor-texture pixels of one side between |y| = near and far."""
    b = band(texture, side, near, far)
    return b.stop - b.start


def verdict(line: Candidate, texture: FloorTexture, normals_C: np.ndarray, min_texture: int, pixel: float,
            x_min: float) -> Verdict:
    """A painted line, a stripe's edge or a rug's border lies on the floor: the floor joints run
    on across it, and their great circles (the joints seen inside the side line) carry
    MIN_CONTINUED pixels (`min_texture` scales it) beyond it. A wall stands on its junction: a
    joint's great circle runs on up the wall's bare face, and the floor texture is inside only.
    Only pixels beyond it ahead of x_min count: behind the corner of the turn into this corridor,
    the crossing corridor's floor lies beyond a wall's line."""
    side, a = (1.0 if line.position > 0.0 else -1.0), abs(line.position)
    inner = band(texture, side, a - BAND_M[1], a - BAND_M[0])
    planes = np.unique(texture.plane[inner][texture.joint[inner]])
    outer = band(texture, side, a + BAND_M[0], a + BAND_M[1])
    beyond = texture.rays[outer][texture.x[outer] >= x_min]
    continued = 0
    if len(planes) and len(beyond):
        continued = int(np.sum(np.abs(beyond @ normals_C[planes].T).min(axis=1) < math.sin(CONTINUED_PX * pixel)))
    if continued >= min_texture * MIN_CONTINUED / MIN_TEXTURE:
        return Verdict("marking", True)
    return Verdict("junction" if inner.stop - inner.start >= min_texture else "unknown", len(planes) > 0)


def is_top_edge(position: float, foot: float, texture: FloorTexture, min_texture: int) -> bool:
    """Whether a lone line at `position` is the skirting's top edge of a foot at `foot` that was
    not seen (a pale skirting on a pale floor): the band between them is the skirting's face, with
    under SKIRTING_FACE_SHARE of the floor texture of a band as wide inside the foot."""
    side, a, b = (1.0 if position > 0.0 else -1.0), abs(position), abs(foot)
    inside = band_count(texture, side, 2.0 * b - a, b)
    return inside >= min_texture and band_count(texture, side, b, a) < SKIRTING_FACE_SHARE * inside


def is_skirting_of(top: float, junction: float) -> bool:
    """Whether the line at `top` is the skirting's top edge of the junction at `junction` (same side)."""
    ratio = top / junction if junction else 0.0
    return SKIRTING_RATIO[0] < ratio < SKIRTING_RATIO[1]


@dataclass
class Candidate:
    """A junction candidate: its position in C relative to the camera and what it spans."""

    position: float             # y of a side line, x of an across line, metres
    variance: float
    lo: float                   # inlier extent along the line, metres
    hi: float
    support: int


def rays_by_plane(rays_C: np.ndarray, point_plane: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The edge pixels' rays grouped by plane: the rays sorted by plane, and where each plane's
    run starts (plane k: rays[starts[k]:starts[k + 1]])."""
    order = np.argsort(point_plane, kind="stable")
    n_planes = int(point_plane.max()) + 1 if len(point_plane) else 0
    starts = np.searchsorted(point_plane[order], np.arange(n_planes + 1))
    return rays_C[order], starts


def candidates(normals_C: np.ndarray, grouped: tuple[np.ndarray, np.ndarray], planes: np.ndarray,
               family: int, floor: bool, h: float, p: CorridorParams,
               min_length: float | None = None) -> list[Candidate]:
    """Floor (z = -h) or ceiling (z = +h) lines of C direction `family` (0 along, 1 across) spanning
    `min_length` (default `p.min_length_m`: long lines); `grouped`: `rays_by_plane`."""
    rays, starts = grouped
    other = 1 - family  # the horizontal coordinate that places the line
    sin_min = math.sin(math.radians(p.min_depression_deg))
    sigma = math.radians(p.line_sigma_deg)
    out = []
    for k in planes:
        r = rays[starts[k]:starts[k + 1]] if k + 1 < len(starts) else rays[:0]
        r = r[r[:, 2] < -sin_min] if floor else r[r[:, 2] > sin_min]
        n = normals_C[k]
        if len(r) < 2 or abs(n[other]) < 1e-9:
            continue
        pos = (h if floor else -h) * n[2] / n[other]
        along = r[:, family] * h / np.abs(r[:, 2])
        if along.max() - along.min() >= (p.min_length_m if min_length is None else min_length):
            var = ((h * h + pos * pos) / h * sigma) ** 2
            out.append(Candidate(float(pos), float(var), float(along.min()), float(along.max()), len(r)))
    return out


def cluster(cands: list[Candidate], tol: float) -> Candidate:
    """The support-weighted mean of the candidates within `tol` of the first (one physical line
    seen as several segments), with the union of their extents."""
    same = [c for c in cands if abs(c.position - cands[0].position) <= tol]
    w = np.array([c.support for c in same], float)
    return Candidate(float(np.average([c.position for c in same], weights=w)),
                     float(np.average([c.variance for c in same], weights=w)),
                     min(c.lo for c in same), max(c.hi for c in same), int(w.sum()))


def physical_lines(cands: list[Candidate], tol: float) -> list[Candidate]:
    """The physical lines among candidates, nearest the camera first (see `cluster`)."""
    rest, out = sorted(cands, key=lambda c: abs(c.position)), []
    while rest:
        out.append(cluster(rest, tol))
        rest = [c for c in rest if abs(c.position - rest[0].position) > tol]
    return out


def side_lines(cands: list[Candidate], side: float, p: CorridorParams, x_corner: float = -math.inf) -> list[Candidate]:
    """The physical long lines of one side coming near the camera, innermost first; after the turn, only
    those running on past the corner into this corridor (`x_corner`): the inner wall begins there, and a
    line ending before it lies on the crossing corridor's floor (stress_furniture: a tile joint 9 cm
    inside the wall's line, picked for the wall in the first two frames after the turn)."""
    return physical_lines([c for c in cands if c.position * side > 0.0 and c.lo <= p.near_m and c.hi >= -p.near_m
                           and c.hi >= x_corner], 0.5 * p.side_gate_m)


@dataclass(frozen=True)
class SidePick:
    """One side's junction pick (`solid`: floor texture inside it; `unmarked`: the frames so far
    say it is no marking, MarkingEvidence), and the skirting's height if its top edge was seen
    beside it (a wall's: furniture has none)."""

    line: Candidate | None
    solid: bool
    unmarked: bool
    skirting_m: float | None


def side_junction(own: list[Candidate], kinds: list[str], marked: list[bool], unmarked: list[bool],
                  texture: FloorTexture, min_texture: int, skirting: tuple[float, float, float, bool]) -> SidePick:
    """The side's floor junction among its lines `own` (`side_lines`), their verdicts `kinds` and
    what the frames so far say of each (MarkingEvidence: `marked`, a marking; `unmarked`, no
    marking). Markings are dropped, with any line up to STRIPE_M inside one (a stripe's inner edge:
    beyond it the joints have little room). A wall is told by its skirting first, once the
    skirting's height is measured: the innermost line with the skirting's top edge beside it
    (`skirting`: its height s, whether measured, the camera's height h and the pixel's angle), of a
    chain of three lines a skirting's ratio apart the outer pair (a tile joint inside the foot, at
    the ratio, pairs with the foot; the wall above the skirting is bare: furnished_pale_gallery); else
    the innermost (a skirting's or a dado's top edge lies outside it once assumed on the floor), on
    which the skirting is measured if it is solid. Where the skirting spans fewer than RESOLVED_PX
    pixels its foot and top merge into the top edge, which is placed back at its foot; so is a lone
    line with the skirting's face inside it (`is_top_edge`: a pale foot not seen)."""
    s, h, pixel, measured = skirting
    stripes = [abs(c.position) for c, m in zip(own, marked) if m]
    kept = [(c, k, u) for c, k, u in zip(own, kinds, unmarked)
            if not any(0.0 <= m - abs(c.position) <= STRIPE_M for m in stripes)]
    window = h / (h - s) * (1.0 - SKIRTING_TOLERANCE), h / (h - s) * (1.0 + SKIRTING_TOLERANCE)
    for c, _, clear in kept if measured else ():
        top = _top_edge(own, c, window)
        outer = next(((t, u) for t, _, u in kept if top is not None and t is top), None)
        if outer is not None and (above := _top_edge(own, top, window)) is not None:
            (c, clear), top = outer, above
        if top is not None:
            return SidePick(c, True, clear, h * (1.0 - c.position / top.position))
    if not kept:
        return SidePick(None, False, False, None)
    line, solid, clear = kept[0][0], kept[0][1] == "junction", kept[0][2]
    top = next((t for t, _, _ in kept if solid and is_skirting_of(t.position, line.position)), None)
    if top is not None:
        return SidePick(line, True, clear, h * (1.0 - line.position / top.position))
    foot = line.position * (h - s) / h
    if skirting_px(s, h, line.position, pixel) < RESOLVED_PX or (
            measured and is_top_edge(line.position, foot, texture, min_texture)):
        line = Candidate(foot, line.variance, line.lo, line.hi, line.support)
    return SidePick(line, solid, clear, None)


def _top_edge(own: list[Candidate], foot: Candidate, window: tuple[float, float]) -> Candidate | None:
    """The first of the side's lines `own` within the `window` of ratios outside `foot`: its skirting's top edge."""
    return next((t for t in own if window[0] < t.position / foot.position < window[1]), None)


def lone_top_to_foot(seen: dict[float, Candidate], picks: dict[float, SidePick], width: float | None,
                     walls: dict[float, float | None], skirting: tuple[float, float, float, bool],
                     tolerance: float) -> dict[float, Candidate]:
    """The sides' junctions `seen` (consistent over frames), with a lone one (its pick has no
    skirting's top edge beside it) taken for its skirting's top edge and placed back at its foot,
    h / (h - s) nearer, where that fits better: if both sides are seen and their width differs from
    the tracked `width` by over `tolerance` of it, where the foot brings it within `tolerance` (of
    two, the nearer fit); else, on a side alone, where the foot lies nearer the side's tracked wall
    (`walls`: relative to the camera, None if not placed). Along shelving the foot goes unseen and
    its top edge, taken for it, put the wall 13 cm out (furnished_library_stacks); a pale foot on a
    pale floor is not seen either (furnished_pale_gallery). The line tracks follow the lines as
    seen: the same edge is taken for its foot in one frame and not in the next."""
    s, h = skirting[:2]
    feet = {side: Candidate(c.position * (h - s) / h, c.variance, c.lo, c.hi, c.support) for side, c in seen.items()
            if picks[side].skirting_m is None}
    if width is not None and len(seen) == 2:
        if abs(seen[1.0].position - seen[-1.0].position - width) <= tolerance * width:
            return seen
        fits = [(abs(abs(foot.position - seen[-side].position) - width), side) for side, foot in feet.items()]
        misfit, side = min(fits, default=(math.inf, 0.0))
        return {**seen, side: feet[side]} if misfit <= tolerance * width else seen
    return {**seen, **{side: foot for side, foot in feet.items() if walls[side] is not None and
                       abs(foot.position - walls[side]) < abs(seen[side].position - walls[side])}}


def skirting_px(s: float, h: float, distance: float, pixel: float) -> float:
    """Pixels the skirting (height s) spans on a wall `distance` away (camera height h)."""
    return s * abs(distance) / (distance * distance + h * h) / pixel


RESOLVED_PX = 3.0
"""A skirting seen this many pixels high or more shows its foot and its top as two lines."""
