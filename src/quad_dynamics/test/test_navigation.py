"""The navigation estimate without ROS: Mahony's filter at rest, yaw drift from the gyro bias,
seeded reproducibility, and variances that grow as documented and match the errors they describe."""
import math
from dataclasses import replace

import numpy as np
import pytest

from quad_dynamics.imu import Sensors
from quad_dynamics.navigation import InertialNavigation, settled_at_rest, tilt_gain
from quad_dynamics.params import load_filter, load_gains, load_profile, load_vehicle
from quad_dynamics.sim import QuadrotorSim
from quad_dynamics.state import N_STATE, PITCH, ROLL, YAW, X, Y

V = load_vehicle()
MEMS = load_profile("mems")
DEGRADED = load_profile("degraded")
GAINS = load_filter()
DT = 0.001
REST = [1.0, 0.0, 1.5, 0.3] + [0.0] * (N_STATE - 4)  # hovering, level, yaw 0.3 rad


def at_rest(spec, seed: int, start=None) -> InertialNavigation:
    """A filter fed by a vehicle hovering still (the accelerometer reads g up, the gyro zero
    rates), started settled (as dynamics_node does) unless ``start`` says otherwise."""
    sensors = Sensors(spec, DT, np.random.default_rng(seed))
    start = start or settled_at_rest(REST, sensors, GAINS, V.g)
    return InertialNavigation(sensors, GAINS, lambda s, omega: (0.0, 0.0, V.g), V.g, DT, start)


def run(nav: InertialNavigation, seconds: float) -> list[float]:
    for _ in range(round(seconds / DT)):
        est = nav.estimate(REST, None)
    return est


def test_roll_and_pitch_converge_to_the_gravity_direction_from_a_wrong_start():
    wrong = list(REST)
    wrong[PITCH], wrong[ROLL] = 0.1, -0.1
    nav = at_rest(MEMS, seed=3, start=wrong)
    settled = settled_at_rest(REST, nav.sensors, GAINS, V.g)
    rate = tilt_gain(GAINS, V.g)
    assert rate == pytest.approx(1.03, abs=0.01)  # kp 0.05 + kv g / L = 0.98 of velocity aiding, 1/s
    early = run(nav, 1.0)
    assert 0.02 < early[PITCH] - settled[PITCH] < 0.08 and -0.08 < early[ROLL] - settled[ROLL] < -0.02
    est = run(nav, 29.0)
    # there: the accelerometer bias reads as a tilt, the x/y gyro bias holds it off by b / k
    sigma = math.sqrt(nav.tilt_variance())
    assert sigma < 0.005
    assert abs(est[PITCH] - settled[PITCH]) < 2 * sigma and abs(est[ROLL] - settled[ROLL]) < 2 * sigma


def test_yaw_drifts_at_the_rate_of_the_z_gyro_bias():
    spec = replace(MEMS, gyro_turn_on_bias=1e-3)  # 3.4 deg/min, so that the drift dominates the noise
    nav = at_rest(spec, seed=1)
    bias_integral = 0.0
    for _ in range(60_000):
        bias_integral += nav.sensors.gyro_bias[2] * DT
        est = nav.estimate(REST, None)
    drift = est[YAW] - REST[YAW]
    assert abs(bias_integral) > 0.02  # this seed's bias turns the estimate by > 1 deg in 60 s
    assert drift == pytest.approx(bias_integral, rel=0.05, abs=3e-3)  # white noise: 1.3e-3 rad (1 sigma)


def flight(seed: int, profile=MEMS) -> list[list[float]]:
    sim = QuadrotorSim(V, load_gains("improved"), start=(1.0, 0.0, 1.5, 0.0), dt_s=DT, profile=profile,
                       filter_gains=GAINS, seed=seed)
    sim.set_setpoint(3.0, 0.5, 1.7, 0.2)
    out = []
    for _ in range(20):
        sim.step(100)
        out.append(list(sim.measured) + sim.navigation.variances()[0])
    return out


def test_the_same_seed_gives_the_same_estimate_sequence_and_another_seed_does_not():
    a, b, c = flight(5), flight(5), flight(6)
    assert a == b
    assert a != c


def test_variances_grow_as_documented():
    nav = at_rest(MEMS, seed=0)
    run(nav, 10.0)
    pose, twist = nav.variances()
    t = nav.t
    assert t == pytest.approx(10.0)
    s = MEMS
    assert pose[5] == pytest.approx((s.gyro_turn_on_bias * t) ** 2 + s.gyro_noise_density**2 * t
                                    + s.gyro_bias_walk**2 * t**3 / 3, rel=1e-12)
    tilt_drift = (V.g * math.sqrt(nav.gyro_tilt_variance()) / GAINS.velocity_bandwidth * t) ** 2
    assert pose[0] == pytest.approx(s.flow_noise_density**2 * t + (s.flow_bias * t) ** 2 + tilt_drift, rel=0.01)
    run(nav, 10.0)
    later, _ = nav.variances()
    assert later[5] > 3.9 * pose[5]  # mostly the turn-on bias: grows as t^2
    assert later[0] > pose[0] and later[0] == later[1]
    assert later[2] == pose[2] and later[3] == later[4] > pose[3]  # z steady; tilt: the walking gyro bias


def test_position_variance_grows_with_the_distance_flown():
    def xy_variance(target_x: float) -> tuple[float, float]:
        sim = QuadrotorSim(V, load_gains("improved"), start=(1.0, 0.0, 1.5, 0.0), dt_s=DT, profile=MEMS,
                           filter_gains=GAINS, seed=2)
        sim.set_setpoint(target_x, 0.0, 1.5, 0.0)
        sim.step(8000)
        return sim.navigation.variances()[0][0], sim.navigation.distance

    hover, _ = xy_variance(1.0)
    flown, d = xy_variance(5.0)
    assert d == pytest.approx(4.0, abs=0.7)  # the estimated path, noise included
    # the scale error's share (sigma_s d)^2; the yaw error's share is small after 8 s
    assert flown - hover == pytest.approx((MEMS.flow_scale_error * d) ** 2, rel=0.1)
    assert flown > 1.9 * hover


def test_variances_match_the_errors_over_seeds():
    errors, sigmas = [], []
    for seed in range(16):
        nav = at_rest(DEGRADED, seed)
        est = run(nav, 10.0)
        pose, _ = nav.variances()
        errors.append((est[YAW] - REST[YAW], est[X] - REST[X], est[Y] - REST[Y]))
        sigmas.append((math.sqrt(pose[5]), math.sqrt(pose[0]), math.sqrt(pose[1])))
    ratios = np.sqrt(np.mean(np.square(errors), axis=0)) / np.array(sigmas[0])  # same time: same sigma
    assert np.all((0.6 < ratios) & (ratios < 1.6)), ratios
