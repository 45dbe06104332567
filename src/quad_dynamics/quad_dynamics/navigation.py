"""What the vehicle believes its state is: the estimate the controller flies on and /odom carries.

Two models, chosen by the noise profile (config/quadrotor.yaml, ``noise_profiles``):

- ``WhiteNoiseNavigation`` ('ideal'): the true state plus white Gaussian noise, the seed's
  noise block (Fig. 4.3). It knows heading and position almost exactly, for ever.
- ``InertialNavigation`` ('mems', 'degraded'): a strapdown estimate from the sensors of imu.py.
  Roll and pitch: Mahony's explicit complementary filter on SO(3) (Mahony, Hamel, Pflimlin,
  "Nonlinear complementary filters on the special orthogonal group", IEEE TAC 53(5), 2008),
  quaternion form (its gyro-bias integral ki is 0 here, see the README); gravity corrects roll
  and pitch, the seed's §6 remark on a real vehicle, and so does the flow velocity's innovation
  (velocity aiding). Nothing corrects yaw: it is the integrated gyro, so it
  drifts with the z gyro bias. Horizontal velocity: the flow velocity, rotated from {V} to the
  world by the *estimated* yaw, blended with the accelerometer (first order, bandwidth
  ``velocity_bandwidth``); position is its integral, so its error grows with the distance flown
  and the yaw error. Height: the tilt-compensated rangefinder blended with the vertical
  acceleration (second order, critically damped, bandwidth ``height_bandwidth``).

Both report their own variances in ROS order, ``pose``: x, y, z, roll, pitch, yaw (world);
``twist``: vx, vy, vz (base_link), p, q, r. The inertial formulas (docs/INTERFACES.md,
"Odometry estimate and covariance"), with sigma_* the profile's values and t the time flown:
yaw  sigma_b0^2 t^2 + sigma_g^2 t + sigma_bw^2 t^3 / 3 (turn-on bias, angle and rate random walk);
x, y  sigma_f^2 t + (sigma_fb^2 + (g sigma_gt / L)^2) t^2 + (sigma_s d)^2 + (sum sigma_yaw |v| dt)^2,
      d the distance flown, sigma_gt^2 = (sigma_b0^2 + sigma_bw^2 t) / k^2 the gyro bias's tilt
      (k = kp + kv g / L, ``tilt_gain``): a tilt error is an acceleration error g sigma_gt, a
      velocity error g sigma_gt / L;
roll, pitch, z and the twist: the filters' steady-state variances.
"""
from __future__ import annotations

import math

import numpy as np

from .imu import ScaledNormals, Sensors
from .model import quaternion
from .params import FilterGains, WhiteNoise
from .state import PITCH, POSITION, ROLL, YAW, P, Q, R


class WhiteNoiseNavigation:
    """The true state plus seeded white Gaussian noise (profile 'ideal'; all zero: the truth)."""

    def __init__(self, noise: WhiteNoise, rng: np.random.Generator):
        n = noise
        sigma = [n.position_m] * 3 + [n.attitude_rad] * 3 + [n.velocity_mps] * 3 + [n.rate_radps] * 3
        self._noisy = any(v > 0.0 for v in sigma)
        self._noise = ScaledNormals(rng, sigma)
        var = [v * v for v in sigma]
        self._pose_var = var[0:3] + var[3:6][::-1]  # the state's yaw, pitch, roll -> ROS roll, pitch, yaw
        self._twist_var = var[6:12]

    def estimate(self, s, omega) -> list[float]:
        """The state seen by the controller for the true state s (the rotor speeds are unused)."""
        if not self._noisy:
            return s
        return [a + b for a, b in zip(s, self._noise.next())]

    def variances(self) -> tuple[list[float], list[float]]:
        """(pose, twist) variances, ROS order (module docstring)."""
        return list(self._pose_var), list(self._twist_var)

    def covariances(self) -> tuple[np.ndarray, np.ndarray]:
        """(pose, twist) 6x6 covariances: the variances on the diagonals."""
        return diagonal_covariances(self.variances())


def diagonal_covariances(variances: tuple[list[float], list[float]]) -> tuple[np.ndarray, np.ndarray]:
    return np.diag(variances[0]), np.diag(variances[1])


def rotation_of(q) -> tuple[float, ...]:
    """R_world_base of a unit quaternion (w, x, y, z), row-major as 9 floats."""
    w, x, y, z = q
    return (1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),
            2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),
            2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y))


def tilt_gain(gains: FilterGains, g: float) -> float:
    """The rate (1/s) at which a tilt error decays: gravity's kp plus the velocity aiding's
    kv g / L (a tilt error d is an acceleration error g d, a flow innovation g d / L)."""
    return gains.attitude_kp + gains.velocity_aiding * g / gains.velocity_bandwidth


