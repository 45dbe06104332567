"""Corke's cascaded PD controller (sl_quadrotor, Annex C), in ENU/FLU.

The loops produce rotor-speed terms, as in sl_quadrotor: w_T (altitude, eqs. C.2-C.4),
w_psi (yaw, C.5), w_theta and w_phi (attitude, C.7) from the tilt demands of the xy loop
in the yaw-aligned frame {V} (C.6). sl_quadrotor's mixer adds and subtracts these speeds
per rotor; here they are turned into the thrust and torques that speed sum produces
(T = 4 b w_T^2, tau_x,y = 4 d b w_T w_phi,theta, tau_z = 8 k w_T w_psi) and the exact
inverse of eq. 2.11 (C.1) gives the rotor speeds, saturated per rotor.
"""
from __future__ import annotations

import math

from .model import Mixer, euler_rates
from .params import GainSet, VehicleParams
from .state import PITCH, ROLL, VX, VY, VZ, YAW, P, Q, R, X, Y, Z


def wrap_angle(a: float) -> float:
    """Angle wrapped to [-pi, pi)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


class CascadedPD:
    """sl_quadrotor's controller: measured state + setpoint (x*, y*, z*, yaw*) -> rotor speeds."""

    def __init__(self, v: VehicleParams, gains: GainSet):
        self.g = gains
        self.mixer = Mixer(v)
        self.omega0 = v.omega0
        self._cT, self._cTau, self._cQ = 4.0 * v.b, 4.0 * v.d * v.b, 8.0 * v.k

    def rotor_speeds(self, s, setpoint) -> tuple[float, float, float, float]:
        """Signed rotor speeds for the estimated state s (state.py) and setpoint (x, y, z, yaw)."""
        g = self.g
        yaw, pitch, roll = s[YAW], s[PITCH], s[ROLL]
        yaw_rate, pitch_rate, roll_rate = euler_rates(pitch, roll, s[P], s[Q], s[R])  # eq. B.6
        # altitude (C.3) with the hover feed-forward w0 (C.4)
        w_t = g.P_z * ((setpoint[Z] - s[Z]) - g.D_z * s[VZ]) + self.omega0
        # yaw (C.5)
        w_psi = g.P_yaw * (wrap_angle(setpoint[YAW] - yaw) - g.D_yaw * yaw_rate)
        # xy error and velocity in the yaw-aligned frame {V} (C.6)
        cy, sy = math.cos(yaw), math.sin(yaw)
        ex, ey = setpoint[X] - s[X], setpoint[Y] - s[Y]
        exv, eyv = cy * ex + sy * ey, -sy * ex + cy * ey
        vxv, vyv = cy * s[VX] + sy * s[VY], -sy * s[VX] + cy * s[VY]
        # tilt demands: +pitch accelerates along +x_V, +roll along -y_V (FLU)
        lim = g.tilt_max
        pitch_d = min(max(g.P_xy * (exv - g.D_xy * vxv), -lim), lim)
        roll_d = min(max(-g.P_xy * (eyv - g.D_xy * vyv), -lim), lim)
        # attitude (C.7)
        w_theta = g.P_att * ((pitch_d - pitch) - g.D_att * pitch_rate)
        w_phi = g.P_att * ((roll_d - roll) - g.D_att * roll_rate)
        c = self._cTau * w_t
        return self.mixer.speeds(self._cT * w_t * abs(w_t), c * w_phi, c * w_theta, self._cQ * w_t * w_psi)
