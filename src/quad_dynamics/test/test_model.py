"""Physics core: parameters, mixer, inverse Wronskian, rigid body, frames."""
import math
from dataclasses import replace

import numpy as np
import pytest

from quad_dynamics.model import ROTOR_SIGNS, Mixer, Quadrotor, inverse_wronskian, rotation_world_base
from quad_dynamics.params import load_gains, load_vehicle

V = load_vehicle()


def test_mdl_quadrotor_derived_constants():
    assert V.b == pytest.approx(0.0048 * 1.184 * math.pi * 0.165**4, rel=1e-12)
    assert V.k == pytest.approx(V.Cq * 1.184 * math.pi * 0.165**5, rel=1e-12)
    assert V.Cq == pytest.approx(0.0048 * math.sqrt(0.0024), rel=1e-12)
    assert V.omega0 == pytest.approx(861.0, abs=0.5)
    # thrust margin at 1000 rad/s, the bound on every response
    assert 4 * V.b * 1000.0**2 / (V.M * V.g) == pytest.approx(1.349, abs=0.001)


def test_both_gain_sets_load():
    assert load_gains("original").P_att == 400.0
    assert load_gains("improved").P_z > 0
    with pytest.raises(ValueError):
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
    moving[6] = 3.0  # 3 m/s forward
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
        ndot = inverse_wronskian(pitch, roll) @ omega  # (yaw', pitch', roll')
        R = rotation_world_base(yaw, pitch, roll)
        R2 = rotation_world_base(yaw + h * ndot[0], pitch + h * ndot[1], roll + h * ndot[2])
        R1 = rotation_world_base(yaw - h * ndot[0], pitch - h * ndot[1], roll - h * ndot[2])
        np.testing.assert_allclose((R2 - R1) / (2 * h), R @ _skew(omega), atol=1e-7)  # eq. B.1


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
    assert s[8] == pytest.approx(-(V.g - thrust_acc), rel=1e-9)  # after 1 s
    assert s[8] == pytest.approx(-V.g, rel=1e-3)
    assert s[2] == pytest.approx(10.0 - 0.5 * (V.g - thrust_acc), rel=1e-9)
    assert max(abs(a) for a in s[3:6] + s[9:12]) < 1e-12


def test_thrust_torques_rotate_the_body_the_right_way():
    quad = Quadrotor(V)
    s = [0.0, 0.0, 2.0] + [0.0] * 9
    w0 = V.omega0
    # rotor 3 (back) faster than rotor 1 (front): nose goes down = positive pitch (FLU)
    d = quad.derivative(s, quad.rotor_wrench(s, (w0 - 10, -w0, w0 + 10, -w0)))
    assert d[10] > 0 and abs(d[9]) < 1e-12 and abs(d[11]) < 1e-3 * d[10]
    # rotor 4 (right) faster than rotor 2 (left): right side up = negative roll
    d = quad.derivative(s, quad.rotor_wrench(s, (w0, -(w0 - 10), w0, -(w0 + 10))))
    assert d[9] < 0
    # clockwise rotors 2, 4 faster: their drag turns the body counter-clockwise = positive yaw
    d = quad.derivative(s, quad.rotor_wrench(s, (w0 - 10, -(w0 + 10), w0 - 10, -(w0 + 10))))
    assert d[11] > 0 and abs(d[9]) < 1e-12 and abs(d[10]) < 1e-12
