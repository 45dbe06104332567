"""Planner core: eqs. 4.1/4.2 on synthetic rotations, the z freeze, the turn, the fallback, the stop."""
import dataclasses

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from setpoint_planner.planner import (
    CorridorFix,
    CorridorPlanner,
    Phase,
    PlannerParams,
    advance_step,
    corridor_rotation,
)

R_BASE_CAM = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])


def params(turn="left", heading="vision", lateral="odometry", trigger="range", drift_lead=0.0, holds=3):
    return PlannerParams(step_m=1.0, altitude_m=1.5, turn_distance_m=2.5, stop_distance_m=2.5,
                         turn=turn, turn_offset_m=1.2, turn_yaw_within_m=0.15, align_deg=15.0,
                         heading_source=heading, lateral_source=lateral, turn_trigger=trigger,
                         centre_jump_m=0.5, drift_lead=drift_lead, end_wall_range_m=8.0, centre_first_m=0.02,
                         centre_first_holds=holds)


def perfect_vision(R_world_base):
    """The true R_cam_world for a vehicle attitude: (R_world_base R_base_cam)^T."""
    return (R_world_base @ R_BASE_CAM).T


def test_eq_4_1_recovers_the_corridor_frame():
    R_wb = Rotation.from_euler("xyz", [0.1, -0.05, 0.7]).as_matrix()
    R_corr = Rotation.from_euler("z", 0.02).as_matrix()
    R_cw = (R_wb @ R_BASE_CAM).T @ R_corr
    np.testing.assert_allclose(corridor_rotation(R_wb, R_BASE_CAM, R_cw), R_corr, atol=1e-12)


def test_eq_4_2_step_has_its_z_frozen():
    R = Rotation.from_euler("y", -0.2).as_matrix()  # a pitched estimate, as while accelerating
    delta = advance_step(R, np.array([1.0, 0.0, 0.0]), 1.0)
    assert delta[2] == 0.0
    assert delta[0] == pytest.approx(np.cos(0.2))


def test_setpoint_advances_cumulatively_along_the_corridor_at_fixed_altitude():
    planner = CorridorPlanner(params())
    R_wb = Rotation.from_euler("xyz", [0.05, 0.1, 0.0]).as_matrix()
    sps = [planner.advance_setpoint(np.array([1.0, 0.0, 1.4]), R_wb, R_BASE_CAM, perfect_vision(R_wb), 30.0)
           for _ in range(5)]
    np.testing.assert_allclose(sps[-1].position, [6.0, 0.0, 1.5], atol=1e-9)
    assert sps[-1].yaw == pytest.approx(0.0, abs=1e-12)


def test_yaw_error_of_the_vision_tilts_the_step():
    planner = CorridorPlanner(params())
    R_wb = np.eye(3)
    err = Rotation.from_euler("z", np.radians(2.0)).as_matrix()
    sp = planner.advance_setpoint(np.zeros(3), R_wb, R_BASE_CAM, perfect_vision(R_wb) @ err, 30.0)
    assert np.degrees(np.arctan2(sp.position[1], sp.position[0])) == pytest.approx(2.0, abs=1e-9)
    assert np.degrees(sp.yaw) == pytest.approx(2.0, abs=1e-9)


def test_rejected_frame_reuses_the_last_accepted_corridor_rotation():
    planner = CorridorPlanner(params())
    R_wb = np.eye(3)
    err = Rotation.from_euler("z", np.radians(3.0)).as_matrix()
    first = planner.advance_setpoint(np.zeros(3), R_wb, R_BASE_CAM, perfect_vision(R_wb) @ err, 30.0)
    # The vehicle has since yawed: reusing R_world_corridor (not R_cam_world) keeps the same step.
    R_wb2 = Rotation.from_euler("z", 0.3).as_matrix()
    second = planner.advance_setpoint(np.zeros(3), R_wb2, R_BASE_CAM, None, 30.0)
    np.testing.assert_allclose(second.position - first.position, first.position - [0.0, 0.0, 1.5], atol=1e-12)
    assert planner.counters.fallbacks == 1 and planner.counters.accepted == 1


