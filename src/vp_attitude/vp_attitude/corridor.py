"""The vehicle's place in the corridor from the labelled line projections (seed §3.1, §5.3).

A 3D line of direction d through the point p (camera at the origin) has the projection
plane normal n ∝ d × p (§3.1). In the corridor frame C that the vanishing directions give
(x along the corridor the vehicle faces, y to its left, z up), a floor–wall junction
(direction x, at lateral y and height −h) has n ∝ (0, h, y): y / h = n_z / n_y. The end
wall's floor junction (direction y, at distance x ahead) has x / h = n_z / n_x. The
ceiling–wall junctions give the same ratios in units of (ceiling − h).

Metric cue: the camera's height h above the floor, from the rangefinder height on /odom
(documented in docs/INTERFACES.md). The two floor junctions then give the lateral offset
and the corridor width; the width, tracked across frames, turns a single junction (or the
two ceiling ones) into an offset when a floor junction is not seen.

Junction lines are picked by direction label and place on the sphere: below (floor) or
above (ceiling) the horizon, left or right; long lines only (floor tiles, door frames and
columns give short ones), near the camera along the corridor; which floor line is a wall's
junction, and the end wall's with its skirting, is junctions.py's. `CorridorTracker` keeps a
pick only when it agrees with the previous frames in the odometry frame (furniture and
door-frame lines do not persist at one place), and tracks the width. Pure NumPy, no ROS.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from fisheye_camera.mount import R_BASE_CAM

from . import junctions, pieces, walls_across
from .corridor_track import END_SWITCH_FRAMES, UNMARKED_LLR, UNSEEN, CorridorParams, CorridorTracker
from .junctions import Candidate
from .params import REFERENCE_F

__all__ = ["UNSEEN", "CorridorParams", "CorridorPose", "CorridorTracker", "FrameLines", "corridor_frame",
           "corridor_pose"]


@dataclass(frozen=True)
class CorridorPose:
    """One frame's place in the corridor (metres, corridor frame C); unseen: NaN, variance UNSEEN."""

    along_axis: int             # world axis (0 x, 1 y) of C's x
    along_sign: float           # +1 / -1: C's x is + or - that world axis
    lateral_m: float            # camera's offset from the centre line, + to the left
    lateral_var: float
    height_m: float             # camera's height above the floor (the metric cue)
    height_var: float
    end_m: float                # distance ahead to the end wall's floor junction
    end_var: float
    opening_m: float            # distance ahead to where a side junction ends (next corridor)
    opening_var: float
    opening_side: int           # +1 left, -1 right, 0 none seen
    width_m: float              # corridor width measured from the two floor junctions (tracked)
    width_var: float
    lateral_source: str         # "floor_pair", "floor_left", "floor_right", "ceiling_pair" or "none"

    @classmethod
    def unseen(cls, R_cam_world: np.ndarray, R_base_cam: np.ndarray = R_BASE_CAM) -> CorridorPose:
        """Nothing placed (no metric cue): every quantity unseen."""
        _, axis, sign = corridor_frame(R_cam_world, R_base_cam)
        nan = math.nan
        return cls(axis, sign, nan, UNSEEN, nan, UNSEEN, nan, UNSEEN, nan, UNSEEN, 0, nan, UNSEEN, "none")


def corridor_frame(R_cam_world: np.ndarray, R_base_cam: np.ndarray = R_BASE_CAM) -> tuple[np.ndarray, int, float]:
    """R_C_cam, the along axis and its sign: C's x is the horizontal world axis nearest the
    vehicle's forward direction (base x), C's z is world z."""
    forward_world = R_cam_world.T @ R_base_cam.T[:, 0]
    axis = int(np.argmax(np.abs(forward_world[:2])))
    sign = 1.0 if forward_world[axis] >= 0.0 else -1.0
    x = np.zeros(3)
    x[axis] = sign
    z = np.array([0.0, 0.0, 1.0])
    R_C_world = np.vstack([x, np.cross(z, x), z])
    return R_C_world @ R_cam_world.T, axis, sign


@dataclass(frozen=True)
class FrameLines:
    """What the vision found in one frame, in the camera frame (the estimator's VpResult)."""

    normals: np.ndarray         # (P, 3) projection plane normals
    labels: np.ndarray          # (P,) world axis 0/1/2 or -1
    rays: np.ndarray            # (N, 3) unit rays of the edge pixels
    point_plane: np.ndarray     # (N,) plane of each edge pixel, -1 none
    R_cam_world: np.ndarray     # the accepted attitude
    pixel_rad: float            # angle of one pixel at the image centre (1/f)
    R_base_cam: np.ndarray = field(default_factory=lambda: R_BASE_CAM)  # the camera mount


