"""The simulated vehicle: model + controller + measurement noise + motors, stepped at a fixed dt.

Everything here is deterministic: integer-nanosecond time, fixed-step RK4, and a seeded
numpy Generator for the measurement noise (seed Fig. 4.3) that the controller sees.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .control import CascadedPD
from .model import N_STATE, ROTOR_SIGNS, Quadrotor, rotation_world_base
from .params import GainSet, NoiseParams, VehicleParams

_NOISE_BLOCK = 1000  # noise samples drawn per numpy call


@dataclass(frozen=True)
class Crash:
    """Why and where the vehicle crashed."""

    reason: str
    t_ns: int
    state: tuple[float, ...]

    def describe(self) -> str:
        s = self.state
        return (
            f"{self.reason} at t={self.t_ns * 1e-9:.3f} s: position ({s[0]:.3f}, {s[1]:.3f}, {s[2]:.3f}) m, "
            f"yaw/pitch/roll ({s[3]:.3f}, {s[4]:.3f}, {s[5]:.3f}) rad, "
            f"velocity ({s[6]:.3f}, {s[7]:.3f}, {s[8]:.3f}) m/s"
        )


class QuadrotorSim:
    """Corke's quadrotor under sl_quadrotor control, in ENU/FLU (see model.py for the state)."""

    def __init__(
        self,
        vehicle: VehicleParams,
        gains: GainSet,
        *,
        dt_s: float = 0.001,
        noise: NoiseParams = NoiseParams(),
        seed: int = 0,
        start: tuple[float, float, float, float] = (1.0, 0.0, 1.5, 0.0),
    ):
        self.vehicle = vehicle
        self.model = Quadrotor(vehicle)
        self.controller = CascadedPD(vehicle, gains)
        self.dt_ns = round(dt_s * 1e9)
        self.dt = self.dt_ns * 1e-9
        self.t_ns = 0
        x, y, z, yaw = (float(c) for c in start)
        self.state: list[float] = [x, y, z, yaw] + [0.0] * (N_STATE - 4)
        self.setpoint: tuple[float, float, float, float] = (x, y, z, yaw)
        w0 = vehicle.omega0
        self.omega: tuple[float, ...] = tuple(sg * w0 for sg in ROTOR_SIGNS)
        self.peak_omega = 0.0
        lag = vehicle.motor_time_constant
        self._lag_alpha = 1.0 - math.exp(-self.dt / lag) if lag > 0.0 else 1.0
        self._sigma = [noise.position] * 3 + [noise.attitude] * 3 + [noise.velocity] * 3 + [noise.rate] * 3
        self._noisy = noise.enabled
        self._rng = np.random.default_rng(seed)
        self._noise_block: list[list[float]] = []
        self._noise_i = _NOISE_BLOCK
        self.measured: list[float] = list(self.state)

    def set_setpoint(self, x: float, y: float, z: float, yaw: float) -> None:
        """Position (world, m) and yaw (rad) target of the controller."""
        self.setpoint = (float(x), float(y), float(z), float(yaw))

    def _measure(self) -> list[float]:
        if not self._noisy:
            return self.state
        if self._noise_i >= _NOISE_BLOCK:
            self._noise_block = (self._rng.standard_normal((_NOISE_BLOCK, N_STATE)) * self._sigma).tolist()
            self._noise_i = 0
        n = self._noise_block[self._noise_i]
        self._noise_i += 1
        return [a + b for a, b in zip(self.state, n)]

    def step(self, n: int = 1) -> None:
        """Advance n physics steps: measure, control, motors, one RK4 step each."""
        rk4, ctrl, sp, dt = self.model.rk4, self.controller.rotor_speeds, self.setpoint, self.dt
        alpha = self._lag_alpha
        s, omega, peak = self.state, self.omega, self.peak_omega
        for _ in range(n):
            self.state = s
            m = self._measure()
            cmd = ctrl(m, sp)
            if alpha < 1.0:
                cmd = tuple(w + alpha * (c - w) for w, c in zip(omega, cmd))
            omega = cmd
            peak = max(peak, abs(cmd[0]), abs(cmd[1]), abs(cmd[2]), abs(cmd[3]))
            s = rk4(s, dt, omega)
        self.state, self.omega, self.peak_omega, self.measured = s, omega, peak, m
        self.t_ns += n * self.dt_ns

    # --- outputs, REP-103 ---------------------------------------------------------------------

    @staticmethod
    def quaternion(s) -> tuple[float, float, float, float]:
        """Orientation of base_link in world, (x, y, z, w), from the ZYX Euler angles of s."""
        hy, hp, hr = 0.5 * s[3], 0.5 * s[4], 0.5 * s[5]
        cy, sy = math.cos(hy), math.sin(hy)
        cp, sp = math.cos(hp), math.sin(hp)
        cr, sr = math.cos(hr), math.sin(hr)
        return (
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy,
        )

    @staticmethod
    def body_velocity(s) -> np.ndarray:
        """Linear velocity in base_link (nav_msgs/Odometry twist frame)."""
        return rotation_world_base(s[3], s[4], s[5]).T @ np.array(s[6:9])

    def crash_reason(self, floor_height: float, ceiling_height: float | None = None) -> str | None:
        """Non-wall crash checks on the true state: NaN/Inf, tilt beyond 90 deg, floor, ceiling."""
        s = self.state
        if not all(math.isfinite(a) for a in s):
            return "non-finite state"
        if math.cos(s[4]) * math.cos(s[5]) <= 0.0:
            return "attitude beyond 90 deg"
        if s[2] <= floor_height:
            return "floor contact"
        if ceiling_height is not None and s[2] >= ceiling_height:
            return "ceiling contact"
        return None

    def crash(self, reason: str) -> Crash:
        return Crash(reason, self.t_ns, tuple(self.state))
