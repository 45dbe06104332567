"""The fused navigation on the vehicle's flight computer (no ROS): what the controller flies on.

The sensors (imu.py) are sampled at the physics rate and averaged over the filter's period (the
odometry period): those means are the period's ``PeriodSample``, the filter's input online and
the bag's /imu/data, /flow/velocity and /range/down. The ESKF (fusion.NavigationFilter) runs
once per period. Between its periods an output predictor (as EKF2's) integrates the raw gyro
and accelerometer, less the filter's biases, from the filter's last state, so the controller
gets a fresh attitude and rate at every physics step; at each period's end it is reset to the
filter's state, which is what /odom carries.

The setpoint is placed in the filter's map (the planner puts it on the centre line of
/navigation/corridor), and the map moves under it: the first corridor's length is known only
through the flow's scale, so when the filter learns that scale better (the vehicle accelerates
down the next corridor), it moves the vehicle and every landmark along the first corridor
together, by up to 0.2 m in a second. A setpoint left where it was would move the vehicle by
as much against the walls. So a setpoint is anchored: the controller flies it shifted by how far
the centre line and the end wall of its corridor moved since it came (``setpoint_shift``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .fusion import NavigationFilter, start_filter
from .imu import PeriodSample, Sensors
from .measurements import VisionAttitude, VisionCorridor
from .model import quaternion
from .navigation import level_at_rest, rotation_of
from .params import FusionSettings
from .state import EULER, POSITION, YAW, P, Q, R


@dataclass(frozen=True)
class FusionOptions:
    """How the flight computer runs the filter: its settings, its period in physics steps, the
    vision's latency (ns) and the camera's centre in base_link (m)."""

    settings: FusionSettings
    period_steps: int
    latency_ns: int
    t_cam: tuple[float, float, float]


def quaternion_of(R: np.ndarray) -> tuple[float, float, float, float]:
    """(w, x, y, z) of a rotation matrix (Shepperd: from its largest diagonal term)."""
    t = R[0, 0] + R[1, 1] + R[2, 2]
    if t > 0.0:
        s = 2.0 * math.sqrt(1.0 + t)
        q = (0.25 * s, (R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s)
    elif R[0, 0] > R[1, 1] and R[0, 0] > R[2, 2]:
        s = 2.0 * math.sqrt(1.0 + R[0, 0] - R[1, 1] - R[2, 2])
        q = ((R[2, 1] - R[1, 2]) / s, 0.25 * s, (R[0, 1] + R[1, 0]) / s, (R[0, 2] + R[2, 0]) / s)
    elif R[1, 1] > R[2, 2]:
        s = 2.0 * math.sqrt(1.0 + R[1, 1] - R[0, 0] - R[2, 2])
        q = ((R[0, 2] - R[2, 0]) / s, (R[0, 1] + R[1, 0]) / s, 0.25 * s, (R[1, 2] + R[2, 1]) / s)
    else:
        s = 2.0 * math.sqrt(1.0 + R[2, 2] - R[0, 0] - R[1, 1])
        q = ((R[1, 0] - R[0, 1]) / s, (R[0, 2] + R[2, 0]) / s, (R[1, 2] + R[2, 1]) / s, 0.25 * s)
    return tuple(float(v) for v in q)


class FusedNavigation:
    """Sensors + NavigationFilter + output predictor, stepped like navigation.InertialNavigation."""

    def __init__(self, sensors: Sensors, options: FusionOptions, specific_force, g: float, dt: float, start) -> None:
        self.sensors, self.options, self._force, self.g, self.dt = sensors, options, specific_force, g, dt
        period_ns = round(dt * 1e9) * options.period_steps
        begin = level_at_rest(start, sensors, g)
        x, y, z, w = quaternion(*begin[EULER])
        self.start = (*begin[POSITION], w, x, y, z)  # the filter's start: position, attitude (w, x, y, z)
        eskf = start_filter(options.settings, sensors.spec, begin[POSITION], (w, x, y, z), g)
        self.filter = NavigationFilter(eskf, sensors.spec, options.settings, period_ns, options.latency_ns,
                                       options.t_cam)
        self.samples: list[PeriodSample] = []  # the periods since the node last took them
        self.setpoint_shift = (0.0, 0.0)  # how far the anchored setpoint's corridor moved (x, y, world), m
        self._anchor: tuple[tuple[str, str], tuple[float, float], list[float], list[int]] | None = None
        self._i = 0
        self._reset()

    def anchor_setpoint(self, corridor: str, direction: tuple[float, float]) -> None:
        """Tie the setpoint given now to the map as it stands: to the centre line and the end wall of
        ``corridor`` (its direction in the world), those of them the map holds."""
        names = (f"centre:{corridor}", f"end:{corridor}")
        self._anchor = (names, direction, self._landmarks(names), self._placements(names))
        self.setpoint_shift = (0.0, 0.0)

    def _placements(self, names: tuple[str, str]) -> list[int]:
        return [self.filter.placed.get(name, 0) for name in names]

    def _landmarks(self, names: tuple[str, str]) -> list[float]:
        """The map's values of these landmarks (NaN for one it lacks)."""
        landmarks = self.filter.landmarks()
        return [float(landmarks.get(name, math.nan)) for name in names]

    def _shift_setpoint(self) -> None:
        """The anchored setpoint's shift: the centre line's move along the corridor's left normal, the
        end wall's along its direction (a landmark the map lacked at the anchor, or has placed again
        since, from other sightings, moves nothing)."""
        if self._anchor is None:
            return
        names, (dx, dy), before, placed = self._anchor
        same = [a == b for a, b in zip(placed, self._placements(names))]
        across, along = (b - a if math.isfinite(a) and k else 0.0
                         for a, b, k in zip(before, self._landmarks(names), same))
        self.setpoint_shift = (-dy * across + dx * along, dx * across + dy * along)

    def vision(self, m: VisionAttitude | VisionCorridor) -> None:
        self.filter.vision(m)

    def fuse_due_vision(self) -> None:
        """At a period's end (a vision instant's hold): fuse the vision now due, as the next
        period would first, and put the predictor on the result."""
        if self._i == 0 and self.filter.pending and self.filter.apply_due():
            self._reset()
            self._shift_setpoint()

    def corridor_pose(self, corridor: str, direction: tuple[float, float], camera: np.ndarray
                      ) -> tuple[tuple[float, float, float, float], tuple[float, float]]:
        """With the vision due now fused: the filter's corridor pose measured from ``camera``
        (fusion.NavigationFilter.corridor_pose), and the camera's height with its variance."""
        self.fuse_due_vision()
        return self.filter.corridor_pose(corridor, direction, camera), (float(camera[2]), float(self.filter.f.P[2, 2]))

    def estimate(self, s, omega) -> list[float]:
        """One sensor sample of the true state s, one predictor step, and the filter at the period's end."""
        self.fuse_due_vision()
        gyro, accel, _, _ = self.sensors.sample(s, (s[P], s[Q], s[R]), self._force(s, omega))
        self._predict(gyro, accel)
        self._i += 1
        if self._i == self.options.period_steps:
            sample = self.sensors.take_mean(self.filter.t_ns + self.filter.period_ns)
            self.filter.period(sample)
            self.samples.append(sample)
            self._i = 0
            self._reset()
            self._shift_setpoint()
        return self.estimated

    def _reset(self) -> None:
        """The predictor at the filter's state."""
        x = self.filter.f.x
        state = self.filter.state()
        self.yaw = state[YAW]
        self.estimated = state
        self.p, self.v = list(state[0:3]), list(state[6:9])
        self.bg, self.ba = [float(b) for b in x.bg], [float(b) for b in x.ba]
        self.q = quaternion_of(x.R)

    def _continue_yaw(self, state: list[float]) -> None:
        """Keep yaw continuous (like the truth) across +-pi."""
        self.yaw += (state[3] - self.yaw + math.pi) % (2.0 * math.pi) - math.pi
        state[3] = self.yaw

    def _predict(self, gyro, accel) -> None:
        dt, bg, ba = self.dt, self.bg, self.ba
        cx, cy, cz = gyro[0] - bg[0], gyro[1] - bg[1], gyro[2] - bg[2]
        w, x, y, z = self.q
        h = 0.5 * dt
        w, x, y, z = (w - h * (x * cx + y * cy + z * cz), x + h * (w * cx + y * cz - z * cy),
                      y + h * (w * cy + z * cx - x * cz), z + h * (w * cz + x * cy - y * cx))
        n = 1.0 / math.sqrt(w * w + x * x + y * y + z * z)
        self.q = (w * n, x * n, y * n, z * n)
        r00, r01, r02, r10, r11, r12, r20, r21, r22 = rotation_of(self.q)
        fx, fy, fz = accel[0] - ba[0], accel[1] - ba[1], accel[2] - ba[2]
        v, p = self.v, self.p
        v[0] += (r00 * fx + r01 * fy + r02 * fz) * dt
        v[1] += (r10 * fx + r11 * fy + r12 * fz) * dt
        v[2] += (r20 * fx + r21 * fy + r22 * fz - self.g) * dt
        p[0] += v[0] * dt
        p[1] += v[1] * dt
        p[2] += v[2] * dt
        state = [p[0], p[1], p[2], math.atan2(r10, r00), math.asin(max(-1.0, min(1.0, -r20))), math.atan2(r21, r22),
                 v[0], v[1], v[2], cx, cy, cz]
        self._continue_yaw(state)
        self.estimated = state

    def covariances(self) -> tuple[np.ndarray, np.ndarray]:
        """(pose, twist) 6x6 covariances of /odom: the filter's own (fusion.NavigationFilter.odometry)."""
        return self.filter.covariances()
