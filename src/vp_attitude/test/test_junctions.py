"""One side's junction among its floor lines, and a lone top edge placed back at its foot."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from vp_attitude.corridor_track import CorridorParams
from vp_attitude.junctions import Candidate, FloorTexture, SidePick, lone_top_to_foot, side_junction, side_lines

H, S = 1.4, 0.1                 # the camera's height, the skirting's
RATIO = H / (H - S)             # a skirting's top edge lies this many times its foot's distance out
PIXEL = math.radians(0.385)
CONFIG = Path(__file__).resolve().parents[1] / "config" / "corridor.yaml"
PARAMS = CorridorParams(**yaml.safe_load(CONFIG.read_text())["vp_attitude_node"]["ros__parameters"]["corridor"])
NO_TEXTURE = FloorTexture(*(np.empty((0, 3)) if k == 2 else np.empty(0) for k in range(5)))


def line(y: float) -> Candidate:
    """A long floor line along the corridor at y (C, camera at the origin), near the camera."""
    return Candidate(y, 1e-5, -3.0, 6.0, 200)


def test_a_floor_line_inside_the_foot_at_the_skirting_ratio_leaves_the_foot_with_its_top() -> None:
    """A tile joint inside the left wall's foot lies where a skirting's foot would lie under the
    foot's line: the joint, the foot and the skirting's top edge are a chain of two skirting ratios.
    The outer pair is the wall (the wall above a skirting is bare, a floor has joints), and its
    skirting's height is the one measured."""
    foot = 1.3
    own = [line(foot / RATIO), line(foot), line(foot * RATIO)]
    pick = side_junction(own, ["junction"] * 3, [False] * 3, [True] * 3, NO_TEXTURE, 12, (S, H, PIXEL, True))
    assert pick.line.position == pytest.approx(foot, abs=1e-9)
    assert pick.skirting_m == pytest.approx(S, abs=1e-6)


def test_a_foot_with_its_top_edge_alone_is_picked_as_before() -> None:
    """No joint inside: the foot and its skirting's top edge, and a dado rail far beyond."""
    foot = 1.3
    own = [line(foot), line(foot * RATIO), line(foot * H / (H - 1.0))]
    pick = side_junction(own, ["junction"] * 3, [False] * 3, [True] * 3, NO_TEXTURE, 12, (S, H, PIXEL, True))
    assert pick.line.position == pytest.approx(foot, abs=1e-9)


def sides(left: Candidate | None, left_skirting: float | None = None) -> dict:
    """Picks with the left line (its skirting's height if its top edge was beside it) and no right one."""
    return {1.0: SidePick(left, True, False, left_skirting), -1.0: SidePick(None, False, False, None)}


@pytest.mark.parametrize("wall_error", [-0.02, 0.0, 0.025])
def test_a_lone_top_edge_on_a_side_alone_is_placed_at_the_foot_nearer_its_tracked_wall(wall_error: float) -> None:
    """The left wall's pale foot unseen, its skirting's top edge seen, and the right wall unseen: no
    width to test it against, but the tracked wall (the odometry drifts it a few cm) lies nearer the
    foot than the edge, which is within the 8 cm a side may lie from its wall."""
    foot, width = 1.25, 2.57
    top = line(foot * RATIO)
    walls = {1.0: foot + wall_error, -1.0: foot - width + wall_error}
    out = lone_top_to_foot({1.0: top}, sides(top), width, walls, (S, H, PIXEL, True), 0.03)
    assert out[1.0].position == pytest.approx(foot, abs=1e-9)


def test_a_lone_line_at_its_tracked_wall_stays_and_so_does_a_foot_with_its_top() -> None:
    """A lone line at its wall is the foot; a line with its skirting's top edge beside it is never
    moved; nor is a side before its walls were placed."""
    foot, width = 1.25, 2.57
    walls = {1.0: foot, -1.0: foot - width}
    for seen, picks, wall in (({1.0: line(foot)}, sides(line(foot)), walls),
                              ({1.0: line(foot * RATIO)}, sides(line(foot * RATIO), S), walls),
                              ({1.0: line(foot * RATIO)}, sides(line(foot * RATIO)), {1.0: None, -1.0: None})):
        assert lone_top_to_foot(seen, picks, width, wall, (S, H, PIXEL, True), 0.03) == seen


def test_after_the_turn_a_line_ending_before_the_corner_is_no_side_line() -> None:
    """Just after a turn the inner wall begins at the corner, 0.65 m ahead: a tile joint 9 cm inside
    its line, on the crossing corridor's floor from 1.5 m behind to 0.1 m behind, is no wall's line;
    in the first corridor (no corner) it is one, the innermost."""
    joint, wall = Candidate(-1.2, 1e-5, -1.5, -0.1, 80), Candidate(-1.29, 1e-5, 0.7, 6.0, 200)
    assert [c.position for c in side_lines([joint, wall], -1.0, PARAMS, 0.65)] == [-1.29]
    assert [c.position for c in side_lines([joint, wall], -1.0, PARAMS)] == [-1.2, -1.29]