def settled_at_rest(start, sensors: Sensors, gains: FilterGains, g: float) -> list[float]:
    """The estimate of a filter left long enough at rest, level, at the state ``start``: pitch and
    roll where the accelerometer bias puts gravity, offset by the x/y gyro bias over the tilt
    gain (ki = 0)."""
    bx, by, _ = sensors.gyro_bias
    k = tilt_gain(gains, g)
    est = level_at_rest(start, sensors, g)
    est[PITCH] += by / k
    est[ROLL] += bx / k
    return est


def level_at_rest(start, sensors: Sensors, g: float) -> list[float]:
    """The start state with roll and pitch where levelling at rest puts them: the accelerometer's
    bias read as a tilt."""
    ax, ay, az = sensors.accel_bias
    est = list(start)
    est[PITCH] = start[PITCH] + math.atan2(-ax, math.hypot(ay, g + az))
    est[ROLL] = start[ROLL] + math.atan2(ay, g + az)
    return est


class InertialNavigation:
    """Mahony attitude filter + flow-aided velocity + rangefinder height (module docstring)."""

    def __init__(self, sensors: Sensors, gains: FilterGains, specific_force, g: float, dt: float, start) -> None:
        """``specific_force(s, omega)``: the true (fx, fy, fz) / M in {B}; ``start``: the initial
        estimate (a state list, state.py)."""
        self.sensors, self.k, self._force, self.g, self.dt = sensors, gains, specific_force, g, dt
        x, y, z, w = quaternion(start[YAW], start[PITCH], start[ROLL])
        self.q = (w, x, y, z)
        self._rows = rotation_of(self.q)
        self.bias = [0.0, 0.0, 0.0]
        self.position = list(start[POSITION])
        self.velocity = [0.0, 0.0, 0.0]
        self.yaw = start[YAW]
        self.t = 0.0
        self.distance = 0.0
        self._yaw_path = 0.0  # sum of sigma_yaw |v| dt: the yaw error's share of the position error
        spec = sensors.spec
        self._yaw_coefficients = (spec.gyro_noise_density**2, spec.gyro_turn_on_bias**2, spec.gyro_bias_walk**2 / 3.0)
        self.estimated = list(start)

    def estimate(self, s, omega) -> list[float]:
        """One sensor sample of the true state s and one filter step: the new estimate (state.py)."""
        gyro, accel, flow, slant = self.sensors.sample(s, (s[P], s[Q], s[R]), self._force(s, omega))
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = self._rows
        v, p, dt = self.velocity, self.position, self.dt
        # flow from {V} to the world by the estimated heading; its innovation aids the tilt
        h = math.hypot(r00, r10)
        ch, sh = r00 / h, r10 / h
        nu_x, nu_y = ch * flow[0] - sh * flow[1] - v[0], sh * flow[0] + ch * flow[1] - v[1]
        self._attitude(gyro, accel, (r00 * -nu_y + r10 * nu_x, r01 * -nu_y + r11 * nu_x, r02 * -nu_y + r12 * nu_x))
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = self._rows
        yaw = math.atan2(r10, r00)
        self.yaw += (yaw - self.yaw + math.pi) % (2.0 * math.pi) - math.pi  # continuous, like the truth
        ax, ay, az = accel
        L = self.k.velocity_bandwidth  # velocity: R_hat f blended with the flow (first order)
        v[0] += ((r00 * ax + r01 * ay + r02 * az) + L * nu_x) * dt
        v[1] += ((r10 * ax + r11 * ay + r12 * az) + L * nu_y) * dt
        p[0] += v[0] * dt
        p[1] += v[1] * dt
        wn = self.k.height_bandwidth  # height: tilt-compensated range + vertical acceleration
        e = slant * r22 - p[2]
        p[2] += (v[2] + 2.0 * wn * e) * dt
        v[2] += ((r20 * ax + r21 * ay + r22 * az) - self.g + wn * wn * e) * dt
        self.t += dt
        speed = math.hypot(v[0], v[1])
        self.distance += speed * dt
        self._yaw_path += math.sqrt(self.yaw_variance()) * speed * dt
        b = self.bias
        self.estimated = [p[0], p[1], p[2], self.yaw, math.asin(max(-1.0, min(1.0, -r20))), math.atan2(r21, r22),
                          v[0], v[1], v[2], gyro[0] - b[0], gyro[1] - b[1], gyro[2] - b[2]]
        return self.estimated

    def _attitude(self, gyro, accel, aiding) -> None:
        """Mahony's filter: the error e = a_hat x v_hat between the measured and the estimated
        gravity directions (v_hat = R_hat^T e3) corrects the gyro (kp) and its bias (ki). Velocity
        aiding: the flow innovation nu (world) turns the tilt by kv (e3 x nu), given in {B}:
        an accelerometer without rotor drag reads thrust only, and gravity alone would pull the
        estimate level whenever the vehicle accelerates."""
        w, x, y, z = self.q
        ax, ay, az = accel
        na = math.sqrt(ax * ax + ay * ay + az * az)
        ex = ey = ez = 0.0
        if na > 0.0:
            vx, vy, vz = 2.0 * (x * z - w * y), 2.0 * (y * z + w * x), w * w - x * x - y * y + z * z
            ax, ay, az = ax / na, ay / na, az / na
            ex, ey, ez = ay * vz - az * vy, az * vx - ax * vz, ax * vy - ay * vx
        k, b, dt = self.k, self.bias, self.dt
        b[0] -= k.attitude_ki * ex * dt
        b[1] -= k.attitude_ki * ey * dt
        b[2] -= k.attitude_ki * ez * dt
        kv = k.velocity_aiding
        cx = gyro[0] - b[0] + k.attitude_kp * ex + kv * aiding[0]
        cy = gyro[1] - b[1] + k.attitude_kp * ey + kv * aiding[1]
        cz = gyro[2] - b[2] + k.attitude_kp * ez + kv * aiding[2]
        h = 0.5 * dt  # q' = q (x) (0, omega) / 2
        w, x, y, z = (w - h * (x * cx + y * cy + z * cz), x + h * (w * cx + y * cz - z * cy),
                      y + h * (w * cy + z * cx - x * cz), z + h * (w * cz + x * cy - y * cx))
        n = 1.0 / math.sqrt(w * w + x * x + y * y + z * z)
        self.q = (w * n, x * n, y * n, z * n)
        self._rows = rotation_of(self.q)

    # --- the filter's own variances ------------------------------------------------------------

    def yaw_variance(self) -> float:
        """Angle random walk, turn-on bias and rate random walk integrated over the time flown:
        sigma_g^2 t + sigma_b0^2 t^2 + sigma_bw^2 t^3 / 3."""
        c1, c2, c3, t = *self._yaw_coefficients, self.t
        return t * (c1 + t * (c2 + t * c3))

    def gyro_tilt_variance(self) -> float:
        """The x/y gyro bias held off by the tilt gain k: a tilt error b / k (an upper bound when
        ki > 0)."""
        spec = self.sensors.spec
        return (spec.gyro_turn_on_bias**2 + spec.gyro_bias_walk**2 * self.t) / tilt_gain(self.k, self.g) ** 2

    def tilt_variance(self) -> float:
        """Steady state of the first-order tilt error e' = -k e + gyro noise + kp accel noise / g
        + kv flow noise, plus the accelerometer bias read as a tilt and the gyro bias's tilt."""
        spec, kp, kv, g = self.sensors.spec, self.k.attitude_kp, self.k.velocity_aiding, self.g
        white = (spec.gyro_noise_density**2 + (kp * spec.accel_noise_density / g) ** 2
                 + (kv * spec.flow_noise_density) ** 2) / (2.0 * tilt_gain(self.k, g))
        return white + (spec.accel_turn_on_bias / g) ** 2 + self.gyro_tilt_variance()

    def variances(self) -> tuple[list[float], list[float]]:
        """(pose, twist) variances, ROS order (module docstring)."""
        spec, k, g, t = self.sensors.spec, self.k, self.g, self.t
        tilt, yaw = self.tilt_variance(), self.yaw_variance()
        wn, L = k.height_bandwidth, k.velocity_bandwidth
        drift = spec.flow_bias**2 + g * g * self.gyro_tilt_variance() / (L * L)  # velocity biases, (m/s)^2
        xy = spec.flow_noise_density**2 * t + drift * t * t + (spec.flow_scale_error * self.distance) ** 2 \
            + self._yaw_path**2
        sr2, sa2 = spec.range_noise_density**2, spec.accel_noise_density**2
        z = sr2 * 5.0 * wn / 4.0 + sa2 / (4.0 * wn**3)
        speed2 = self.velocity[0] ** 2 + self.velocity[1] ** 2
        v_xy = spec.flow_noise_density**2 * L / 2.0 + sa2 / (2.0 * L) + g * g * tilt / (L * L) \
            + spec.flow_scale_error**2 * speed2 + spec.flow_bias**2
        v_z = sr2 * wn**3 / 4.0 + sa2 / (4.0 * wn)
        rate = spec.gyro_noise_density**2 / self.dt + spec.gyro_turn_on_bias**2 + spec.gyro_bias_walk**2 * t
        return [xy, xy, z, tilt, tilt, yaw], [v_xy, v_xy, v_z, rate, rate, rate]

    def covariances(self) -> tuple[np.ndarray, np.ndarray]:
        """(pose, twist) 6x6 covariances: the variances on the diagonals (the two filters' errors
        are modelled independent)."""
        return diagonal_covariances(self.variances())
