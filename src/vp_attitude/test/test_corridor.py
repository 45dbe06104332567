"""corridor_pose on synthetic labelled planes: offset, height, end wall, opening, furniture, fallbacks."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.spatial.transform import Rotation

from fisheye_camera.mount import R_BASE_CAM, p_world_cam
from vp_attitude.corridor import (
    UNSEEN,
    CorridorParams,
    CorridorTracker,
    FrameLines,
    corridor_frame,
    corridor_pose,
)
from vp_attitude.corridor_track import END_SWITCH_FRAMES, MARKING_LLR, UNMARKED_LLR, LineTrack, MarkingEvidence
from vp_attitude.junctions import Candidate, Verdict
from vp_attitude.walls_across import EDGE_PUSH_PX, end_wall

W, END, OPEN = 2.4, 40.0, 37.6      # corridor width, end wall, near edge of the left opening (world x)
SKIRT_IN, SKIRT_UP = 0.015, 0.10    # a skirting board's top edge: 1.5 cm out of the wall, 10 cm up
CABINET = 0.45                      # a cabinet's depth
CONFIG = Path(__file__).resolve().parents[1] / "config" / "corridor.yaml"
PARAMS = CorridorParams(**yaml.safe_load(CONFIG.read_text())
                        ["vp_attitude_node"]["ros__parameters"]["corridor"])


def corridor_lines(furniture: bool = False, left_wall: bool = True, right_wall: bool = True,
                   end_wall: bool = True, end_junction: bool = True, marking: bool = False,
                   cabinet: tuple[float, float] | None = None, pale_left: bool = False,
                   start_wall: float | None = None, band: tuple[float, float] | None = None, pale_end: bool = False,
                   hidden_foot: tuple[float, float] | None = None) -> list:
    """(start, end, label) world segments of a corridor along x that turns left at its end.
    `marking`: a painted stripe 6 cm wide, 0.3 m inside the left wall; `cabinet`: (x0, x1) of a
    cabinet 0.45 m deep along the left wall, hiding its junction, skirting and the floor there;
    `pale_left`: the left junction seen only in 0.45 m pieces, one per floor tile (a pale skirting's
    foot between the tile shades); `start_wall`: x of the wall the corridor starts at (its foot and
    its skirting's top edge across the corridor), else the side walls run on behind the camera;
    `band`: (inner, outer) depth inside the right wall of a dark border band's edges, the floor joints
    unseen on it and beyond it (a lobby's stone border); `pale_end`: the end wall's foot seen only against the dark
    tiles, in 0.4 m pieces a tile apart, and no skirting edge (a pale skirting on a checkered floor);
    `hidden_foot`: (x0, x1) of the left junction unseen, its skirting's top edge seen (shelving's
    plinth in front of the foot)."""
    half = W / 2
    start = -5.0 if start_wall is None else start_wall
    segs = []
    if start_wall is not None:
        segs.append(([start, -half, 0.0], [start, half, 0.0], 1))
        segs.append(([start + SKIRT_IN, -half, SKIRT_UP], [start + SKIRT_IN, half, SKIRT_UP], 1))
    for side, on in ((1.0, left_wall), (-1.0, right_wall)):
        stop = OPEN if side > 0 else END
        spans = [(start, stop)]
        if cabinet is not None and side > 0:
            spans = [(start, cabinet[0]), (cabinet[1], stop)]
            segs.append(([cabinet[0], half - CABINET, 0.0], [cabinet[1], half - CABINET, 0.0], 0))
        for a, b in [(a, b) for a, b in spans if b > a] if on else ():
            pieces = [(x, x + 0.45) for x in np.arange(a, b, 0.5)] if pale_left and side > 0 else [(a, b)]
            if hidden_foot is not None and side > 0:
                pieces = [(x0, x1) for x0, x1 in ((a, hidden_foot[0]), (hidden_foot[1], b)) if x1 > x0]
            segs += [([x0, side * half, 0.0], [x1, side * half, 0.0], 0) for x0, x1 in pieces]
            segs.append(([a, side * (half - SKIRT_IN), SKIRT_UP], [b, side * (half - SKIRT_IN), SKIRT_UP], 0))
            segs.append(([a, side * half, 1.0], [b, side * half, 1.0], 0))                 # dado rail
    if pale_end:
        segs += [([END, y, 0.0], [END, y + 0.4, 0.0], 1) for y in np.arange(-half + 0.05, half + W, 1.0)]
    elif end_wall and end_junction:
        segs.append(([END, -half, 0.0], [END, half + W, 0.0], 1))                          # end wall junction
    if end_wall and not pale_end:
        segs.append(([END - SKIRT_IN, -half, SKIRT_UP], [END - SKIRT_IN, half + W, SKIRT_UP], 1))
        segs.append(([OPEN, half, 0.0], [OPEN, half + W, 0.0], 1))                         # side corridor's wall
    if marking:
        segs += [([-5.0, y, 0.0], [END, y, 0.0], 0) for y in (half - 0.36, half - 0.3)]
    if band is not None:
        segs += [([start, -(half - d), 0.0], [END, -(half - d), 0.0], 0) for d in band]
    floor_from = -(half - band[0]) if band is not None else -half
    for y in (-0.6, 0.0, 0.6):                                                             # floor tiles: 0.5 m pieces
        segs += [([x, y, 0.0], [x + 0.45, y, 0.0], 0) for x in np.arange(20.0, END, 0.5)]
    for x in np.arange(20.0, END, 0.5):
        inside = half - (CABINET if cabinet is not None and cabinet[0] <= x <= cabinet[1] else 0.0)
        segs += [([x, y, 0.0], [x, min(y + 0.45, inside - 0.02), 0.0], 1)
                 for y in np.arange(floor_from + 0.02, inside, 0.5)]
    if furniture:                                                                          # a bench's long floor edge
        segs.append(([30.0, half - 0.35, 0.0], [36.0, half - 0.35, 0.0], 0))
    return segs


def frame(position, yaw: float = 0.0, noise_deg: float = 0.03, seed: int = 0, **kw) -> tuple:
    """FrameLines of the corridor seen from base_link at `position`, plus the camera's pose."""
    rng = np.random.default_rng(seed)
    R_world_base = Rotation.from_euler("ZYX", [yaw, 0.02, -0.03]).as_matrix()
    R_cam_world = (R_world_base @ R_BASE_CAM).T
    cam = p_world_cam(R_world_base, np.asarray(position, float))
    normals, labels, rays, owner = [], [], [], []
    for a, b, label in corridor_lines(**kw):
        pts = np.linspace(a, b, 200) - cam
        r = pts @ R_cam_world.T
        r /= np.linalg.norm(r, axis=1, keepdims=True)
        r = r[r[:, 2] > math.cos(math.radians(92.0))]
        if len(r) < 20:
            continue
        n = np.cross(np.subtract(a, cam), np.subtract(b, cam)) @ R_cam_world.T
        n = Rotation.from_rotvec(np.radians(noise_deg) * rng.normal(size=3)).apply(n / np.linalg.norm(n))
        owner += [len(normals)] * len(r)
        normals.append(n)
        labels.append(label)
        rays.append(r)
    lines = FrameLines(np.array(normals), np.array(labels), np.vstack(rays), np.array(owner), R_cam_world,
                       math.radians(0.385))
    return lines, cam, R_world_base @ R_BASE_CAM


def fly(xs, y=0.2, z=1.5, **kw) -> list:
    """Corridor poses of a flight along x (the same tracker), odometry = truth."""
    tracker = CorridorTracker(PARAMS)
    out = []
    for k, x in enumerate(xs):
        lines, cam, R_odom_cam = frame([x, y, z], seed=k, **kw)
        out.append((corridor_pose(lines, cam, R_odom_cam, 1e-4, tracker), cam))
    return out


def assert_walls_placed(poses: list, lateral_tol: float, width_tol: float) -> None:
    """Every pose from both walls' junctions, its offset and the width right within the tolerances."""
    for pose, cam in poses:
        assert pose.lateral_source == "floor_pair"
        assert pose.lateral_m == pytest.approx(cam[1], abs=lateral_tol)
        assert pose.width_m == pytest.approx(W, abs=width_tol)


def test_offset_height_end_distance_and_opening() -> None:
    poses = fly([33.2, 34.0, 34.8, 35.6])
    first, _ = poses[0]  # the lines not yet confirmed by a second frame (the first corridor needs no settling)
    assert first.lateral_source == "none" and first.lateral_var == UNSEEN
    for pose, cam in poses[1:]:
        assert pose.lateral_source == "floor_pair"
        assert pose.lateral_m == pytest.approx(cam[1], abs=0.02)
    for pose, cam in poses[2:]:
        assert pose.height_m == pytest.approx(cam[2], abs=0.03)
        assert pose.end_m == pytest.approx(END - cam[0], rel=0.05)
        assert pose.opening_side == 1 and pose.opening_m == pytest.approx(OPEN - cam[0], abs=0.05)
        assert pose.width_m == pytest.approx(W, abs=0.03)
        assert 0.0 < pose.lateral_var < 0.01 ** 2 and 0.0 < pose.end_var < 0.1 ** 2


def test_an_unresolved_end_junction_is_taken_at_the_corner_not_at_the_skirting():
    """Only the end wall's skirting edge is seen (as at 320x240): taken for a floor line it lies
    h / (h - 0.1) beyond the wall; the side junction's end (the corner) gives the distance."""
    for pose, cam in fly([34.0, 34.8, 35.6], end_junction=False)[1:]:
        assert pose.end_m == pytest.approx(END - cam[0], rel=0.02)


@pytest.mark.parametrize("distance", [8.0, 12.0, 15.0])
def test_a_far_end_wall_seen_as_its_blurred_skirting_top_is_placed_at_its_foot(distance: float) -> None:
    """Beyond ~6 m the end wall's skirting spans under RESOLVED_PX: its top edge is seen alone,
    pushed EDGE_PUSH_PX above the skirting by the blur. Taken for the top edge itself, it put the
    wall 2-4 % too far at 8-15 m."""
    h, s, pixel = 1.5, SKIRT_UP, math.radians(0.385)
    seen = math.atan2(h - s, distance) - EDGE_PUSH_PX * pixel
    line = Candidate(h / math.tan(seen), 0.01, -1.5, 1.5, 100)
    end = end_wall([line], W / 2, -W / 2, None, 0.04, (s, h, pixel))
    assert end.position == pytest.approx(distance, rel=0.005)


@pytest.mark.parametrize("distance", [10.0, 12.0, 14.0])
@pytest.mark.parametrize("joint_before", [None, 1.2])
def test_a_far_end_wall_is_placed_by_its_thin_skirting_not_by_a_floor_joint_before_it(
        distance: float, joint_before: float | None) -> None:
    """Beyond ~6 m both edges of the end wall's skirting are seen, each pushed EDGE_PUSH_PX outside it
    by the blur: the pair is placed by its mean depression. A floor joint 1.2 m before the wall,
    nearest the corner, with the top edge made a pair too (its ratio within PAIR_RATIO) and put the
    wall 3-6 % near; it is 6-12 % wider than a thin skirting's, and the top edge alone places the wall."""
    h, s, pixel = 1.5, SKIRT_UP, math.radians(0.385)
    push = EDGE_PUSH_PX * pixel
    top = Candidate(h / math.tan(math.atan2(h - s, distance) - push), 0.01, -1.5, 1.5, 100)
    near = distance - joint_before if joint_before else h / math.tan(math.atan2(h, distance) + push)
    end = end_wall([Candidate(near, 0.01, -1.5, 1.5, 100), top], W / 2, -W / 2, None, 0.04, (s, h, pixel))
    assert end.position == pytest.approx(distance, rel=0.01)


def test_furniture_lines_are_not_taken_for_junctions() -> None:
    """A long bench edge on the floor near the left wall, in one frame only (floor texture beyond
    it: dropped as a marking; else unconfirmed by the tracker): the offset stays right."""
    tracker = CorridorTracker(PARAMS)
    for k, x in enumerate([33.0, 33.8, 34.6]):
        lines, cam, R_odom_cam = frame([x, -0.1, 1.4], seed=k, furniture=k == 2)
        pose = corridor_pose(lines, cam, R_odom_cam, 1e-4, tracker)
    assert pose.lateral_source in ("floor_pair", "floor_right")
    assert pose.lateral_m == pytest.approx(cam[1], abs=0.02)
    assert pose.end_m == pytest.approx(END - cam[0], rel=0.05)


def test_missing_wall_lines_fall_back_as_documented() -> None:
    tracker = CorridorTracker(PARAMS)
    steps = [dict(), dict(), dict(), dict(left_wall=False), dict(left_wall=False, right_wall=False)]
    sources = []
    for k, walls in enumerate(steps):
        lines, cam, R_odom_cam = frame([30.0 + 0.8 * k, 0.3, 1.6], seed=k, **walls)
        pose = corridor_pose(lines, cam, R_odom_cam, 1e-4, tracker)
        sources.append(pose.lateral_source)
        if k == 3:
            assert pose.lateral_m == pytest.approx(cam[1], abs=0.02)
    assert sources == ["none", "floor_pair", "floor_pair", "floor_right", "none"]
    assert math.isnan(pose.lateral_m) and pose.lateral_var == UNSEEN
    assert pose.width_m == pytest.approx(W, abs=0.03)  # the width stays tracked


def test_after_a_turn_the_offset_counts_once_consistent_over_two_frames() -> None:
    """In a corridor entered by a turn the first offset is held back (the carried estimate holds)
    until a second agrees; in the first corridor it counts at once (test above)."""
    tracker = CorridorTracker(PARAMS)
    tracker.key, tracker.travelled = (0, 1.0), 0.0  # facing +x since a turn
    sources = []
    for k in range(3):
        lines, cam, R_odom_cam = frame([30.0 + 0.8 * k, 0.3, 1.6], seed=k)
        sources.append(corridor_pose(lines, cam, R_odom_cam, 1e-4, tracker).lateral_source)
    assert sources == ["none", "none", "floor_pair"]


def test_unseen_end_wall_and_opening_are_flagged() -> None:
    """No end wall in view (too far, or hidden): end and opening unseen, the offset still measured."""
    pose, cam = fly([29.2, 30.0, 30.8], end_wall=False)[-1]
    assert pose.lateral_m == pytest.approx(cam[1], abs=0.02)
    assert math.isnan(pose.end_m) and pose.end_var == UNSEEN
    assert math.isnan(pose.opening_m) and pose.opening_var == UNSEEN and pose.opening_side == 0


@pytest.mark.parametrize("yaw, axis, sign", [(0.0, 0, 1.0), (math.pi / 2, 1, 1.0), (-1.4, 1, -1.0), (3.0, 0, -1.0)])
def test_corridor_frame_follows_the_axis_faced(yaw: float, axis: int, sign: float) -> None:
    R_cam_world = (Rotation.from_euler("z", yaw).as_matrix() @ R_BASE_CAM).T
    R_C_cam, got_axis, got_sign = corridor_frame(R_cam_world)
    assert (got_axis, got_sign) == (axis, sign)
    forward_C = R_C_cam @ R_BASE_CAM.T[:, 0]
    assert forward_C[0] == pytest.approx(math.cos(yaw - math.atan2(*(np.eye(3)[axis][[1, 0]] * sign))), abs=1e-9)


def test_a_marking_parallel_to_the_wall_is_not_its_junction() -> None:
    """A painted stripe inside the left wall, the floor joints running on across it: once the
    frames have called it a marking (the evidence of two frames), the offset and the width come
    from the walls."""
    assert_walls_placed(fly(np.arange(24.0, 35.0, 0.8), y=0.15, marking=True)[3:], 0.02, 0.05)


def test_a_cabinet_hiding_the_junction_for_10_m_leaves_the_offset_right() -> None:
    """A cabinet 0.45 m deep along the left wall from x = 26 to 36: its foot is a floor line with
    floor inside only, like a junction; the tracked width and the right wall place the centre line."""
    poses = fly(np.arange(21.0, 37.0, 0.8), y=-0.1, cabinet=(26.0, 36.0))
    hidden = [(pose, cam) for pose, cam in poses if 26.0 + PARAMS.near_m < cam[0] < 36.0 - PARAMS.near_m]
    assert len(hidden) >= 4
    for pose, cam in poses[2:]:
        assert pose.lateral_source != "none"
        assert pose.lateral_m == pytest.approx(cam[1], abs=0.02)
    assert {pose.lateral_source for pose, _ in hidden} == {"floor_right"}
    assert poses[-1][0].width_m == pytest.approx(W, abs=0.05)


def test_a_cabinet_from_the_start_wall_on_leaves_the_offset_right() -> None:
    """A cabinet along the left wall from the start wall on (a warehouse's racking): the left
    junction is never seen, and the pair of its foot and the right wall is 0.45 m too narrow. The
    start wall's skirting, seen behind at the first frame, gives the width; the right wall, a wall
    by itself (its skirting beside it, no marking), and the width place the centre line."""
    poses = fly(np.arange(20.0, 30.0, 0.8), y=0.1, cabinet=(19.0, 36.0), start_wall=19.0)
    assert poses[0][0].width_m == pytest.approx(W, abs=0.05)
    for pose, cam in poses[4:]:
        assert pose.lateral_source == "floor_right"
        assert pose.lateral_m == pytest.approx(cam[1], abs=0.02)
    assert all(pose.lateral_source != "floor_pair" for pose, _ in poses)


def test_a_lone_top_edge_that_widens_the_pair_is_placed_at_its_foot() -> None:
    """The left junction unseen from the start wall on, its skirting's top edge seen (the camera 1 m
    up): taken for the foot, it widens the pair by 4.5 %, inside the 10 % a pair may differ, and in
    the frames before the skirting's height counts as measured nothing tells it (the offset 7 cm
    off). Taken for the top edge, placed back at its foot, the pair is of the start wall's width:
    width and offsets stay right."""
    poses = fly(np.arange(21.0, 25.0, 0.8), y=-0.1, z=1.0, start_wall=20.0, hidden_foot=(19.0, 36.0))
    for pose, cam in poses[1:]:
        assert pose.lateral_source == "floor_pair"
        assert pose.lateral_m == pytest.approx(cam[1], abs=0.01)
        assert pose.width_m == pytest.approx(W, abs=0.02)


def test_a_border_band_inside_a_wall_gives_way_to_the_pair_of_the_tracked_width() -> None:
    """A dark border band inside the right wall: floor inside it and none seen beyond, its outer
    edge where a skirting's top edge would be, so it is picked for the right wall. With the width
    from the start wall, the pair of lines with their skirting beside them of that width, the two
    walls, places the centre line."""
    poses = fly(np.arange(20.0, 30.0, 0.8), y=0.1, start_wall=19.0, band=(0.45, 0.387))
    for pose, cam in poses[2:]:
        assert pose.lateral_source == "floor_pair"
        assert pose.lateral_m == pytest.approx(cam[1], abs=0.02)
        assert pose.width_m == pytest.approx(W, abs=0.05)


def test_a_pair_a_few_per_cent_narrow_gives_way_to_the_pair_of_the_tracked_width() -> None:
    """A border band inside the right wall 0.2 m deep, its outer edge where the inner edge's skirting
    top would be: the pair with the band's inner edge is 8 % narrower than the start wall's width,
    inside the 10 % a pair may differ, and taken for the walls it puts the offset 10 cm off. The pair
    of the walls, of the tracked width, places the centre line."""
    poses = fly(np.arange(20.0, 30.0, 0.8), y=0.1, start_wall=19.0, band=(0.2, 0.2 - 1.1 * SKIRT_UP / 1.4))
    for pose, cam in poses[2:]:
        assert pose.lateral_source == "floor_pair"
        assert pose.lateral_m == pytest.approx(cam[1], abs=0.02)
        assert pose.width_m == pytest.approx(W, abs=0.05)


def test_a_marking_is_told_over_frames_and_a_wall_outweighs_a_stray_cue() -> None:
    """The continuation cue on a line in one frame decides nothing; on two it is a marking. A line
    with floor joints inside and none continuing is no marking after three frames; a wall that
    shows the cue now and then among frames without it is never called one."""
    marking, plain = Verdict("marking", True), Verdict("junction", True)
    evidence = MarkingEvidence()
    first = evidence.observe(1.0, [0.9, 1.2], [marking, plain])
    assert first[0] < MARKING_LLR and first[1] < 0.0
    evidence.move(0.02)
    second = evidence.observe(1.0, [0.88, 1.18], [marking, plain])
    assert second[0] > MARKING_LLR and UNMARKED_LLR < second[1] < 0.0
    assert evidence.observe(1.0, [0.88, 1.18], [marking, plain])[1] < UNMARKED_LLR   # three frames: no marking
    wall = MarkingEvidence()
    verdicts = [plain, plain, marking, plain, plain, plain, marking, plain]
    ratios = [wall.observe(-1.0, [-1.3], [v])[0] for v in verdicts]
    assert max(ratios) < MARKING_LLR and ratios[-1] < 0.0


def test_a_junction_seen_in_pieces_is_joined_by_its_skirting() -> None:
    """The left junction only in pieces shorter than min_length_m, its skirting's top edge long: the
    pieces join into the junction (the top edge alone would put the wall 7 cm out), while the floor
    tiles' joints, also in pieces but with no skirting beside them, stay out."""
    assert_walls_placed(fly(np.arange(24.0, 33.0, 0.8), y=0.15, pale_left=True)[1:], 0.01, 0.02)


def test_a_held_end_wall_seen_near_only_in_pieces_is_placed_by_them() -> None:
    """The end wall seen whole from 12 to 6 m, then, 4.5 to 2.5 m ahead, only its foot in pieces a
    tile apart: the pieces place it where its track holds it. The floor tiles' joints, also in
    pieces and across the corridor, lie half a tile or more from it and stay out."""
    tracker = CorridorTracker(PARAMS)
    for k, (x, pale) in enumerate([(x, False) for x in range(28, 35)] + [(x, True) for x in (35.5, 36.5, 37.0, 37.5)]):
        lines, cam, R_odom_cam = frame([x, 0.1, 1.5], seed=k, pale_end=pale)
        pose = corridor_pose(lines, cam, R_odom_cam, 1e-4, tracker)
        if k > 0:
            assert pose.end_m == pytest.approx(END - cam[0], rel=0.02), (x, pale)


def test_a_held_end_wall_gives_way_only_to_a_line_three_frames_agree_on() -> None:
    """A guide line 0.7 m nearer in two frames leaves the held end wall; in three it takes its place.
    A side line (two frames) switches after two."""
    end = LineTrack(0)
    assert not end.update(3.0, 0.15, END_SWITCH_FRAMES) and end.update(3.0, 0.15, END_SWITCH_FRAMES)
    assert [end.update(2.3, 0.12, END_SWITCH_FRAMES) for _ in range(2)] == [False, False]
    assert end.value == pytest.approx(3.0) and end.update(3.0, 0.15, END_SWITCH_FRAMES)
    assert [end.update(2.3, 0.12, END_SWITCH_FRAMES) for _ in range(3)] == [False, False, True]
    assert end.value == pytest.approx(2.3)
    side = LineTrack(1, 1.2)
    assert [side.update(0.9, 0.08) for _ in range(2)] == [False, True] and side.value == pytest.approx(0.9)


def test_an_end_wall_held_from_far_gives_way_in_two_frames_to_a_line_beyond_it_seen_nearer() -> None:
    """An end wall held from a pick 9 m ahead (variance 16 times this one's) gives way in two frames
    to a line 1 m beyond it, as an empty track would; a line nearer than the held one, however well
    seen, still needs three."""
    far, near = 0.4 ** 2, 0.1 ** 2
    end = LineTrack(0)
    assert [end.update(9.0, 0.45, END_SWITCH_FRAMES, far) for _ in range(2)] == [False, True]
    end.move(np.array([4.0, 0.0, 0.0]))
    assert [end.update(6.0, 0.3, END_SWITCH_FRAMES, near) for _ in range(2)] == [False, True]
    assert end.value == pytest.approx(6.0) and end.variance == pytest.approx(near)
    held = LineTrack(0, 6.0, variance=far)
    assert [held.update(5.0, 0.25, END_SWITCH_FRAMES, near) for _ in range(3)] == [False, False, True]