def test_no_vision_yet_holds_position_and_heading():
    planner = CorridorPlanner(params())
    R_wb = Rotation.from_euler("z", 0.4).as_matrix()
    sp = planner.advance_setpoint(np.array([1.0, 0.2, 1.4]), R_wb, R_BASE_CAM, None, 30.0)
    np.testing.assert_allclose(sp.position, [1.0, 0.2, 1.5])
    assert sp.yaw == pytest.approx(0.4)
    assert planner.counters.held_without_vision == 1


@pytest.mark.parametrize("turn, sign", [("left", 1.0), ("right", -1.0)])
def test_turn_puts_the_setpoint_on_the_next_centre_line_and_switches_axis(turn, sign):
    planner = CorridorPlanner(params(turn))
    R_wb = np.eye(3)
    vision = perfect_vision(R_wb)
    planner.advance_setpoint(np.array([36.0, 0.0, 1.5]), R_wb, R_BASE_CAM, vision, 4.0)
    # Vehicle at x = 37.8, 2.2 m from the end wall at x = 40: the next centre line is x = 38.8.
    sp = planner.advance_setpoint(np.array([37.8, 0.0, 1.5]), R_wb, R_BASE_CAM, vision, 2.2)
    assert planner.phase is Phase.LAST_CORRIDOR
    np.testing.assert_allclose(sp.position, [38.8, 0.0, 1.5], atol=1e-9)
    np.testing.assert_allclose(planner.turn_position, [37.8, 0.0, 1.5])
    # Still facing the old end wall (1.5 m away, under the stop distance): hold, no stop; the yaw
    # waits until the vehicle is within 0.15 m of the turn point (0.3 m here: still braking).
    yaws = []
    for x, ahead in ((37.8, 2.2), (38.5, 1.5), (38.7, 1.3)):
        if x > 37.8:
            sp = planner.advance_setpoint(np.array([x, 0.0, 1.5]), R_wb, R_BASE_CAM, vision, ahead)
        yaws.append(np.degrees(sp.yaw))
        assert planner.phase is Phase.LAST_CORRIDOR
        np.testing.assert_allclose(sp.position, [38.8, 0.0, 1.5], atol=1e-9)
    assert yaws == pytest.approx([0.0, 0.0, sign * 90.0])
    # Facing the new corridor (within 15 deg): the advance follows the new axis.
    R_turned = Rotation.from_euler("z", sign * np.radians(80.0)).as_matrix()
    sp = planner.advance_setpoint(np.array([38.8, 0.0, 1.5]), R_turned, R_BASE_CAM, perfect_vision(R_turned), 30.0)
    np.testing.assert_allclose(sp.position, [38.8, sign * 1.0, 1.5], atol=1e-9)


def test_stop_at_the_end_of_the_last_corridor_holds_position():
    planner = CorridorPlanner(params(None))
    R_wb = np.eye(3)
    planner.advance_setpoint(np.array([60.0, 0.1, 1.5]), R_wb, R_BASE_CAM, perfect_vision(R_wb), 10.0)
    sp = planner.advance_setpoint(np.array([67.6, 0.1, 1.5]), R_wb, R_BASE_CAM, perfect_vision(R_wb), 2.4)
    assert planner.phase is Phase.COMPLETE
    np.testing.assert_allclose(sp.position, [67.6, 0.1, 1.5])
    again = planner.advance_setpoint(np.array([67.7, 0.1, 1.5]), R_wb, R_BASE_CAM, perfect_vision(R_wb), 2.3)
    np.testing.assert_allclose(again.position, sp.position)


def fix(lateral=None, end=None, along=(1.0, 0.0, 0.0)):
    return CorridorFix(np.array(along), lateral, end, np.zeros(3))


