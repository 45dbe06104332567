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

import numpy as np

from .params import InertialSensors
from .state import PITCH, ROLL, VX, VY, YAW, Z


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
        return gyro, accel, flow, slant
