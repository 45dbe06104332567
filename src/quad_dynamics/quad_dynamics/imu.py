"""The vehicle's own sensors, sampled from the true motion at the physics rate (seeded, no ROS).

- Gyro: body rates + bias + white noise; the bias starts at the residual turn-on bias left
  after an at-rest calibration and walks (rate random walk).
- Accelerometer: specific force in {B} (rotor force / mass, what it really measures) + a
  constant turn-on bias + white noise.
- Optical flow (downward, as PX4FLOW-like sensors report it): the horizontal velocity in the
  yaw-aligned frame {V} (flow already compensated for rotation and tilt), with a scale error,
  a bias and white noise.
- Rangefinder (downward): the slant distance to the floor z / (cos(pitch) cos(roll)) + noise.

Densities are continuous-time (per sqrt(Hz)): a sample of period dt has sigma density / sqrt(dt),
a bias walk step sigma walk * sqrt(dt) (the Kalibr / Allan-variance convention).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .params import InertialSensors
from .state import PITCH, ROLL, VX, VY, YAW, Z


@dataclass(frozen=True)
class PeriodSample:
    """The sensors' means over one period (the odometry period): gyro (rad/s) and specific force
    (m/s^2) in {B}, flow velocity in {V} (m/s), slant range (m); stamped at the period's end.
    What /imu/data, /flow/velocity and /range/down carry, and the fused navigation's input."""

    t_ns: int
    gyro: tuple[float, float, float]
    accel: tuple[float, float, float]
    flow: tuple[float, float]
    slant: float


class ScaledNormals:
    """Rows of independent zero-mean normals with the given sigmas, drawn a block at a time
    (one numpy call per ``BLOCK`` rows: the hot loop stays in plain floats)."""

    BLOCK = 1000

    def __init__(self, rng: np.random.Generator, sigma: list[float]):
        self._rng, self._sigma = rng, np.array(sigma, dtype=float)
        self._block: list[list[float]] = []
        self._i = self.BLOCK

    def next(self) -> list[float]:
        if self._i >= self.BLOCK:
            self._block = (self._rng.standard_normal((self.BLOCK, len(self._sigma))) * self._sigma).tolist()
            self._i = 0
        row = self._block[self._i]
        self._i += 1
        return row


class Sensors:
    """IMU, flow and rangefinder of one vehicle; the seeded generator fixes every error."""

    def __init__(self, spec: InertialSensors, dt: float, rng: np.random.Generator):
        self.spec = spec
        turn_on = rng.standard_normal(10)
        self.gyro_bias = [float(v) * spec.gyro_turn_on_bias for v in turn_on[0:3]]
        self.accel_bias = tuple(float(v) * spec.accel_turn_on_bias for v in turn_on[3:6])
        self.flow_scale = tuple(1.0 + float(v) * spec.flow_scale_error for v in turn_on[6:8])
        self.flow_bias = tuple(float(v) * spec.flow_bias for v in turn_on[8:10])
        white = 1.0 / math.sqrt(dt)
        # per sample: gyro 3, accel 3, gyro bias walk 3, flow 2, range 1
        self._noise = ScaledNormals(rng, [spec.gyro_noise_density * white] * 3 + [spec.accel_noise_density * white] * 3
                                    + [spec.gyro_bias_walk * math.sqrt(dt)] * 3 + [spec.flow_noise_density * white] * 2
                                    + [spec.range_noise_density * white])
        self._sum = [0.0] * 9
        self._n = 0

    def sample(self, s, rates, force) -> tuple[tuple[float, ...], tuple[float, ...], tuple[float, float], float]:
        """(gyro, accel, flow in {V}, range) for the true state s, body rates and specific force."""
        n = self._noise.next()
        b = self.gyro_bias
        gyro = (rates[0] + b[0] + n[0], rates[1] + b[1] + n[1], rates[2] + b[2] + n[2])
        b[0] += n[6]
        b[1] += n[7]
        b[2] += n[8]
        ab = self.accel_bias
        accel = (force[0] + ab[0] + n[3], force[1] + ab[1] + n[4], force[2] + ab[2] + n[5])
        cy, sy = math.cos(s[YAW]), math.sin(s[YAW])
        vx, vy = s[VX], s[VY]
        k, fb = self.flow_scale, self.flow_bias
        flow = (k[0] * (cy * vx + sy * vy) + fb[0] + n[9], k[1] * (-sy * vx + cy * vy) + fb[1] + n[10])
        slant = s[Z] / (math.cos(s[PITCH]) * math.cos(s[ROLL])) + n[11]
        acc = self._sum
        acc[0] += gyro[0]
        acc[1] += gyro[1]
        acc[2] += gyro[2]
        acc[3] += accel[0]
        acc[4] += accel[1]
        acc[5] += accel[2]
        acc[6] += flow[0]
        acc[7] += flow[1]
        acc[8] += slant
        self._n += 1
        return gyro, accel, flow, slant

    def take_mean(self, t_ns: int) -> PeriodSample | None:
        """The means of the samples since the last call, stamped t_ns (then starts a new period);
        None if there were none."""
        if not self._n:
            return None
        k = 1.0 / self._n
        m = [v * k for v in self._sum]
        self._sum, self._n = [0.0] * 9, 0
        slant = float(np.float32(m[8]))  # sensor_msgs/Range carries a float32, and so the filter uses one
        return PeriodSample(t_ns, (m[0], m[1], m[2]), (m[3], m[4], m[5]), (m[6], m[7]), slant)
