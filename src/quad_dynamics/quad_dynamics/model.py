"""Rigid-body quadrotor model (seed eqs. 2.1-2.11, Annex B), written directly in REP-103 frames.

World {W} is ENU (z up), body {B} is FLU (x forward, y left, z up). The seed (and Corke)
write the same equations with z pointing down; flipping y and z turns them into these:
gravity is -g e3 and the rotor thrust points along +z_B (eq. 2.5), the thrust torques are
the moments D_i x T_i of the thrusts about the centre of mass (eq. 2.3), the rotor drag
torque is -k w|w| e3 (eq. 2.2), with the rotors numbered as in eq. 2.11:
1 front (+x_B), 2 left (+y_B), 3 back, 4 right; 1 and 3 spin counter-clockwise seen from
above (positive signed speed about +z_B), 2 and 4 clockwise.

The state is a list of plain floats named in state.py. Plain Python floats (math) instead
of small numpy arrays: about 20x faster per call.
"""
from __future__ import annotations

import math

import numpy as np

from .params import VehicleParams
from .state import PITCH, ROLL, VELOCITY, VX, VY, VZ, YAW, P, Q, R

ROTOR_SIGNS = (1.0, -1.0, 1.0, -1.0)  # spin direction about +z_B: 1, 3 CCW; 2, 4 CW (eq. 2.11)


def rotation_rows(yaw: float, pitch: float, roll: float) -> tuple[float, ...]:
    """R_world_base = Rz(yaw) Ry(pitch) Rx(roll), row-major as 9 floats (r00, r01, ..., r22)."""
    cy, sy = math.cos(yaw), math.sin(yaw)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cr, sr = math.cos(roll), math.sin(roll)
    return (cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
            sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
            -sp, cp * sr, cp * cr)


def rotation_world_base(yaw: float, pitch: float, roll: float) -> np.ndarray:
    """R_world_base = Rz(yaw) Ry(pitch) Rx(roll) (3x3)."""
    return np.array(rotation_rows(yaw, pitch, roll)).reshape(3, 3)


def quaternion(yaw: float, pitch: float, roll: float) -> tuple[float, float, float, float]:
    """R_world_base = Rz(yaw) Ry(pitch) Rx(roll) as a unit quaternion (x, y, z, w)."""
    cy, sy = math.cos(0.5 * yaw), math.sin(0.5 * yaw)
    cp, sp = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    cr, sr = math.cos(0.5 * roll), math.sin(0.5 * roll)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy)


def body_velocity(s) -> np.ndarray:
    """The state's velocity in {B} (what nav_msgs/Odometry's twist carries)."""
    return rotation_world_base(s[YAW], s[PITCH], s[ROLL]).T @ np.array(s[VELOCITY])


def euler_rates(pitch: float, roll: float, p: float, q: float, r: float) -> tuple[float, float, float]:
    """n' = W^-1 Omega (Annex B, eq. B.6): body rates (p, q, r) -> (yaw', pitch', roll')."""
    cr, sr = math.cos(roll), math.sin(roll)
    yaw_rate = (q * sr + r * cr) / math.cos(pitch)
    return yaw_rate, q * cr - r * sr, p + yaw_rate * math.sin(pitch)


def rotor_positions(v: VehicleParams) -> tuple[tuple[float, float, float], ...]:
    """Rotor hub positions D_i in {B} (eq. 2.3): arms +-d on x and y, rotor plane -h above the CoG."""
    up = -v.h
    return ((v.d, 0.0, up), (0.0, v.d, up), (-v.d, 0.0, up), (0.0, -v.d, up))


class Mixer:
    """Control mixer: total thrust and body torques <-> rotor speeds (eqs. 2.11, C.1)."""

    def __init__(self, v: VehicleParams):
        self.w2_min, self.w2_max = v.omega_min**2, v.omega_max**2
        b, k, db = v.b, v.k, v.d * v.b
        self.matrix = np.array(  # eq. 2.11
            [[b, b, b, b], [0.0, db, 0.0, -db], [-db, 0.0, db, 0.0], [-k, k, -k, k]]
        )
        self._i4b, self._i2db, self._i4k = 1.0 / (4.0 * b), 1.0 / (2.0 * db), 1.0 / (4.0 * k)

    def wrench(self, omega) -> np.ndarray:
        """(T_sum, tau_x, tau_y, tau_z) produced by the rotor speeds (eq. 2.11)."""
        return self.matrix @ (np.asarray(omega, dtype=float) ** 2)

    def speeds(self, thrust: float, tx: float, ty: float, tz: float) -> tuple[float, float, float, float]:
        """Signed rotor speeds for a thrust and torques: A^-1 (eq. C.1), each w^2 saturated
        to [omega_min^2, omega_max^2], square root, spin signs."""
        t, x, y, z = thrust * self._i4b, tx * self._i2db, ty * self._i2db, tz * self._i4k
        lo, hi = self.w2_min, self.w2_max
        w1 = math.sqrt(min(max(t - y - z, lo), hi))
        w2 = math.sqrt(min(max(t + x + z, lo), hi))
        w3 = math.sqrt(min(max(t + y - z, lo), hi))
        w4 = math.sqrt(min(max(t - x + z, lo), hi))
        return (w1, -w2, w3, -w4)