def test_vision_lateral_pulls_the_setpoint_to_the_centre_line_despite_a_yaw_error():
    """A 2 deg yaw error tilts every step (eq. 4.2); the corridor pose's centre line cancels it."""
    err = Rotation.from_euler("z", np.radians(2.0)).as_matrix()
    drift, centred = CorridorPlanner(params()), CorridorPlanner(params(lateral="vision", holds=0))  # no start wait
    for k in range(10):
        p = np.array([float(k), 0.3, 1.5])  # the vehicle is 0.3 m left of the centre line y = 0
        a = drift.advance_setpoint(p, np.eye(3), R_BASE_CAM, perfect_vision(np.eye(3)) @ err, 30.0, fix(0.3))
        b = centred.advance_setpoint(p, np.eye(3), R_BASE_CAM, perfect_vision(np.eye(3)) @ err, 30.0, fix(0.3))
    assert a.position[1] == pytest.approx(0.3 + 10 * np.sin(np.radians(2.0)), abs=1e-9)
    # On the centre line as the tilted vision axis sees it, one step ahead of the vehicle: it does not grow.
    s, c = np.sin(np.radians(2.0)), np.cos(np.radians(2.0))
    assert b.position[1] == pytest.approx(((b.position[0] - 9.0) * s + 0.3 * c - 0.3) / c, abs=1e-9)
    assert abs(b.position[1]) < 0.04
    assert centred.counters.corridor_fixes == 10


def test_frames_without_a_corridor_pose_dead_reckon_from_the_last_one():
    planner = CorridorPlanner(params(lateral="vision", trigger="vision"))
    R = np.eye(3)
    planner.advance_setpoint(np.array([30.0, 0.1, 1.5]), R, R_BASE_CAM, perfect_vision(R), np.inf, fix(0.1, 7.0))
    # No corridor pose (and a fix along another axis, as in mid-turn): centre line and end wall stay.
    planner.advance_setpoint(np.array([31.0, 0.2, 1.5]), R, R_BASE_CAM, perfect_vision(R), np.inf, None)
    sp = planner.advance_setpoint(np.array([32.0, 0.2, 1.5]), R, R_BASE_CAM, None, np.inf,
                                  fix(0.5, 1.0, along=(0.0, 1.0, 0.0)))
    assert planner.counters.corridor_dead_reckoned == 2 and planner.counters.corridor_fixes == 1
    assert sp.position[1] == pytest.approx(0.0, abs=1e-9)
    assert planner.end_wall[0] == pytest.approx(37.0) and planner.phase is Phase.FIRST_CORRIDOR


