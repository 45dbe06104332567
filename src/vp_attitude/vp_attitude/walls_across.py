"""Lines across the corridor on the floor: the end wall's junction ahead (seed §5.3) and the
start wall behind. A wall's skirting shows a second line h / (h - s) farther once assumed on the
floor (junctions.py). Pure NumPy, no ROS.
"""
from __future__ import annotations

import math

from .junctions import RESOLVED_PX, Candidate, is_skirting_of, physical_lines, skirting_px
from .pieces import joined

PAIR_RATIO = (1.03, 1.25)
"""Two across lines this many times apart are the skirting's foot and top (the skirting's h / (h - s)
with its edges pushed apart by the blur)."""

EDGE_PUSH_PX = 0.5
"""The blur pushes each edge of a band thinner than RESOLVED_PX this many pixels outside it: a far
skirting's top edge, seen alone, lies this much above the skirting (two_corridors' lone top edges
0.45-0.6 px from 8 to 18 m; stress_atrium's foot and top both about 0.5 px outside at 15 m)."""


PAIR_TOLERANCE = 0.025
"""A thin skirting's foot and top edge lie at most this share farther apart than `blurred_ratio`
(eval_corridor.py's 15 scenes at 640x480: its pairs -2.2 to +2.3 %; a floor line 0.8-1.5 m before
the wall with the top edge +3.2 to +7.8 %)."""


def blurred_ratio(near: float, s: float, h: float, pixel: float) -> float:
    """far / near of a skirting's foot seen at `near` and its top edge (height s; camera height h), both
    placed on the floor, each pushed EDGE_PUSH_PX outside the band where it spans under RESOLVED_PX pixels."""
    push = EDGE_PUSH_PX * pixel if skirting_px(s, h, near, pixel) < RESOLVED_PX else 0.0
    foot = h / math.tan(math.atan2(h, near) - push)
    return h / math.tan(math.atan2(h - s, foot) - push) / near


def end_wall(cands: list[Candidate], left: float, right: float, side_end: float | None, tol: float,
              skirting: tuple[float, float, float]) -> Candidate | None:
    """The end wall's floor junction: of the across lines ahead spanning half the corridor, the
    one nearest where the side junctions end (the corner; the nearest, if none was seen).

    The skirting (`skirting`: its height s, the camera's height h, the pixel's angle) shows as a
    second line h / (h - s) farther once assumed on the floor; the blur pushes both edges of its
    thin band apart by a fraction of a pixel, so a pair is placed by its mean depression, which is
    the skirting's middle, s / 2 up. Of several partners, the one nearest h / (h - s): a lane line
    round the turn 0.25 m inside the wall is another (furnished_narrow_service). Where the skirting
    spans fewer than RESOLVED_PX pixels the two merge into its top edge, seen EDGE_PUSH_PX above
    the skirting, placed back at its foot; a pair that thin over PAIR_TOLERANCE wider than its
    blurred ratio is a floor line before the wall (a tile joint 1 m before it) and the top edge,
    which alone is placed (two_corridors' second corridor at 12-14 m: 4 % near). A
    line alone that far beyond the side junctions' end is a top edge whose foot was not resolved:
    the corner is the end wall."""
    half = 0.5 * (left - right)
    wide = physical_lines([c for c in cands if c.position > 0.0 and min(c.hi, left) - max(c.lo, right) >= half], tol)
    if not wide:
        return None
    ref = side_end if side_end is not None else 0.0
    best = min(wide, key=lambda c: abs(c.position - ref))
    s, h, pixel = skirting
    ratios = [(max(c.position, best.position) / min(c.position, best.position), c) for c in wide if c is not best]
    pair = [(abs(r - h / (h - s)), c) for r, c in ratios if PAIR_RATIO[0] < r < PAIR_RATIO[1]]
    if pair:
        near, far = sorted((best, min(pair, key=lambda e: e[0])[1]), key=lambda c: c.position)
        a, b = near.position, far.position
        if skirting_px(s, h, a, pixel) >= RESOLVED_PX or b / a <= blurred_ratio(a, s, h, pixel) * (1 + PAIR_TOLERANCE):
            middle = 0.5 * (math.atan2(h, a) + math.atan2(h, b))
            return Candidate((h - 0.5 * s) / math.tan(middle), best.variance, best.lo, best.hi, best.support)
        best = far
    if skirting_px(s, h, best.position, pixel) < RESOLVED_PX:
        top = math.atan2(h, best.position) + EDGE_PUSH_PX * pixel
        return Candidate((h - s) / math.tan(top), best.variance, best.lo, best.hi, best.support)
    if side_end is not None and is_skirting_of(best.position, side_end):
        return Candidate(side_end, best.variance, best.lo, best.hi, best.support)
    return best


def end_wall_in_pieces(pieces: list[Candidate], held: float | None, left: float, right: float, gate: float,
                       h: float, pixel: float, min_length: float) -> Candidate | None:
    """The end wall's floor junction seen only in pieces, where its track holds it (`held`, carried by
    the odometry): the short across `pieces` joined (`pieces.joined`) that span `min_length` inside
    the corridor, within `gate` metres of it; the nearest to it. A pale skirting on a checkered floor
    shows its foot against the dark tiles only (furnished_pale_gallery, 2.6 m before its end wall:
    pieces 0.4 m long, a tile apart); the other across lines in pieces lie farther from the wall
    than the gate (there the nearest tile joint, 0.5 m; furnished_hotel_runner's runner end, 0.4 m).
    None while the track holds no end wall."""
    if held is None or held <= 0.0:
        return None
    near = [c for c in joined(pieces, h, pixel)
            if abs(c.position - held) <= gate and min(c.hi, left) - max(c.lo, right) >= min_length]
    return min(near, key=lambda c: abs(c.position - held), default=None)


START_WALL_M = 2.0
"""The start wall is looked for up to this far behind the camera (its skirting's top edge up to
h / (h - s) farther), metres: the vehicle starts in front of it."""

START_WIDTH_SIGMA_M = 0.05
"""Sigma of the width from the start wall (its ends at the corners; 15 scenes' first frames: 1.6-10 cm
under the width, the skirtings' faces 1.5 cm out of the walls and furniture near a corner)."""


def start_wall_width(cands: list[Candidate], h: float, s: float, tol: float) -> float | None:
    """The corridor's width from the start wall at the vehicle's first frame: the farthest across
    line behind the camera, within START_WALL_M, running past it on both sides, is the wall's skirting
    top edge (the foot, on a floor of its shade, is often not seen); it runs from one side wall's
    skirting to the other's, h / (h - s) too long once assumed on the floor. None if none is seen."""
    reach = -START_WALL_M * h / (h - s)
    behind = [c for c in physical_lines([c for c in cands if reach <= c.position < 0.0], tol) if c.lo < 0.0 < c.hi]
    if not behind:
        return None
    top = min(behind, key=lambda c: c.position)
    return (top.hi - top.lo) * (h - s) / h
