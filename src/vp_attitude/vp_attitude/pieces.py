"""Long floor lines seen only in pieces (seed §3.1): a pale skirting's foot on a tiled floor.

A skirting whose shade lies between the floor tiles' changes contrast at every tile, and the tile
joints that meet its foot cut it there: the foot's projection is a row of great-circle arcs, each
shorter than a junction's `min_length_m`, on one circle, while its top edge, on the bare wall, is
whole. Taken alone the top edge puts the wall h / (h - s) too far out (7-9 cm: a hospital ward's
and a pale gallery's lateral offset erred by 3-5 cm). Pure NumPy, no ROS.
"""
from __future__ import annotations

from .junctions import Candidate, cluster, is_skirting_of

PIECE_PX = 1.5
"""Short floor lines within this many pixels' angle of one another are pieces of one line."""


def joined_pieces(pieces: list[Candidate], lines: list[Candidate], h: float, pixel: float,
                  min_length: float) -> list[Candidate]:
    """The long floor lines among the short `pieces` (each under `min_length`): pieces within
    PIECE_PX pixels' angle of one another join (`junctions.cluster`) when together they span
    `min_length`. A joined line counts only as a wall's foot, with its skirting's top edge beside it
    among the long `lines` (`is_skirting_of`, `_lone_top`): a tile joint, the other floor line that
    comes in pieces, has none, unless it lies that near a wall's foot seen whole. None at h <= 0
    (odometry on or under the floor)."""
    return [line for line in joined(pieces, h, pixel) if line.hi - line.lo >= min_length and
            any(_lone_top(line, t, lines) for t in lines if is_skirting_of(t.position, line.position))]


def joined(pieces: list[Candidate], h: float, pixel: float) -> list[Candidate]:
    """The `pieces` joined into lines: those within PIECE_PX pixels' angle of one another
    (`junctions.cluster`), in the order of their positions. None at h <= 0."""
    out, rest = [], sorted(pieces, key=lambda c: c.position) if h > 0.0 else []
    while rest:
        a = abs(rest[0].position)
        tol = (h * h + a * a) / h * PIECE_PX * pixel
        out.append(cluster(rest, tol))
        rest = [c for c in rest if abs(c.position - rest[0].position) > tol]
    return out


def _lone_top(foot: Candidate, top: Candidate, lines: list[Candidate]) -> bool:
    """Whether `top` is the top edge of `foot` alone among the long `lines`: none lies between them
    (the foot of a skirting seen whole, next to its top edge) and none beyond `top` has it for its
    foot (`is_skirting_of`)."""
    a, b = sorted((abs(foot.position), abs(top.position)))
    return not any(a < abs(u.position) < b or is_skirting_of(u.position, top.position)
                   for u in lines if u.position * top.position > 0.0)
