"""Safety core: the wall clamp, the end-wall and rejected-frame holds, the vision-loss failsafe."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from setpoint_planner.planner import CorridorFix, CorridorPlanner, Phase, PlannerParams
from setpoint_planner.safety import FLOOR_Z, SafePlanner, SafetyParams, VisionFailsafe

R_BASE_CAM = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
LEVEL = np.eye(3)
VISION = (LEVEL @ R_BASE_CAM).T  # the true R_cam_world of a level vehicle facing +x
MARGIN, TURN_M = 0.8, 2.5


def safe(lateral="vision", trigger="vision", heading="vision", max_fallbacks=2) -> SafePlanner:
    planner = CorridorPlanner(PlannerParams(
        step_m=1.0, altitude_m=1.5, turn_distance_m=TURN_M, stop_distance_m=TURN_M, turn="left", turn_offset_m=1.2,
        turn_yaw_within_m=0.15,
        align_deg=15.0, heading_source=heading, lateral_source=lateral, turn_trigger=trigger, centre_jump_m=0.5,
        drift_lead=0.0, end_wall_range_m=8.0, centre_first_m=0.02, centre_first_holds=3))
    return SafePlanner(planner, SafetyParams(wall_margin_m=MARGIN, vision_timeout_s=5.0, landing_rate_mps=0.3,
                                             max_fallbacks=max_fallbacks))


def fix(lateral=0.0, end=None, width=None, along=(1.0, 0.0, 0.0)) -> CorridorFix:
    return CorridorFix(np.array(along), lateral, end, np.zeros(3), width)


def step(sp: SafePlanner, t: float, position, accepted=True, corridor=None):
    return sp.advance_setpoint(t, np.array(position, dtype=float), LEVEL, R_BASE_CAM, VISION if accepted else None,
                               np.inf, corridor)


def test_an_end_wall_seen_once_bounds_the_setpoint_at_the_margin():
    """The wall seen once, 6 m ahead (no turn decision); the vehicle is left behind at x = 1 (it does not
    follow): the setpoint advances 1 m a step up to wall_margin_m before the wall (x = 7 - 0.8), no further."""
    sp = safe()
    xs, events = [], []
    for k in range(10):
        xs.append(step(sp, float(k), [1.0, 0.0, 1.5], corridor=fix(end=6.0) if k == 0 else fix()).position[0])
        events.append(sp.events)
    np.testing.assert_allclose(xs, [2.0, 3.0, 4.0, 5.0, 6.0, 6.2, 6.2, 6.2, 6.2, 6.2], atol=1e-9)
    assert sp.planner.end_sightings == 1 and sp.planner.phase is Phase.FIRST_CORRIDOR
    assert sp.counters.setpoints_clamped == 5 and sp.counters.holds_end_wall == 0  # every advance undone
    assert events[5] == ["setpoint clamped by 0.80 m to wall_margin_m 0.8 m inside the walls seen"]
    assert events[6:] == [[]] * 4  # logged once, as the clamp begins


def test_an_end_wall_seen_once_holds_the_advance_within_the_turn_distance():
    """The vehicle follows its setpoint 0.4 m behind (the lag at 1 m/s), at every update: the setpoint never
    comes within wall_margin_m of the wall, and stops once the wall is under turn_distance_m ahead."""
    sp = safe()
    end_wall = 8.0
    position = np.array([1.0, 0.0, 1.5])
    setpoints, distances = [], []
    for k in range(15):
        seen = fix(end=end_wall - position[0]) if k == 0 else fix()
        setpoints.append(step(sp, float(k), position, corridor=seen).position.copy())
        distances.append(end_wall - position[0])
        position = np.array([setpoints[-1][0] - 0.4, 0.0, 1.5])
    along = np.array([s[0] for s in setpoints])
    assert np.all(end_wall - along >= MARGIN - 1e-9)
    held = [i for i, d in enumerate(distances) if d < TURN_M]
    assert held and all(along[i] == along[held[0] - 1] for i in held)  # unchanged from the first hold on
    assert along[-1] == pytest.approx(6.0) and sp.counters.holds_end_wall == len(held) == 10
    assert sp.planner.phase is Phase.FIRST_CORRIDOR and sp.holding == "end wall"


def test_a_hold_keeps_the_setpoint_on_the_centre_line_the_vision_measures():
    """In the end-wall hold the advance is undone but not the centring: the odometry drifts, the
    corridor pose puts the centre line 0.1 m to the left, and the held setpoint moves onto it."""
    sp = safe()
    step(sp, 0.0, [5.0, 0.0, 1.5], corridor=fix(end=3.0))
    held = step(sp, 1.0, [5.8, 0.0, 1.5], corridor=fix())
    assert sp.holding == "end wall"
    moved = step(sp, 2.0, [5.8, 0.0, 1.5], corridor=fix(lateral=-0.1))
    assert sp.holding == "end wall" and moved.position[0] == pytest.approx(held.position[0], abs=1e-12)
    assert moved.position[1] == pytest.approx(0.1, abs=1e-12)


def test_the_second_sighting_takes_the_turn_through_the_hold():
    sp = safe()
    step(sp, 0.0, [1.0, 0.0, 1.5], corridor=fix(end=7.0))
    step(sp, 1.0, [5.9, 0.0, 1.5], corridor=fix())  # 2.1 m ahead: held
    assert sp.counters.holds_end_wall == 1
    turned = step(sp, 2.0, [6.0, 0.0, 1.5], corridor=fix(end=2.0))
    assert sp.planner.phase is Phase.LAST_CORRIDOR
    np.testing.assert_allclose(turned.position, [6.8, 0.0, 1.5], atol=1e-9)  # turn_offset_m before the wall


def test_a_setpoint_outside_the_tracked_width_is_clamped_laterally():
    """Centre line y = 0, tracked width 2.0 m: the setpoint stays within 1.0 - 0.8 = 0.2 m of it (lateral
    source odometry: nothing else pulls it in)."""
    sp = safe(lateral="odometry")
    first = step(sp, 0.0, [1.0, 0.7, 1.5], corridor=fix(lateral=0.7, width=2.0))
    np.testing.assert_allclose(first.position, [2.0, 0.2, 1.5], atol=1e-9)
    second = step(sp, 1.0, [2.0, -0.9, 1.5], corridor=fix(lateral=-0.9, width=2.0))
    np.testing.assert_allclose(second.position, [3.0, 0.2, 1.5], atol=1e-9)  # within the band: untouched
    assert sp.counters.setpoints_clamped == 1 and sp.width_m == 2.0
    narrow = safe(lateral="odometry")
    assert step(narrow, 0.0, [1.0, 0.3, 1.5], corridor=fix(lateral=0.3, width=1.4)).position[1] == pytest.approx(0.0)


def test_rejected_frames_advance_max_fallbacks_times_then_hold():
    sp = safe(max_fallbacks=2)
    xs = [step(sp, 0.0, [1.0, 0.0, 1.5], corridor=fix()).position[0]]
    xs += [step(sp, float(k), [1.0, 0.0, 1.5], accepted=False).position[0] for k in range(1, 5)]
    np.testing.assert_allclose(xs, [2.0, 3.0, 4.0, 4.0, 4.0])
    assert sp.planner.counters.fallbacks == 4 and sp.counters.holds_rejected == 2
    assert step(sp, 5.0, [3.5, 0.0, 1.5], corridor=fix()).position[0] == pytest.approx(5.0)  # accepted: advances
    assert sp.rejected_in_row == 0 and sp.holding is None


def test_no_accepted_frame_ever_holds_then_lands_at_the_rate_to_the_floor():
    sp = safe()
    out = [step(sp, float(k), [1.0, 0.1, 1.5], accepted=False) for k in range(13)]
    for k in range(5):  # the planner's own hold before any accepted frame
        np.testing.assert_allclose(out[k].position, [1.0, 0.1, 1.5])
    assert sp.phase is Phase.LANDING and sp.failsafe.landing_s == 5.0
    z = [s.position[2] for s in out[5:]]
    np.testing.assert_allclose(z, [1.5, 1.2, 0.9, 0.6, 0.3, FLOOR_Z, FLOOR_Z, FLOOR_Z], atol=1e-9)
    assert all(np.allclose(s.position[:2], [1.0, 0.1]) for s in out[5:])
    assert step(sp, 13.0, [1.0, 0.1, 0.1]).position[2] == FLOOR_Z  # an accepted frame now changes nothing
    assert sp.phase is Phase.LANDING


def test_the_timeout_runs_from_the_last_accepted_frame_and_the_landing_holds_where_the_vehicle_is():
    sp = safe()
    for k in range(4):
        step(sp, float(k), [1.0 + k, 0.0, 1.5], corridor=fix())
    for k in range(4, 8):
        step(sp, float(k), [4.5, 0.0, 1.5], accepted=False)
    assert sp.phase is Phase.FIRST_CORRIDOR  # 4 s since the last accepted frame (t = 3)
    yawed = Rotation.from_euler("z", 0.1).as_matrix()
    landing = sp.advance_setpoint(8.0, np.array([4.6, 0.05, 1.45]), yawed, R_BASE_CAM, None, np.inf, None)
    assert sp.phase is Phase.LANDING and sp.failsafe.landing_s == 8.0
    np.testing.assert_allclose(landing.position, [4.6, 0.05, 1.45])
    assert landing.yaw == pytest.approx(0.1)
    assert sp.events and sp.events[0].startswith("vision lost: no accepted frame for 5.0 s")


def test_a_flight_without_the_vision_never_lands():
    sp = safe(lateral="odometry", trigger="range", heading="odometry")
    for k in range(20):
        step(sp, float(k), [1.0, 0.0, 1.5], accepted=False)
    assert sp.phase is Phase.FIRST_CORRIDOR and sp.failsafe.landing_s is None


def test_the_failsafe_state_machine():
    fs = VisionFailsafe(timeout_s=5.0, rate_mps=0.3)
    assert not fs.due(2.0) and fs.start_s == 2.0
    fs.accept(3.0)
    assert not fs.due(7.9) and fs.due(8.0) and fs.elapsed(8.0) == 5.0
    fs.begin(8.0, np.array([1.0, 2.0, 1.5]), 0.5)
    fs.accept(9.0)  # too late: the landing is for good
    assert fs.due(9.0) and fs.last_accepted_s == 3.0
    assert fs.setpoint(10.0).position[2] == pytest.approx(0.9) and fs.setpoint(20.0).position[2] == FLOOR_Z
    with pytest.raises(ValueError):
        SafetyParams(wall_margin_m=0.8, vision_timeout_s=0.0, landing_rate_mps=0.3, max_fallbacks=2)
