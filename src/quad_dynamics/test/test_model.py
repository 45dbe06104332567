"""Physics core: parameters, mixer, inverse Wronskian, rigid body, frames."""
import math
from dataclasses import replace

import numpy as np
import pytest

from quad_dynamics.model import ROTOR_SIGNS, Mixer, Quadrotor, euler_rates, quaternion, rotation_world_base
from quad_dynamics.params import load_gains, load_vehicle
from quad_dynamics.sim import QuadrotorSim
from quad_dynamics.state import EULER, N_STATE, RATES, VX, VZ, P, Q, R, Z

V = load_vehicle()


def test_hover_speed_is_an_equilibrium_and_the_thrust_margin_bounds_climb():
    quad = Quadrotor(V)
    hover = [0.0, 0.0, 1.5] + [0.0] * (N_STATE - 3)
    d = quad.derivative(hover, quad.rotor_wrench(hover, tuple(sg * V.omega0 for sg in ROTOR_SIGNS)))
    assert max(abs(v) for v in d) < 1e-12  # eq. C.4: omega0 holds the weight, spin torques cancel
    assert V.omega0 == pytest.approx(861.0, abs=0.5)  # Corke's mdl_quadrotor hover speed
    d = quad.derivative(hover, quad.rotor_wrench(hover, tuple(sg * V.omega_max for sg in ROTOR_SIGNS)))
    assert d[VZ] / V.g == pytest.approx(0.349, abs=0.001)  # 1.35 M g at saturation: +0.35 g of climb


@pytest.mark.parametrize("name", ["original", "improved"])
def test_each_gain_set_brings_an_offset_vehicle_back_to_its_setpoint(name):
    sim = QuadrotorSim(V, load_gains(name), start=(1.0, 0.0, 1.3, 0.0), dt_s=0.001)
    sim.set_setpoint(1.0, 0.0, 1.5, 0.0)
    sim.step(10000)
    assert sim.state[Z] == pytest.approx(1.5, abs=2e-3)
    assert abs(sim.state[VZ]) < 1e-2


def test_unknown_gain_set_is_refused():
    with pytest.raises(ValueError, match="nonexistent"):
        load_gains("nonexistent")