def corridor_pose(lines: FrameLines, p_odom_cam: np.ndarray, R_odom_cam: np.ndarray, height_var: float,
                  tracker: CorridorTracker) -> CorridorPose:
    """The frame's corridor pose. h = p_odom_cam[2] (the rangefinder height of the camera);
    the odometry pose places the lines in a fixed frame for the tracker's consistency test."""
    p = tracker.params
    R_C_cam, axis, sign = corridor_frame(lines.R_cam_world, lines.R_base_cam)
    tracker.start_frame((axis, sign), R_C_cam @ R_odom_cam.T, p_odom_cam)
    n_C, rays_C = lines.normals @ R_C_cam.T, lines.rays @ R_C_cam.T
    h = float(p_odom_cam[2])
    along_planes = np.flatnonzero(lines.labels == axis)
    across_planes = np.flatnonzero(lines.labels == 1 - axis)
    args = (n_C, junctions.rays_by_plane(rays_C, lines.point_plane))
    floor_lines = junctions.candidates(*args, along_planes, 0, True, h, p, min_length=0.0)
    floor_sides = [c for c in floor_lines if c.hi - c.lo >= p.min_length_m]
    joined = pieces.joined_pieces([c for c in floor_lines if c.hi - c.lo < p.min_length_m], floor_sides, h,
                                 lines.pixel_rad, p.min_length_m)
    floor_sides += [c for c in joined if tracker.at_wall(math.copysign(1.0, c.position), c.position)]
    across = junctions.candidates(*args, across_planes, 1, True, h, p, min_length=0.0)  # pieces too
    if tracker.first_frame:
        start_width = walls_across.start_wall_width([c for c in across if c.hi - c.lo >= p.min_length_m], h,
                                                    tracker.skirting_m, 0.5 * p.side_gate_m)
        if start_width is not None:
            tracker.update_width(start_width, walls_across.START_WIDTH_SIGMA_M ** 2)
    texture = junctions.floor_texture(rays_C, lines.point_plane, lines.labels, axis, h,
                                      math.sin(math.radians(p.min_depression_deg)))
    skirting = (tracker.skirting_m, h, lines.pixel_rad, tracker.skirting_measured)
    min_texture = max(1, round(junctions.MIN_TEXTURE * min(1.0, 1.0 / (lines.pixel_rad * REFERENCE_F))))
    x_corner = tracker.turned_at() + 0.5 * (tracker.width or DEFAULT_SPAN_M)
    picks, options = {}, {}
    for s in (1.0, -1.0):
        own = junctions.side_lines(floor_sides, s, p, x_corner)
        verdicts = [junctions.verdict(c, texture, n_C, min_texture, lines.pixel_rad, x_corner) for c in own]
        evidence = tracker.markings.observe(s, [c.position for c in own], verdicts)
        marked = [e > tracker.marking_llr(s, c.position) for c, e in zip(own, evidence)]
        unmarked = [e < UNMARKED_LLR for e in evidence]
        picks[s] = junctions.side_junction(own, [v.kind for v in verdicts], marked, unmarked, texture, min_texture,
                                           skirting)
        options[s] = [(c, v.kind == "junction", u) for c, v, m, u in zip(own, verdicts, marked, unmarked)
                      if not m and any(junctions.is_skirting_of(t.position, c.position) for t in own)]
    picks = _paired_to_width(picks, options, tracker.width)
    sides = {s: pick.line for s, pick in picks.items()}
    seen = {s: c for s, c in sides.items()
            if c is not None and tracker.track(f"floor{s:+.0f}", 1, c.position, p.side_gate_m)}
    walls = {s: tracker.held(f"wall{s:+.0f}") for s in (1.0, -1.0)}
    seen = junctions.lone_top_to_foot(seen, picks, tracker.width, walls, skirting, REPAIR_TOLERANCE)
    lateral = _lateral(seen, picks, h, height_var, tracker,
                       junctions.candidates(*args, along_planes, 0, False, 1.0, p))
    side_end = max((c.hi for c in sides.values() if c is not None), default=None)
    tracker.note_skirting([pick.skirting_m for pick in picks.values()])
    end = _end_wall(across, _span(seen, tracker, lateral[0]), side_end, skirting, tracker)
    end_var = end.variance + (end.position / h) ** 2 * height_var if end else UNSEEN
    opening = _opening(seen, end, tracker.width, p)
    return CorridorPose(
        along_axis=axis, along_sign=sign, lateral_m=lateral[0], lateral_var=lateral[1],
        height_m=h, height_var=height_var,
        end_m=end.position if end else math.nan, end_var=end_var,
        opening_m=opening[0], opening_var=opening[1], opening_side=opening[2],
        width_m=tracker.width if tracker.width is not None else math.nan, width_var=tracker.width_var,
        lateral_source=lateral[2])


