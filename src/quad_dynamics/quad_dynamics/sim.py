"""The simulated vehicle: model + navigation estimate + controller + motors, stepped at a fixed dt.

Everything here is deterministic: integer-nanosecond time, fixed-step RK4, and one seeded
numpy Generator for every sensor error. The controller flies on the estimate
(navigation.py), never on the truth: the seed's control loop (Fig. 4.3) with its noise block
replaced by the vehicle's own navigation when the profile is inertial.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .control import CascadedPD
from .flight_computer import FusedNavigation, FusionOptions
from .imu import PeriodSample, Sensors
from .model import ROTOR_SIGNS, Quadrotor
from .navigation import InertialNavigation, WhiteNoiseNavigation, settled_at_rest
from .params import FilterGains, GainSet, InertialSensors, VehicleParams, WhiteNoise
from .state import N_STATE, PITCH, ROLL, VX, VY, VZ, Z

EXACT = WhiteNoise(0.0, 0.0, 0.0, 0.0)
"""The controller sees the true state (the seed's §5.1 step responses)."""


@dataclass(frozen=True)
class Crash:
    """Why and where the vehicle crashed."""

    reason: str
    t_ns: int
    state: tuple[float, ...]

    def describe(self) -> str:
        return f"{self.reason} at {describe_state(self.t_ns, self.state)}"


def describe_state(t_ns: int, state) -> str:
    """Sim time, position, attitude and velocity of a state, for a log line."""
    x, y, z, yaw, pitch, roll, vx, vy, vz = state[:9]
    return (
        f"t={t_ns * 1e-9:.3f} s: position ({x:.3f}, {y:.3f}, {z:.3f}) m, "
        f"yaw/pitch/roll ({yaw:.3f}, {pitch:.3f}, {roll:.3f}) rad, "
        f"velocity ({vx:.3f}, {vy:.3f}, {vz:.3f}) m/s"
    )


class QuadrotorSim:
    """Corke's quadrotor under sl_quadrotor control, in ENU/FLU (state.py names the state)."""

    def __init__(
        self,
        vehicle: VehicleParams,
        gains: GainSet,
        *,
        start: tuple[float, float, float, float],
        dt_s: float,
        profile: WhiteNoise | InertialSensors = EXACT,
        filter_gains: FilterGains | None = None,
        fusion: FusionOptions | None = None,
        seed: int = 0,
    ):
        """``fusion``: fly on the fused navigation (flight_computer.py) instead of the inertial
        one; it needs an inertial profile."""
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
        rng = np.random.default_rng(seed)
        if fusion is not None and not isinstance(profile, InertialSensors):
            raise ValueError("the fused navigation needs an inertial noise profile (its sensors)")
        if fusion is not None:
            sensors = Sensors(profile, self.dt, rng)
            self.navigation = FusedNavigation(sensors, fusion, self.specific_force, vehicle.g, self.dt, self.state)
            self.measured = list(self.navigation.estimated)
        elif isinstance(profile, InertialSensors):
            if filter_gains is None:
                raise ValueError("an inertial noise profile needs the navigation filter's gains")
            sensors = Sensors(profile, self.dt, rng)
            self.navigation = InertialNavigation(sensors, filter_gains, self.specific_force, vehicle.g, self.dt,
                                                 settled_at_rest(self.state, sensors, filter_gains, vehicle.g))
            self.measured: list[float] = list(self.navigation.estimated)
        else:
            self.navigation = WhiteNoiseNavigation(profile, rng)
            self.measured = list(self.state)

    def take_samples(self) -> list[PeriodSample]:
        """The sensors' period means since the last call (none for the white-noise profile): the
        fused navigation's own periods, or the inertial one's mean up to now."""
        nav = self.navigation
        if isinstance(nav, FusedNavigation):
            samples, nav.samples = nav.samples, []
            return samples
        mean = nav.sensors.take_mean(self.t_ns) if isinstance(nav, InertialNavigation) else None
        return [mean] if mean else []

    def set_setpoint(self, x: float, y: float, z: float, yaw: float,
                     corridor: tuple[str, tuple[float, float]] | None = None) -> None:
        """Position (world, m) and yaw (rad) target of the controller; with the fused navigation,
        anchored in the map to ``corridor`` (frame id, direction), the one it was placed in."""
        self.setpoint = (float(x), float(y), float(z), float(yaw))
        if corridor is not None and isinstance(self.navigation, FusedNavigation):
            self.navigation.anchor_setpoint(*corridor)

    def target(self) -> tuple[float, float, float, float]:
        """What the controller flies: the setpoint, shifted with the fused navigation's map since it came
        (flight_computer.py)."""
        if isinstance(self.navigation, FusedNavigation):
            sx, sy = self.navigation.setpoint_shift
            x, y, z, yaw = self.setpoint
            return (x + sx, y + sy, z, yaw)
        return self.setpoint

    def specific_force(self, s, omega) -> tuple[float, float, float]:
        """What an accelerometer measures in {B}: the rotor force over the mass (eq. 2.5 without gravity)."""
        fx, fy, fz = self.model.rotor_wrench(s, omega)[:3]
        im = 1.0 / self.vehicle.M
        return fx * im, fy * im, fz * im

    def step(self, n: int = 1) -> None:
        """Advance n physics steps: estimate, control, motors, one RK4 step each."""
        rk4, ctrl, sp, dt = self.model.rk4, self.controller.rotor_speeds, self.target(), self.dt
        estimate = self.navigation.estimate
        alpha = self._lag_alpha
        s, omega, peak = self.state, self.omega, self.peak_omega
        m = self.measured
        for _ in range(n):
            m = estimate(s, omega)
            cmd = ctrl(m, sp)
            if alpha < 1.0:
                cmd = tuple(w + alpha * (c - w) for w, c in zip(omega, cmd))
            omega = cmd
            peak = max(peak, abs(cmd[0]), abs(cmd[1]), abs(cmd[2]), abs(cmd[3]))
            s = rk4(s, dt, omega)
        self.state, self.omega, self.peak_omega, self.measured = s, omega, peak, m
        self.t_ns += n * self.dt_ns

    def crash_reason(self, floor_height: float, ceiling_height: float | None = None) -> str | None:
        """Non-wall crash checks on the true state: NaN/Inf, tilt beyond 90 deg, floor, ceiling."""
        s = self.state
        if not all(math.isfinite(a) for a in s):
            return "non-finite state"
        if math.cos(s[PITCH]) * math.cos(s[ROLL]) <= 0.0:
            return "attitude beyond 90 deg"
        if s[Z] <= floor_height:
            return "floor contact"
        if ceiling_height is not None and s[Z] >= ceiling_height:
            return "ceiling contact"
        return None

    def crash(self, reason: str) -> Crash:
        return Crash(reason, self.t_ns, tuple(self.state))

    def touchdown(self, floor_height: float, max_speed: float, max_tilt: float) -> bool:
        """A landing, on the true state: at the floor, descending at no more than ``max_speed`` (m/s,
        the whole velocity), tilted at most ``max_tilt`` (rad), with the setpoint on the floor."""
        s = self.state
        speed = math.sqrt(s[VX] ** 2 + s[VY] ** 2 + s[VZ] ** 2)
        tilt = math.acos(max(-1.0, min(1.0, math.cos(s[PITCH]) * math.cos(s[ROLL]))))
        return (s[Z] <= floor_height and self.setpoint[Z] <= floor_height and s[VZ] < 0.0
                and speed <= max_speed and tilt <= max_tilt)

    def stop_rotors(self) -> None:
        """Rotors off (after a landing: the simulation steps no more)."""
        self.omega = (0.0, 0.0, 0.0, 0.0)

