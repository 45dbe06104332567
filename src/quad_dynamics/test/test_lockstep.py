"""The lockstep schedule without ROS: start-up gate, hold at t_k, accepted vs rejected setpoints,
the timeout, free running, and the stop after mission complete, on a fake wall clock."""
import pytest

from quad_dynamics.lockstep import (
    STOP_LANDED,
    STOP_MAX_SIM_TIME,
    STOP_MISSION_COMPLETE,
    Event,
    Lockstep,
    Phase,
    Schedule,
    VisionArrivals,
)

V = 1_000_000_000  # vision period, ns
ODOM = 10_000_000


class FakeClock:
    def __init__(self):
        self.t = 100.0

    def __call__(self) -> float:
        return self.t


def schedule(**kw) -> Schedule:
    values = dict(vision_ns=V, lockstep=True, timeout_s=5.0, startup_timeout_s=30.0, startup_settle_s=1.0,
                  real_time_factor=1.0, max_sim_ns=0)
    values.update(kw)
    return Schedule(**values)


def started(**kw) -> tuple[Lockstep, FakeClock]:
    clock = FakeClock()
    ls = Lockstep(schedule(**kw), clock)
    assert ls.try_start(True) is False  # the publisher is seen: the settle time begins
    clock.t += 1.0
    assert ls.try_start(True)
    return ls, clock


def fly_to(ls: Lockstep, t_from: int, t_to: int) -> list[Event]:
    events = []
    for t in range(t_from + ODOM, t_to + 1, ODOM):
        assert ls.may_step(t - ODOM)
        events.append(ls.reached(t))
    return events


def test_start_waits_for_a_publisher_then_the_settle_time():
    clock = FakeClock()
    ls = Lockstep(schedule(), clock)
    clock.t += 10.0
    assert not ls.try_start(False)
    assert not ls.try_start(True)
    clock.t += 0.99
    assert not ls.try_start(True)
    clock.t += 0.02
    assert ls.try_start(True) and ls.phase is Phase.STEPPING and not ls.startup_timed_out


def test_start_goes_ahead_after_the_startup_timeout_without_a_publisher():
    clock = FakeClock()
    ls = Lockstep(schedule(), clock)
    clock.t += 29.0
    assert not ls.try_start(False)
    clock.t += 1.5
    assert ls.try_start(False) and ls.startup_timed_out


def test_holds_at_every_vision_instant_and_only_an_accepted_setpoint_for_t_k_releases():
    ls, clock = started()
    assert ls.reached(0) is Event.VISION_INSTANT and ls.phase is Phase.HOLDING and ls.hold_ns == 0
    assert not ls.may_step(0)
    assert not ls.on_setpoint(0, accepted=False)  # rejected: counted, still holding
    assert not ls.on_setpoint(V, accepted=True)  # another instant's answer: not this hold
    assert ls.phase is Phase.HOLDING
    assert ls.on_setpoint(0, accepted=True) and ls.phase is Phase.STEPPING
    events = fly_to(ls, 0, V)
    assert events.count(Event.NONE) == 99 and events[-1] is Event.VISION_INSTANT and ls.hold_ns == V
    assert ls.counters == {"lockstep_waits": 2, "lockstep_timeouts": 0, "setpoints_accepted": 2,
                           "setpoints_rejected": 1}


@pytest.mark.parametrize("setpoint_first", [True, False])
def test_a_hold_that_expects_the_vision_ends_once_the_setpoint_and_the_vision_are_both_in(setpoint_first):
    ls, clock = started()
    ls.reached(0)
    ls.expect_vision()
    first, second = ((lambda: ls.on_setpoint(0, True)), (lambda: ls.on_vision(0)))[::1 if setpoint_first else -1]
    assert not ls.on_vision(V)  # another instant's vision
    assert not first() and ls.phase is Phase.HOLDING
    assert second() and ls.phase is Phase.STEPPING
    fly_to(ls, 0, V)
    assert ls.phase is Phase.HOLDING and ls.on_setpoint(V, True)  # this hold expects no vision


def test_the_timeout_ends_a_hold_still_waiting_for_the_vision():
    ls, clock = started(timeout_s=5.0)
    ls.reached(0)
    ls.expect_vision()
    assert not ls.on_setpoint(0, True)
    clock.t += 5.0
    assert ls.check_timeout() and ls.phase is Phase.STEPPING


def test_vision_arrivals_complete_an_instant_with_its_status_and_for_an_accepted_frame_both_measurements():
    a = VisionArrivals()
    assert not a.add(0, "attitude") and not a.add(0, "accepted")
    assert a.add(0, "corridor")
    assert a.add(V, "rejected")
    assert a.add(2 * V, "render_failed")
    assert not a.add(3 * V, "corridor") and not a.add(3 * V, "attitude") and a.add(3 * V, "accepted")


def test_timeout_releases_after_timeout_s_of_wall_time_and_is_counted():
    ls, clock = started(timeout_s=5.0)
    ls.reached(0)
    clock.t += 4.9
    assert not ls.check_timeout()
    clock.t += 0.1
    assert ls.check_timeout() and ls.phase is Phase.STEPPING
    assert ls.counters["lockstep_timeouts"] == 1
    assert not ls.check_timeout()  # not holding any more


def test_free_running_is_paced_by_the_real_time_factor():
    ls, clock = started(lockstep=False, real_time_factor=2.0)
    assert ls.reached(0) is Event.VISION_INSTANT and ls.phase is Phase.STEPPING
    clock.t += 0.5  # 1 s of sim time allowed
    assert ls.may_step(999_000_000) and not ls.may_step(V)


@pytest.mark.parametrize("arrives_while", ["stepping", "holding"])
def test_mission_complete_at_t_k_stops_at_t_k_plus_1(arrives_while):
    ls, clock = started()
    ls.reached(0)
    for k in range(3):
        assert ls.on_setpoint(k * V, True)
        fly_to(ls, k * V, (k + 1) * V)
    ls.on_setpoint(3 * V, True)  # the planner answers t_3, then reports mission complete at t_3
    if arrives_while == "stepping":
        assert not ls.on_mission_complete(3 * V)
        events = fly_to(ls, 3 * V, 4 * V)
        assert events[-1] is Event.STOP
    else:
        events = fly_to(ls, 3 * V, 4 * V)
        assert events[-1] is Event.VISION_INSTANT and ls.hold_ns == 4 * V
        assert ls.on_mission_complete(3 * V)
    assert ls.phase is Phase.STOPPED and ls.stopped_at_ns == 4 * V and ls.stop_reason == STOP_MISSION_COMPLETE
    assert not ls.may_step(4 * V) and not ls.on_setpoint(4 * V, True)
    assert not ls.on_mission_complete(4 * V)  # repeated reports change nothing


def test_max_sim_time_stops():
    ls, clock = started(lockstep=False, max_sim_ns=50_000_000)
    ls.reached(0)
    clock.t += 10.0
    assert fly_to(ls, 0, 50_000_000)[-1] is Event.STOP
    assert ls.stop_reason == STOP_MAX_SIM_TIME and ls.stopped_at_ns == 50_000_000


def test_a_landing_stops_for_good():
    ls, clock = started()
    ls.reached(0)
    assert ls.on_setpoint(0, True)
    fly_to(ls, 0, 50 * ODOM)
    ls.landed(50 * ODOM)
    assert ls.phase is Phase.STOPPED and ls.stop_reason == STOP_LANDED and ls.stopped_at_ns == 50 * ODOM
    assert not ls.may_step(50 * ODOM) and not ls.on_setpoint(V, True)