def _end_wall(across: list[Candidate], span: tuple[float, float], side_end: float | None, skirting: tuple,
              tracker: CorridorTracker) -> Candidate | None:
    """The end wall's floor junction among the floor lines `across`, long and short (`walls_across.end_wall`; seen
    only in pieces, where its track holds it: `end_wall_in_pieces`), if it agrees with the frames
    before; `span`: the left and right walls (`_span`)."""
    p, (_, h, pixel, _) = tracker.params, skirting
    long = [c for c in across if c.hi - c.lo >= p.min_length_m]
    short = [c for c in across if c.hi - c.lo < p.min_length_m]
    end = walls_across.end_wall(long, *span, side_end, 0.5 * p.side_gate_m, skirting[:3]) or \
        walls_across.end_wall_in_pieces(short, tracker.held("end"), *span, p.side_gate_m, h, pixel, p.min_length_m)
    if end is None or not tracker.track("end", 0, end.position, p.end_gate_ratio * end.position, END_SWITCH_FRAMES,
                                        end.variance):
        return None
    return end


def _lateral(seen: dict, picks: dict, h: float, h_var: float, tracker: CorridorTracker,
             ceiling: list[Candidate]) -> tuple[float, float, str]:
    """Offset from the centre line (+ left) and its variance (see `_offset`); unseen if it
    would put the camera outside the corridor, and in a corridor's first frames until it has
    been consistent over SETTLE_FRAMES of them (after the turn, the carried estimate holds)."""
    offset = _offset(seen, picks, h, h_var, tracker, ceiling)
    if tracker.width is not None and abs(offset[0]) > 0.5 * tracker.width:
        return math.nan, UNSEEN, "none"
    if math.isfinite(offset[0]):
        tracker.place_walls(offset[0])
        if not tracker.settled(offset[0]):
            return math.nan, UNSEEN, "none"
    return offset


WIDER_FRAMES = 3
"""Consecutive frames a wider pair of solid junctions is seen before the width restarts from it."""

WIDER_MAX = 1.35
"""A pair wider than this many times the tracked width never restarts it (furniture 0.4-0.6 m
deep hides at most a quarter of a corridor; a pair twice as wide has a line beyond a wall: a
bed's top edge placed on the floor took one flight's width from 2.7 to 5.3 m and into a wall)."""

WIDTH_TOLERANCE = 0.1
"""Two floor junctions whose width differs from the tracked one by more than this share are
not the corridor's walls (a line of the crossing corridor, a doorway's edge)."""


def _offset(seen: dict, picks: dict, h: float, h_var: float, tracker: CorridorTracker,
            ceiling: list[Candidate]) -> tuple[float, float, str]:
    """Both floor junctions (and the width measured), else one and the tracked width, else the
    two ceiling junctions (ratios in units of ceiling - h) and the tracked width, else unseen.

    The width is one number per corridor: a pair of another width has furniture on one side (its
    foot is a floor line a wall seems to stand on) or a line that is not the wall, and only the
    side still at its tracked wall counts. The width starts from a pair of solid junctions
    (`picks`: each side's SidePick; a rug's edge seen from the rug has no floor inside it), and a
    solid pair up to WIDER_MAX times wider, persisting for WIDER_FRAMES frames, is the walls behind
    furniture that was seen first: the width restarts from it. One junction alone counts once a
    pair has placed the corridor's walls, or once it is a wall by itself: no marking over its
    frames, and its skirting's top edge beside it (furniture has none). After the turn a lane line
    or a bench's foot with the carried width would place the centre line off."""
    W = tracker.width
    if 1.0 in seen and -1.0 in seen:
        yl, yr = seen[1.0], seen[-1.0]
        width = yl.position - yr.position
        wider = W is not None and (1.0 + WIDTH_TOLERANCE) * W < width <= WIDER_MAX * W
        solid = picks[1.0].solid and picks[-1.0].solid
        if wider and tracker.wider_pair(width if solid else None) >= WIDER_FRAMES:
            tracker.reset_width()
            W = None
        if (W is None and solid) or (W is not None and abs(width - W) <= WIDTH_TOLERANCE * W):
            tracker.update_width(width, yl.variance + yr.variance + (width / h) ** 2 * h_var)
            mid = 0.5 * (yl.position + yr.position)
            return -mid, 0.25 * (yl.variance + yr.variance) + (mid / h) ** 2 * h_var, "floor_pair"
        seen = {s: c for s, c in seen.items() if tracker.at_wall(s, c.position)
                and (tracker.walls_placed() or _walled(picks[s]))}
        if len(seen) != 1:
            return math.nan, UNSEEN, "none"
    W, W_var = tracker.width, tracker.width_var
    for s, name in ((1.0, "floor_left"), (-1.0, "floor_right")):
        placed = tracker.walls_placed() or _walled(picks[s])
        if s in seen and W is not None and placed and tracker.at_wall(s, seen[s].position):
            c = seen[s]
            return s * 0.5 * W - c.position, c.variance + 0.25 * W_var + (c.position / h) ** 2 * h_var, name
    cl, cr = (next(iter(junctions.side_lines(ceiling, s, tracker.params)), None) for s in (1.0, -1.0))
    if cl is not None and cr is not None and W is not None:
        ratio = (cl.position + cr.position) / (2.0 * (cl.position - cr.position))
        var = W * W * (cl.variance + cr.variance) / (cl.position - cr.position) ** 2 + ratio * ratio * W_var
        return -W * ratio, var, "ceiling_pair"
    return math.nan, UNSEEN, "none"