@pytest.mark.parametrize("turn, sign", [("left", 1.0), ("right", -1.0)])
def test_vision_trigger_takes_the_turn_and_stops_from_the_end_wall_distance(turn, sign):
    planner = CorridorPlanner(params(turn, lateral="vision", trigger="vision", holds=0))
    R = np.eye(3)
    for x in (35.0, 36.0):  # two sightings of the end wall at x = 40 that agree
        planner.advance_setpoint(np.array([x, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 0.1, fix(0.0, 40.0 - x))
    assert planner.phase is Phase.FIRST_CORRIDOR  # the range (0.1 m) is not used
    sp = planner.advance_setpoint(np.array([37.6, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 9.0)
    assert planner.phase is Phase.LAST_CORRIDOR  # 2.4 m from the end wall by dead reckoning
    np.testing.assert_allclose(sp.position, [38.8, 0.0, 1.5], atol=1e-9)
    R_turned = Rotation.from_euler("z", sign * np.pi / 2).as_matrix()
    new_axis = (0.0, sign, 0.0)
    planner.advance_setpoint(np.array([38.8, sign * 3.0, 1.5]), R_turned, R_BASE_CAM, perfect_vision(R_turned), 0.1,
                             fix(0.05, 7.0, along=new_axis))
    assert planner.phase is Phase.LAST_CORRIDOR and planner.centre_line[0] == pytest.approx(38.8 + sign * 0.05)
    planner.advance_setpoint(np.array([38.8, sign * 4.0, 1.5]), R_turned, R_BASE_CAM, perfect_vision(R_turned), 0.1,
                             fix(0.0, 6.0, along=new_axis))
    sp = planner.advance_setpoint(np.array([38.8, sign * 8.0, 1.5]), R_turned, R_BASE_CAM, perfect_vision(R_turned),
                                  0.1, None)
    assert planner.phase is Phase.COMPLETE  # 2.0 m from the new end wall, under stop_distance_m
    # where it is, on the last pose's centre line (drift_lead 0; a missed pose carries it no further)
    np.testing.assert_allclose(sp.position, [38.8, sign * 8.0, 1.5], atol=1e-9)


def test_the_held_turn_point_follows_the_first_corridors_pose_while_the_vehicle_yaws():
    """During the yaw at the turn, a corridor pose still along the first corridor re-places the
    held point (its centre line, turn_offset_m before its end wall) in the drifting odometry frame;
    past 45 deg the new corridor's pose places its centre line."""
    planner = CorridorPlanner(params("left", lateral="vision", trigger="vision"))
    R = np.eye(3)
    planner.advance_setpoint(np.array([36.6, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 9.0, fix(0.0, 3.4))
    planner.advance_setpoint(np.array([37.6, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 9.0, fix(0.0, 2.4))
    assert planner.phase is Phase.LAST_CORRIDOR and not planner.aligned
    R20 = Rotation.from_euler("z", np.radians(20.0)).as_matrix()
    sp = planner.advance_setpoint(np.array([38.9, 0.15, 1.5]), R20, R_BASE_CAM, perfect_vision(R20), 9.0,
                                  fix(0.05, 1.3))
    np.testing.assert_allclose(sp.position, [39.0, 0.10, 1.5], atol=1e-9)
    np.testing.assert_allclose(planner.centre_line, sp.position, atol=1e-9)
    R60 = Rotation.from_euler("z", np.radians(60.0)).as_matrix()
    sp = planner.advance_setpoint(np.array([39.05, 0.12, 1.5]), R60, R_BASE_CAM, perfect_vision(R60), 9.0,
                                  fix(0.0, 14.8, along=(0.0, 1.0, 0.0)))
    np.testing.assert_allclose(sp.position, [39.05, 0.10, 1.5], atol=1e-9)
    assert planner.counters.corridor_fixes == 4 and not planner.aligned
    assert planner.end_wall is None  # an end wall seen in mid-turn is not believed
    R_new = Rotation.from_euler("z", np.pi / 2).as_matrix()
    planner.advance_setpoint(np.array([39.05, 0.12, 1.5]), R_new, R_BASE_CAM, perfect_vision(R_new), 9.0,
                             fix(0.0, 29.0, along=(0.0, 1.0, 0.0)))
    assert planner.aligned and planner.end_wall[1] == pytest.approx(29.12)


def test_the_centre_line_is_carried_along_the_drift_of_the_last_two_poses():
    """The odometry drifts 4 cm per update to the right: the vision's centre line moves 4 cm left
    per update in the odometry frame. Once two poses measured it, the setpoint leads it by half an
    update (drift_lead 0.5); missed poses carry it no further."""
    planner = CorridorPlanner(params(lateral="vision", drift_lead=0.5))
    R = np.eye(3)
    for k in range(3):
        sp = planner.advance_setpoint(np.array([float(k), 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 30.0,
                                      fix(-0.04 * k))
    assert planner.centre_drift == pytest.approx(0.04)
    assert sp.position[1] == pytest.approx(0.08 + 0.5 * 0.04, abs=1e-9)
    for x in (3.0, 3.5):
        sp = planner.advance_setpoint(np.array([x, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 30.0, None)
        assert sp.position[1] == pytest.approx(0.08 + 0.5 * 0.04, abs=1e-9)
    sp = planner.advance_setpoint(np.array([4.0, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 30.0, fix(-0.2))
    assert planner.centre_drift == pytest.approx(0.04) and sp.position[1] == pytest.approx(0.22, abs=1e-9)


def test_the_navigations_centre_line_is_not_carried_along_a_drift():
    """The same poses from the fused navigation's map (from_map): the map moved, the
    odometry with it; the setpoint goes on the latest centre line itself."""
    planner = CorridorPlanner(dataclasses.replace(params(lateral="vision", drift_lead=0.5), from_map=True))
    R = np.eye(3)
    for k in range(3):
        sp = planner.advance_setpoint(np.array([float(k), 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 30.0,
                                      fix(-0.04 * k))
    assert planner.centre_drift == 0.0 and sp.position[1] == pytest.approx(0.08, abs=1e-9)
    sp = planner.advance_setpoint(np.array([3.0, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 30.0, None)
    assert sp.position[1] == pytest.approx(0.08, abs=1e-9)


def test_an_end_wall_the_navigations_map_dropped_takes_no_turn():
    """An end wall 7 m ahead, twice, then poses without one: the vision's poses keep it where they
    put it (unseen in a frame), and the turn is taken 2.4 m before it; the fused navigation's, from
    its map, dropped it, and the vehicle goes on."""
    for from_map, phase in ((False, Phase.LAST_CORRIDOR), (True, Phase.FIRST_CORRIDOR)):
        planner = CorridorPlanner(dataclasses.replace(params(lateral="vision", trigger="vision"), from_map=from_map))
        R = np.eye(3)
        for x, end in ((0.0, 7.0), (1.0, 6.0), (2.0, None), (4.6, None)):
            planner.advance_setpoint(np.array([x, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 30.0, fix(0.0, end))
        assert planner.phase is phase


def test_an_end_wall_seen_once_takes_no_turn():
    """A line across the corridor picked once 7.7 m ahead (furniture) and never again does not take
    the turn when the vehicle reaches it; the end wall, seen once more (with misses between), does."""
    planner = CorridorPlanner(params(lateral="vision", trigger="vision"))
    R = np.eye(3)
    planner.advance_setpoint(np.array([0.0, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), np.inf, fix(0.0, 7.7))
    for k in range(1, 12):
        planner.advance_setpoint(np.array([float(k), 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), np.inf, fix(0.0))
    assert planner.phase is Phase.FIRST_CORRIDOR and planner.end_sightings == 1
    for x, end in ((35.0, None), (36.0, 4.1), (37.0, None), (37.7, None)):
        planner.advance_setpoint(np.array([x, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), np.inf, fix(0.0, end))
    assert planner.phase is Phase.LAST_CORRIDOR


def test_an_end_wall_seen_only_far_ahead_takes_no_turn():
    """A floor tile line picked twice 15 and 13.3 m ahead (a T265 flight) counts no sighting: the
    vehicle flies past it; the end wall, seen twice within end_wall_range_m, takes the turn."""
    planner = CorridorPlanner(params(lateral="vision", trigger="vision"))
    R = np.eye(3)
    for x, end in ((4.7, 15.0), (6.7, 13.3)):
        planner.advance_setpoint(np.array([x, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), np.inf, fix(0.0, end))
    for x in np.arange(7.7, 34.0, 1.0):
        planner.advance_setpoint(np.array([x, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), np.inf, fix(0.0))
    assert planner.phase is Phase.FIRST_CORRIDOR and planner.end_sightings == 0
    for x, end in ((34.0, 6.0), (35.0, 5.0), (37.6, None)):
        planner.advance_setpoint(np.array([x, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), np.inf, fix(0.0, end))
    assert planner.phase is Phase.LAST_CORRIDOR and planner.end_sightings == 0  # a new corridor's count


def test_odometry_heading_ignores_the_vision():
    """heading_source odometry: the advance follows the odometry frame's x, whatever the vision says."""
    planner = CorridorPlanner(params(heading="odometry"))
    err = Rotation.from_euler("z", np.radians(3.0)).as_matrix()
    R_wb = Rotation.from_euler("z", np.radians(1.0)).as_matrix()
    planner.advance_setpoint(np.zeros(3), R_wb, R_BASE_CAM, None, 30.0)
    sp = planner.advance_setpoint(np.zeros(3), R_wb, R_BASE_CAM, perfect_vision(R_wb) @ err, 30.0)
    np.testing.assert_allclose(sp.position, [2.0, 0.0, 1.5], atol=1e-12)
    assert sp.yaw == 0.0 and planner.counters.held_without_vision == 0


def test_a_centre_line_jump_is_an_outlier_until_it_persists():
    planner = CorridorPlanner(params(lateral="vision"))
    R = np.eye(3)
    ys = []
    for k, lateral in enumerate([0.1, 0.1, -3.0, 0.1, -0.9, -0.9, -0.9]):
        sp = planner.advance_setpoint(np.array([float(k), 0.1, 1.5]), R, R_BASE_CAM, perfect_vision(R), 30.0,
                                      fix(lateral))
        ys.append(sp.position[1])
    # -3.0 once: ignored; -0.9 (centre line 1.0) three times in a row: believed on the third.
    np.testing.assert_allclose(ys, [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0], atol=1e-9)
    assert planner.counters.corridor_outliers == 3


def test_centre_line_holds_far_from_the_odometry_origin_under_vision_yaw_noise():
    """60 m out, the vision's yaw wanders by 0.2 deg between frames: the centre line is kept as a
    point near the vehicle, so the lateral setpoint moves by millimetres, not 60 m x 0.0035 rad."""
    planner = CorridorPlanner(params(lateral="vision"))
    ys = []
    for k, yaw_deg in enumerate([0.8, 0.6, 1.0, 0.7, 0.9]):
        err = Rotation.from_euler("z", np.radians(yaw_deg)).as_matrix()
        p = np.array([60.0 + k, 0.2, 1.5])  # the vehicle 0.2 m left of the centre line y = 0
        sp = planner.advance_setpoint(p, np.eye(3), R_BASE_CAM, perfect_vision(np.eye(3)) @ err, 30.0, fix(0.2))
        ys.append(sp.position[1] - np.tan(np.radians(yaw_deg)) * (sp.position[0] - p[0]))
    np.testing.assert_allclose(ys, 0.0, atol=0.01)


def turned_planner() -> tuple[CorridorPlanner, np.ndarray]:
    """A planner past the left turn at x = 38.8 (end wall at x = 40 seen twice), facing the new corridor."""
    planner = CorridorPlanner(params("left", lateral="vision", trigger="vision"))
    R = np.eye(3)
    for x in (35.0, 36.0, 37.6):
        planner.advance_setpoint(np.array([x, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 9.0, fix(0.0, 40.0 - x))
    assert planner.phase is Phase.LAST_CORRIDOR
    return planner, Rotation.from_euler("z", np.pi / 2).as_matrix()


def test_after_the_turn_the_advance_waits_until_the_vehicle_is_on_the_new_centre_line():
    """The new corridor's pose puts the vehicle 0.1 m off its centre line: the setpoint moves onto
    the line and holds there; once the vehicle is within centre_first_m (0.02 m) it advances."""
    planner, R = turned_planner()
    along = (0.0, 1.0, 0.0)
    sp = planner.advance_setpoint(np.array([38.7, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 9.0,
                                  fix(0.1, 29.0, along=along))  # left of +y is -x: the line is at x = 38.8
    np.testing.assert_allclose(sp.position[:2], [38.8, 0.0], atol=1e-9)
    assert planner.counters.holds_centring == 1
    sp = planner.advance_setpoint(np.array([38.79, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 9.0,
                                  fix(0.01, 29.0, along=along))
    np.testing.assert_allclose(sp.position[:2], [38.8, 1.0], atol=1e-9)
    assert planner.counters.holds_centring == 1


def test_the_wait_after_the_turn_ends_after_centre_first_holds_updates():
    """A vehicle that never comes near the centre line (or a centre line never seen) holds three
    updates, then advances."""
    planner, R = turned_planner()
    ys = []
    for _ in range(5):
        sp = planner.advance_setpoint(np.array([38.6, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 9.0,
                                      fix(0.2, 29.0, along=(0.0, 1.0, 0.0)))
        ys.append(sp.position[1])
    assert ys == pytest.approx([0.0, 0.0, 0.0, 1.0, 2.0])
    assert planner.counters.holds_centring == 3


def test_the_wait_after_the_turn_counts_its_updates_from_the_first_centre_line():
    """The new corridor's centre line comes only with the third update after the vehicle faces it
    (0.2 m off): the wait holds three updates from that one, then advances."""
    planner, R = turned_planner()
    ys = []
    for lateral in (None, None, 0.2, 0.2, 0.2, 0.2, 0.2):
        sp = planner.advance_setpoint(np.array([38.6, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 9.0,
                                      fix(lateral, 29.0, along=(0.0, 1.0, 0.0)))
        ys.append(sp.position[1])
    assert ys == pytest.approx([0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 2.0])
    assert planner.counters.holds_centring == 5


def test_the_start_waits_for_the_first_centre_line():
    """The first two frames carry no centre line: the vehicle holds; the third places it 1 cm away: it advances."""
    planner = CorridorPlanner(params(lateral="vision", trigger="vision"))
    R = np.eye(3)
    xs = [planner.advance_setpoint(np.array([1.0, 0.0, 1.5]), R, R_BASE_CAM, perfect_vision(R), 9.0, fix(lateral)
                                   ).position[0] for lateral in (None, None, 0.01, 0.01)]
    assert xs == pytest.approx([1.0, 1.0, 2.0, 3.0])
    assert planner.counters.holds_centring == 2
