"""Closed loop: hover, yaw, translation, noise determinism, crash checks, step-response targets."""
import json
import math
from dataclasses import replace

import numpy as np
import pytest

from quad_dynamics.model import ROTOR_SIGNS
from quad_dynamics.params import load_gains, load_profile, load_vehicle
from quad_dynamics.sim import QuadrotorSim
from quad_dynamics.state import PITCH, POSITION, ROLL, VZ, YAW, X, Z
from quad_dynamics.step_response import SEED_TABLE, main, simulate_step, step_metrics

V = load_vehicle()
IDEAL = load_profile("ideal")
START = (1.0, 0.0, 1.5, 0.0)


def make(gains="improved", start=START, **kwargs) -> QuadrotorSim:
    return QuadrotorSim(V, load_gains(gains), start=start, dt_s=0.001, **kwargs)


@pytest.mark.parametrize("gains", ["original", "improved"])
def test_hover_holds_within_1mm_for_10s(gains):
    sim = make(gains)
    worst = 0.0
    for _ in range(100):
        sim.step(100)
        worst = max(worst, math.dist(sim.state[POSITION], (1.0, 0.0, 1.5)))
    assert sim.t_ns == 10_000_000_000
    assert worst < 1e-3
    assert all(abs(abs(w) - V.omega0) < 0.005 * V.omega0 for w in sim.omega)
    assert [math.copysign(1.0, w) for w in sim.omega] == list(ROTOR_SIGNS)


def test_pure_yaw_turns_without_translating():
    sim = make()
    sim.set_setpoint(1.0, 0.0, 1.5, 1.0)
    drift = 0.0
    for _ in range(80):
        sim.step(100)
        drift = max(drift, math.dist(sim.state[POSITION], (1.0, 0.0, 1.5)))
    assert sim.state[YAW] == pytest.approx(1.0, abs=0.01)  # positive yaw: turned left (CCW from above)
    assert drift < 1e-3
    assert max(abs(sim.state[PITCH]), abs(sim.state[ROLL])) < 1e-4


def test_x_setpoint_moves_along_plus_x_and_y_along_plus_y():
    for target, axis in (((2.0, 0.0, 1.5, 0.0), 0), ((1.0, 1.0, 1.5, 0.0), 1)):
        sim = make()
        sim.set_setpoint(*target)
        sim.step(5000)
        assert sim.state[axis] == pytest.approx(target[axis], abs=0.01)
        assert abs(sim.state[1 - axis] - (1.0, 0.0)[1 - axis]) < 1e-3


def test_yawed_vehicle_still_tracks_world_setpoints():
    sim = make(start=(1.0, 0.0, 1.5, math.pi / 2))
    sim.set_setpoint(2.0, -0.5, 1.5, math.pi / 2)
    sim.step(6000)
    np.testing.assert_allclose(sim.state[POSITION], [2.0, -0.5, 1.5], atol=0.01)


def test_same_seed_gives_identical_trajectory_and_another_seed_does_not():
    def run(seed):
        sim = make(profile=IDEAL, seed=seed)
        sim.set_setpoint(3.0, 0.2, 1.7, 0.3)
        out = []
        for _ in range(20):
            sim.step(100)
            out.append(list(sim.state) + list(sim.measured))
        return out

    a, b, c = run(5), run(5), run(6)
    assert a == b
    assert a != c
    # the noise is there, and on the scale configured
    sim = make(profile=IDEAL, seed=1)
    err = []
    for _ in range(500):
        sim.step(1)
        err.append(sim.measured[X] - sim.state[X])
    assert 0.004 < np.std(err) < 0.006


def test_noisy_hover_stays_close():
    sim = make(profile=IDEAL, seed=2)
    worst = 0.0
    for _ in range(50):
        sim.step(100)
        worst = max(worst, math.dist(sim.state[POSITION], (1.0, 0.0, 1.5)))
    assert worst < 0.03


def test_motor_lag_keeps_hover():
    sim = QuadrotorSim(replace(V, motor_time_constant=0.02), load_gains("improved"), start=START, dt_s=0.001)
    sim.set_setpoint(1.5, 0.0, 1.5, 0.0)
    sim.step(5000)
    assert sim.state[X] == pytest.approx(1.5, abs=0.01)