REPAIR_TOLERANCE = 0.03
"""A pair of lines whose width is within this share of the tracked width replaces picks of another
width (a border band or a lane line inside one wall, with the carried width, passes for its wall)."""


def _paired_to_width(picks: dict, options: dict, width: float | None) -> dict:
    """The sides' picks, or where the two picks' width differs from the tracked `width` by over
    REPAIR_TOLERANCE, the pair of lines with a skirting's top edge beside them and not called
    markings (`options`: per side, (line, solid, unmarked)) whose width is nearest it, within
    REPAIR_TOLERANCE: the width is one number per corridor, and of the competing pairs of walls'
    lines the one of that width is the walls (furnished_pale_gallery)."""
    left, right = picks[1.0].line, picks[-1.0].line
    if width is None or left is None or right is None:
        return picks
    if abs(left.position - right.position - width) <= REPAIR_TOLERANCE * width:
        return picks
    pairs = [(abs(a[0].position - b[0].position - width), a, b) for a in options[1.0] for b in options[-1.0]]
    best = min(pairs, key=lambda e: e[0], default=None)
    if best is None or best[0] > REPAIR_TOLERANCE * width:
        return picks
    return {s: junctions.SidePick(line, solid, clear, None) for s, (line, solid, clear) in zip((1.0, -1.0), best[1:])}


def _walled(pick: junctions.SidePick) -> bool:
    """Whether a side's pick is a wall by itself: no marking over its frames, and its skirting's top
    edge beside it (furniture has none)."""
    return pick.unmarked and pick.skirting_m is not None


def _span(seen: dict, tracker: CorridorTracker, lateral: float) -> tuple[float, float]:
    """Left and right wall relative to the camera (y in C): seen at its tracked wall, or from the
    tracked width (a pick beyond the wall, a line on it, would ask the end wall to span it too)."""
    W = tracker.width if tracker.width is not None else DEFAULT_SPAN_M
    lat = lateral if math.isfinite(lateral) else 0.0
    left, right = 0.5 * W - lat, -0.5 * W - lat
    if 1.0 in seen and tracker.at_wall(1.0, seen[1.0].position):
        left = seen[1.0].position
    if -1.0 in seen and tracker.at_wall(-1.0, seen[-1.0].position):
        right = seen[-1.0].position
    return left, right


DEFAULT_SPAN_M = 1.2
"""Span an end-wall line must half cover before any width was measured, metres."""


def _opening(seen: dict, end: Candidate | None, width: float | None, p: CorridorParams) -> tuple[float, float, int]:
    """Where a side junction ends in front of the end wall, by at most a corridor's width and
    at least end_margin_m: the near edge of the next corridor's opening."""
    if end is None or width is None:
        return math.nan, UNSEEN, 0
    ends = [(c.hi, s) for s, c in seen.items() if end.position - width - p.end_margin_m <= c.hi
            <= end.position - p.end_margin_m]
    if not ends:
        return math.nan, UNSEEN, 0
    hi, side = min(ends)
    return hi, end.variance, int(side)