def test_mixer_round_trips_thrust_and_torques():
    mixer = Mixer(V)
    rng = np.random.default_rng(3)
    for _ in range(50):
        wrench = np.array([V.M * V.g, 0.0, 0.0, 0.0]) + rng.uniform(-1, 1, 4) * [8.0, 0.5, 0.5, 0.02]
        w = mixer.speeds(*wrench)
        assert np.all(np.abs(w) < V.omega_max) and np.all(np.abs(w) > V.omega_min)
        assert np.sign(w).tolist() == list(ROTOR_SIGNS)
        np.testing.assert_allclose(mixer.wrench(w), wrench, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(mixer.speeds(*mixer.wrench(w)), w, rtol=1e-9)


def test_mixer_matches_eq_2_11_and_saturates():
    mixer = Mixer(V)
    b, k, d = V.b, V.k, V.d
    np.testing.assert_allclose(
        mixer.matrix, [[b, b, b, b], [0, d * b, 0, -d * b], [-d * b, 0, d * b, 0], [-k, k, -k, k]])
    w = mixer.speeds(1e6, 0.0, 0.0, 0.0)
    assert np.abs(w).tolist() == [V.omega_max] * 4
    w = mixer.speeds(-10.0, 0.0, 0.0, 0.0)
    assert np.abs(w).tolist() == [V.omega_min] * 4


def test_rotor_wrench_equals_mixer_model():
    quad = Quadrotor(V)
    w = (900.0, -850.0, 820.0, -870.0)
    fx, fy, fz, tx, ty, tz = quad.rotor_wrench([0.0] * 12, w)
    assert (fx, fy) == (0.0, 0.0)
    np.testing.assert_allclose([fz, tx, ty, tz], Mixer(V).wrench(w), rtol=1e-12)


def test_flapping_vanishes_at_rest_and_tilts_thrust_in_forward_flight():
    quad = Quadrotor(V)
    flap = Quadrotor(replace(V, flapping=True))
    w = tuple(sg * V.omega0 for sg in ROTOR_SIGNS)
    rest = [0.0, 0.0, 1.5] + [0.0] * 9
    np.testing.assert_allclose(flap.rotor_wrench(rest, w), quad.rotor_wrench(rest, w), atol=1e-12)
    moving = list(rest)
    moving[VX] = 3.0  # 3 m/s forward
    fx, fy, fz, *_ = flap.rotor_wrench(moving, w)
    assert fx < -0.01 and abs(fx) < 0.05 * fz  # the discs tilt back, against the motion


def _skew(w):
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def test_inverse_wronskian_matches_finite_differences_of_R():
    rng = np.random.default_rng(7)
    h = 1e-6
    for _ in range(20):
        yaw, pitch, roll = rng.uniform(-1.2, 1.2, 3)
        omega = rng.uniform(-2, 2, 3)
        ndot = euler_rates(pitch, roll, *omega)  # (yaw', pitch', roll')
        R = rotation_world_base(yaw, pitch, roll)
        R2 = rotation_world_base(yaw + h * ndot[0], pitch + h * ndot[1], roll + h * ndot[2])
        R1 = rotation_world_base(yaw - h * ndot[0], pitch - h * ndot[1], roll - h * ndot[2])
        np.testing.assert_allclose((R2 - R1) / (2 * h), R @ _skew(omega), atol=1e-7)  # eq. B.1


def test_quaternion_is_the_rotation_of_the_euler_angles():
    from scipy.spatial.transform import Rotation

    for yaw, pitch, roll in ((0.3, -0.2, 0.1), (2.5, 0.4, -1.0)):
        np.testing.assert_allclose(Rotation.from_quat(quaternion(yaw, pitch, roll)).as_matrix(),
                                   rotation_world_base(yaw, pitch, roll), atol=1e-12)


def test_rotation_is_rep103_zyx():
    R = rotation_world_base(math.pi / 2, 0.0, 0.0)
    np.testing.assert_allclose(R @ [1, 0, 0], [0, 1, 0], atol=1e-15)  # positive yaw turns left
    R = rotation_world_base(0.0, 0.2, 0.0)
    assert (R @ [0, 0, 1])[0] > 0  # positive pitch tilts the thrust axis forward (nose down)


def test_all_rotors_at_minimum_fall_at_g():
    quad = Quadrotor(V)
    w = tuple(sg * V.omega_min for sg in ROTOR_SIGNS)
    s = [0.0, 0.0, 10.0] + [0.0] * 9
    for _ in range(1000):
        s = quad.rk4(s, 0.001, w)
    thrust_acc = 4 * V.b * V.omega_min**2 / V.M
    assert s[VZ] == pytest.approx(-(V.g - thrust_acc), rel=1e-9)  # after 1 s
    assert s[VZ] == pytest.approx(-V.g, rel=1e-3)
    assert s[Z] == pytest.approx(10.0 - 0.5 * (V.g - thrust_acc), rel=1e-9)
    assert max(abs(a) for a in s[EULER] + s[RATES]) < 1e-12


def test_thrust_torques_rotate_the_body_the_right_way():
    quad = Quadrotor(V)
    s = [0.0, 0.0, 2.0] + [0.0] * 9
    w0 = V.omega0
    # rotor 3 (back) faster than rotor 1 (front): nose goes down = positive pitch (FLU)
    d = quad.derivative(s, quad.rotor_wrench(s, (w0 - 10, -w0, w0 + 10, -w0)))
    assert d[Q] > 0 and abs(d[P]) < 1e-12 and abs(d[R]) < 1e-3 * d[Q]
    # rotor 4 (right) faster than rotor 2 (left): right side up = negative roll
    d = quad.derivative(s, quad.rotor_wrench(s, (w0, -(w0 - 10), w0, -(w0 + 10))))
    assert d[P] < 0
    # clockwise rotors 2, 4 faster: their drag turns the body counter-clockwise = positive yaw
    d = quad.derivative(s, quad.rotor_wrench(s, (w0 - 10, -(w0 + 10), w0 - 10, -(w0 + 10))))
    assert d[R] > 0 and abs(d[P]) < 1e-12 and abs(d[Q]) < 1e-12