def test_crash_on_floor_contact():
    sim = make()
    sim.set_setpoint(1.0, 0.0, -5.0, 0.0)  # drive it into the floor
    reason = None
    while reason is None and sim.t_ns < 10_000_000_000:
        sim.step(10)
        reason = sim.crash_reason(floor_height=0.1, ceiling_height=3.0)
    assert reason == "floor contact"
    assert sim.state[Z] <= 0.1
    assert "floor contact at t=" in sim.crash(reason).describe()


def test_a_slow_commanded_descent_touches_down_gently():
    """The planner's failsafe landing: the setpoint lowered 0.3 m per vision second to the floor. The
    vehicle reaches the floor contact height (0.1 m) at 0.16 m/s, level: a touchdown (the node checks it
    before the crash rules, for which the same state is a floor contact)."""
    sim = make(profile=IDEAL)
    touched = False
    for k in range(20):
        sim.set_setpoint(1.0, 0.0, max(0.0, 1.5 - 0.3 * k), 0.0)
        for _ in range(100):
            sim.step(10)
            if sim.state[Z] <= 0.1:
                touched = True
                break
        if touched:
            break
    assert touched and 6.0 < sim.t_ns * 1e-9 < 7.0
    assert -0.25 < sim.state[VZ] < -0.1
    assert sim.touchdown(0.1, max_speed=0.5, max_tilt=math.radians(10.0))
    assert not sim.touchdown(0.1, max_speed=0.1, max_tilt=math.radians(10.0))  # too fast for that limit
    assert sim.crash_reason(0.1) == "floor contact"
    sim.set_setpoint(1.0, 0.0, 1.5, 0.0)
    assert not sim.touchdown(0.1, max_speed=0.5, max_tilt=math.radians(10.0))  # not commanded: a crash
    sim.stop_rotors()
    assert sim.omega == (0.0, 0.0, 0.0, 0.0)


def test_resting_on_the_floor_at_the_start_is_no_touchdown():
    sim = make(start=(1.0, 0.0, 0.05, 0.0))  # its setpoint is the start pose: on the floor, but no descent
    assert not sim.touchdown(0.1, max_speed=0.5, max_tilt=math.radians(10.0))
    assert sim.crash_reason(0.1) == "floor contact"


def test_crash_on_tilt_and_nan():
    sim = make()
    sim.state[ROLL] = 1.7
    assert sim.crash_reason(0.1) == "attitude beyond 90 deg"
    sim.state[ROLL] = float("nan")
    assert sim.crash_reason(0.1) == "non-finite state"


def test_improved_gains_meet_the_step_response_targets():
    gains = load_gains("improved")
    for axis in ("x", "y", "z", "yaw"):
        t, y, peak = simulate_step(V, gains, axis, duration_s=8.0)
        m = step_metrics(t, y)
        assert m["overshoot_pct"] <= 1.0, axis
        assert m["rise_time_s"] < SEED_TABLE["improved"][axis][1], axis
        assert peak < V.omega_max, axis


def test_original_gains_reproduce_the_seed_z_overshoot():
    t, y, _ = simulate_step(V, load_gains("original"), "z", duration_s=8.0)
    assert step_metrics(t, y)["overshoot_pct"] == pytest.approx(18.36, abs=0.5)


def test_step_metrics_on_a_known_curve():
    t = np.linspace(0, 10, 10001)
    y = 1 - np.exp(-t)
    m = step_metrics(t, y)
    assert m["overshoot_pct"] == 0.0
    assert m["rise_time_s"] == pytest.approx(math.log(9), abs=2e-3)
    assert m["settling_time_s"] == pytest.approx(math.log(50), abs=2e-3)


def test_step_response_cli_writes_json_and_plot(tmp_path, capsys):
    out, png = tmp_path / "sr.json", tmp_path / "sr.png"
    assert main(["--json", str(out), "--plot", str(png), "--duration", "4"]) == 0
    data = json.loads(out.read_text())
    assert set(data) == {"original", "improved"}
    for name in data:
        assert set(data[name]) == {"x", "y", "z", "yaw"}
        for m in data[name].values():
            assert set(m) == {"overshoot_pct", "rise_time_s", "settling_time_s", "peak_rotor_speed"}
    assert data["original"]["z"]["overshoot_pct"] == pytest.approx(18.37, abs=0.1)
    assert png.stat().st_size > 10_000
    assert "| z | original | 18.37 (18.36)" in capsys.readouterr().out