class Quadrotor:
    """Rigid-body dynamics (eqs. 2.4-2.7) with rotor forces (2.1-2.3), integrated by fixed-step RK4."""

    def __init__(self, v: VehicleParams):
        self.v = v
        self.D = rotor_positions(v)
        self._g, self._im = v.g, 1.0 / v.M
        self._J = (v.Jxx, v.Jyy, v.Jzz)

    def rotor_wrench(self, s, omega) -> tuple[float, float, float, float, float, float]:
        """Body force and torque (fx, fy, fz, tx, ty, tz) of the four rotors (eqs. 2.1-2.3)."""
        v = self.v
        if v.flapping:
            return self._flapping_wrench(s, omega)
        b, d = v.b, v.d
        t = [b * w * w for w in omega]
        tz = -v.k * sum(w * abs(w) for w in omega)
        return (0.0, 0.0, t[0] + t[1] + t[2] + t[3], d * (t[1] - t[3]), d * (t[2] - t[0]), tz)

    def _flapping_wrench(self, s, omega) -> tuple[float, float, float, float, float, float]:
        """Rotor wrench with Corke's blade-flapping model (a1s, b1s in eq. 2.1).

        Evaluated in Corke's z-down body frame (y and z flipped), then mapped back to FLU.
        Uses the body-frame velocity (Corke's code feeds the world velocity).
        """
        v = self.v
        vb = body_velocity(s)
        o = (s[P], -s[Q], -s[R])  # body rates, FRD
        vel = (vb[0], -vb[1], -vb[2])  # body velocity, FRD
        fsum = [0.0, 0.0, 0.0]
        tsum = [0.0, 0.0, 0.0]
        for (dx, dy, dz), w in zip(self.D, omega):
            D = (dx, -dy, -dz)  # hub, FRD
            vr = (
                o[1] * D[2] - o[2] * D[1] + vel[0],
                o[2] * D[0] - o[0] * D[2] + vel[1],
                o[0] * D[1] - o[1] * D[0] + vel[2],
            )
            aw = abs(w) * v.r
            mu = math.hypot(vr[0], vr[1]) / aw
            lc = vr[2] / aw
            j = math.atan2(vr[1], vr[0])
            beta = ((8.0 / 3.0 * v.theta0 + 2.0 * v.theta1) * mu - 2.0 * lc * mu) / (1.0 - mu * mu / 2.0)
            a1s = math.cos(j) * beta - 16.0 / v.gamma / abs(w) * o[1]
            b1s = -math.sin(j) * beta - 16.0 / v.gamma / abs(w) * o[0]
            t = v.b * w * w
            T = (  # FRD thrust vector, then FLU
                -t * math.cos(b1s) * math.sin(a1s),
                t * math.sin(b1s),
                -t * math.cos(a1s) * math.cos(b1s),
            )
            T = (T[0], -T[1], -T[2])
            fsum = [fsum[i] + T[i] for i in range(3)]
            tsum[0] += dy * T[2] - dz * T[1]
            tsum[1] += dz * T[0] - dx * T[2]
            tsum[2] += dx * T[1] - dy * T[0] - v.k * w * abs(w)
        return (fsum[0], fsum[1], fsum[2], tsum[0], tsum[1], tsum[2])

    def derivative(self, s, wr) -> list[float]:
        """State derivative for a body wrench wr = (fx, fy, fz, tx, ty, tz) (eqs. 2.4-2.7)."""
        fx, fy, fz, tx, ty, tz = wr
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation_rows(s[YAW], s[PITCH], s[ROLL])
        p, q, r = s[P], s[Q], s[R]
        im = self._im
        jx, jy, jz = self._J
        return [
            s[VX],
            s[VY],
            s[VZ],
            *euler_rates(s[PITCH], s[ROLL], p, q, r),  # eq. 2.6 (Annex B)
            (r00 * fx + r01 * fy + r02 * fz) * im,  # eq. 2.5: m v' = -m g e3 + R_world_base f
            (r10 * fx + r11 * fy + r12 * fz) * im,
            (r20 * fx + r21 * fy + r22 * fz) * im - self._g,
            (tx - (jz - jy) * q * r) / jx,  # eq. 2.7: J Omega' = -Omega x J Omega + tau
            (ty - (jx - jz) * p * r) / jy,
            (tz - (jy - jx) * p * q) / jz,
        ]

    def rk4(self, s, dt: float, omega) -> list[float]:
        """One fixed RK4 step of length dt with the rotor speeds held (zero-order hold)."""
        f = self.derivative
        if self.v.flapping:
            w = self.rotor_wrench
            k1 = f(s, w(s, omega))
            s2 = [a + 0.5 * dt * b for a, b in zip(s, k1)]
            k2 = f(s2, w(s2, omega))
            s3 = [a + 0.5 * dt * b for a, b in zip(s, k2)]
            k3 = f(s3, w(s3, omega))
            s4 = [a + dt * b for a, b in zip(s, k3)]
            k4 = f(s4, w(s4, omega))
        else:
            wr = self.rotor_wrench(s, omega)  # constant over the step without flapping
            h = 0.5 * dt
            k1 = f(s, wr)
            k2 = f([a + h * b for a, b in zip(s, k1)], wr)
            k3 = f([a + h * b for a, b in zip(s, k2)], wr)
            k4 = f([a + dt * b for a, b in zip(s, k3)], wr)
        c = dt / 6.0
        return [a + c * (b1 + 2.0 * (b2 + b3) + b4) for a, b1, b2, b3, b4 in zip(s, k1, k2, k3, k4)]
