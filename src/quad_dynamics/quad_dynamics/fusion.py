"""The fused navigation (no ROS): the ESKF of eskf.py on the IMU, flow, rangefinder and vision.

``NavigationFilter`` is the estimator that dynamics_node runs online and the replay tool runs
on a bag, through the same two calls in the same order:

- ``period(sample)``: one filter period (the odometry period, 10 ms) of averaged sensor data,
  as the bag's /imu/data, /flow/velocity and /range/down carry it: first every vision
  measurement now due, then the propagation, the flow update and the rangefinder update;
- ``vision(measurement)``: a measurement of /vp_attitude/pose_cov or /vp_attitude/corridor,
  queued. It is due ``latency_ns`` after its stamp and is fused *at its stamp*: the filter goes
  back to its state there and runs the periods since again (EKF2's delayed-fusion horizon).
  With the latency 0 (lockstep) it applies before the period after its stamp.

Measurement models (state and Jacobians: eskf.py):

- flow, in the yaw frame {V}: z = k * (Rz(yaw)^T v)_xy + b_f (scale k, bias b_f: states);
- rangefinder: the slant range z = p_z / R_22;
- vision attitude: R_world_base = (R_cam_world)^T R_cam_base, its covariance turned from the
  camera's axes to the world's; the residual Log(R_meas R^T) is the attitude error itself;
- corridor pose, in a corridor of direction d (world) and left normal n = e_z x d, for the
  camera's centre c = p + R t_cam: the lateral offset n.c - l_n and the end-wall distance
  l_e - d.c. The first corridor's centre line is the world's x axis (l_n = 0 by definition of
  ``world``); every other centre line, and every end wall, is a landmark of the map, added
  when first seen (an end wall: when sightings.py confirms it, which also says when one is
  placed again or dropped). A centre line is settled over frames by the vision itself.
  Corridors are told apart by the direction they run in. The corridor's height is not fused:
  it is /odom's own height (the vision's metric cue).
"""
from __future__ import annotations

import bisect
import math

import numpy as np

from .eskf import BG, N_CORE, P_, TH, V_, ErrorStateFilter, Nominal, ProcessNoise, log_so3, skew
from .imu import PeriodSample
from .measurements import VisionAttitude, VisionCorridor
from .navigation import rotation_of
from .params import FusionSettings, InertialSensors
from .sightings import EndWallSightings

REFERENCE_CORRIDOR = "corridor_+x"
_POSE_ROWS, _POSE_COLUMNS = np.ix_(np.r_[0:3, 6:9], np.r_[0:3, 6:9])  # /odom's x y z and attitude in P
ATTITUDE, LATERAL, END_WALL, FLOW, RANGE = "attitude", "lateral", "end_wall", "flow", "range"


def start_filter(settings: FusionSettings, spec: InertialSensors, position, q_wxyz, g: float) -> ErrorStateFilter:
    """The filter at a start position and attitude (a unit quaternion w, x, y, z: as /odom
    carries it, so that a replay starts from the very same floats): biases 0, flow scale 1;
    sigmas from the sensors' turn-on errors and the settings."""
    s = settings
    R = np.array(rotation_of(q_wxyz)).reshape(3, 3)
    nominal = Nominal(np.array(position, dtype=float), np.zeros(3), R, np.zeros(3), np.zeros(3),
                      np.ones(2), np.zeros(2), [])
    tilt = spec.accel_turn_on_bias / g
    sigma = np.concatenate([[s.initial_position_m] * 3, [s.initial_velocity_mps] * 3, [tilt, tilt, s.initial_yaw_rad],
                            [spec.gyro_turn_on_bias] * 3, [spec.accel_turn_on_bias] * 3,
                            [spec.flow_scale_error] * 2, [spec.flow_bias] * 2])
    noise = ProcessNoise(spec.gyro_noise_density, spec.accel_noise_density, spec.gyro_bias_walk,
                         s.accel_bias_walk, s.flow_scale_walk, s.flow_bias_walk)
    return ErrorStateFilter(nominal, sigma, noise, {i + 1: c for i, c in enumerate(s.gate_chi2)}, g)


def yaw_of(R: np.ndarray) -> float:
    return math.atan2(R[1, 0], R[0, 0])


class NavigationFilter:
    """The fused estimator of the module docstring, with its counters of accepted and rejected updates."""

    def __init__(self, eskf: ErrorStateFilter, spec: InertialSensors, settings: FusionSettings, period_ns: int,
                 latency_ns: int, t_cam, t0_ns: int = 0):
        self.f, self.spec, self.settings = eskf, spec, settings
        self.period_ns, self.latency_ns = period_ns, latency_ns
        self.dt = period_ns * 1e-9
        self.t_cam = np.asarray(t_cam, dtype=float)
        self.t_ns = t0_ns
        self.gyro = (0.0, 0.0, 0.0)
        self.yaw = yaw_of(eskf.x.R)  # continuous, like the truth
        self.pending: list[tuple[int, int, VisionAttitude | VisionCorridor]] = []
        flow_var, range_var = spec.flow_noise_density**2 / self.dt, spec.range_noise_density**2 / self.dt
        self._sensor_noise = np.diag([flow_var, flow_var, range_var])
        self._rate_noise = np.eye(3) * spec.gyro_noise_density**2 / self.dt
        tilt, yaw = math.sqrt(settings.vision_tilt_scale), math.sqrt(settings.vision_attitude_scale)
        self._attitude_scale = np.outer([tilt, tilt, yaw], [tilt, tilt, yaw])
        keep = max(1, math.ceil(max(settings.history_s * 1e9, latency_ns) / period_ns)) + 1
        self._keep = keep
        self.history: list[tuple[int, object, PeriodSample | None]] = [(t0_ns, eskf.snapshot(), None)]
        kinds = (ATTITUDE, LATERAL, END_WALL, FLOW, RANGE)
        self.counters = {f"{k}_{a}": 0 for k in kinds for a in ("accepted", "rejected")}
        self.counters.update(vision_too_old=0, landmarks=0, end_wall_unconfirmed=0, end_wall_resets=0,
                             end_wall_dropped=0)
        self.sightings = EndWallSightings(eskf.gate_chi2[1], settings.end_wall_reset_sightings,
                                          settings.end_wall_missed_sightings)
        self.placed: dict[str, int] = {}  # how many times each landmark was placed or dropped
        self.vision_log: list[tuple[int, str, bool]] = []  # (stamp, kind, accepted) of every vision update

    def period(self, sample: PeriodSample) -> None:
        """Fuse the due vision, then one period of sensor data ending at sample.t_ns."""
        self.apply_due()
        self._sensors(sample, count=True)
        self.history.append((sample.t_ns, self.f.snapshot(), sample))
        if len(self.history) > self._keep:
            del self.history[0]

    def vision(self, m: VisionAttitude | VisionCorridor) -> None:
        """Queue a vision measurement (fused at its stamp once due)."""
        order = 0 if isinstance(m, VisionAttitude) else 1
        bisect.insort(self.pending, (m.t_ns, order, m), key=lambda e: (e[0], e[1]))

    def apply_due(self) -> bool:
        """Fuse every queued measurement stamped at most now - latency; True if any was."""
        applied = False
        while self.pending and self.pending[0][0] + self.latency_ns <= self.t_ns:
            stamp = self.pending[0][0]
            batch = []
            while self.pending and self.pending[0][0] == stamp:
                batch.append(self.pending.pop(0)[2])
            self._at_stamp(stamp, batch)
            applied = True
        return applied

    def _sensors(self, sample: PeriodSample, count: bool) -> None:
        """Propagate over one period and fuse its flow and range (counted unless run again)."""
        self.f.propagate(sample.gyro, sample.accel, self.dt)
        self.gyro = sample.gyro
        self.t_ns = sample.t_ns
        flow, rng = self._flow_and_range(sample.flow, sample.slant)
        if count:
            self._count(FLOW, flow.accepted)
            self._count(RANGE, rng.accepted)

    def _at_stamp(self, stamp: int, batch: list) -> None:
        """Go back to the state at ``stamp``, fuse the batch, run the later periods again."""
        times = [h[0] for h in self.history]
        if stamp not in times:
            self.counters["vision_too_old"] += len(batch)
            return
        i = times.index(stamp)
        if i < len(self.history) - 1:
            self.f.restore(self.history[i][1])
        for m in batch:
            self._fuse_vision(m)
        self.history[i] = (stamp, self.f.snapshot(), self.history[i][2])
        for j in range(i + 1, len(self.history)):
            t, _, sample = self.history[j]
            self._sensors(sample, count=False)
            self.history[j] = (t, self.f.snapshot(), sample)

    def _count(self, kind: str, accepted: bool | None) -> None:
        if accepted is not None:
            self.counters[f"{kind}_{'accepted' if accepted else 'rejected'}"] += 1

    def _flow_and_range(self, flow, slant: float):
        """The flow (rows 0-1) and the slant range (row 2), gated each on its own."""
        x, n = self.f.x, self.f.n
        R, (k0, k1), v = x.R, x.k, x.v
        psi = math.atan2(R[1, 0], R[0, 0])
        c, s = math.cos(psi), math.sin(psi)
        v0, v1 = c * v[0] + s * v[1], -s * v[0] + c * v[1]
        ux, uy, uz = R[0, 2], R[1, 2], R[2, 2]
        z = x.p[2]
        H = np.zeros((3, n))
        H[0, 3], H[0, 4], H[1, 3], H[1, 4] = k0 * c, k0 * s, -k1 * s, k1 * c
        H[0, 8], H[1, 8] = k0 * v1, -k1 * v0
        H[0, 15], H[1, 16], H[0, 17], H[1, 18] = v0, v1, 1.0, 1.0
        H[2, 2], H[2, 6], H[2, 7] = 1.0 / uz, -z * uy / uz**2, z * ux / uz**2
        h = np.array([k0 * v0 + x.fb[0], k1 * v1 + x.fb[1], z / uz])
        var = self._sensor_noise
        return self.f.update(np.array([flow[0], flow[1], slant]) - h, H, var, blocks=(2, 1))

    def _fuse_vision(self, m: VisionAttitude | VisionCorridor) -> None:
        if isinstance(m, VisionAttitude):
            H = np.zeros((3, self.f.n))
            H[:, TH] = np.eye(3)
            r = log_so3(m.R_world_base @ self.f.x.R.T)
            ok = self.f.update(r, H, m.cov_world * self._attitude_scale)[0].accepted
            self._count(ATTITUDE, ok)
            self.vision_log.append((m.t_ns, ATTITUDE, ok))
            return
        d, end = np.array([m.direction[0], m.direction[1], 0.0]), f"end:{m.corridor}"
        if math.isfinite(m.lateral) and m.lateral_var >= 0.0:
            ok = self._corridor_line(LATERAL, np.array([-d[1], d[0], 0.0]), m.lateral,
                                     m.lateral_var * self.settings.vision_corridor_scale,
                                     None if m.corridor == REFERENCE_CORRIDOR else f"centre:{m.corridor}", -1.0)
            self.vision_log.append((m.t_ns, LATERAL, ok))
        if math.isfinite(m.end) and m.end_var >= 0.0:
            ok = self._corridor_line(END_WALL, -d, m.end, m.end_var * self.settings.vision_end_wall_scale, end, 1.0)
            self.vision_log.append((m.t_ns, END_WALL, ok))
        elif self.f.index(end) is not None and self._sure_range(-d, end) and self.sightings.missed(end):
            self.f.remove_landmark(end)
            self.placed[end] += 1
            self.counters["end_wall_dropped"] += 1

    def _sure_range(self, a: np.ndarray, landmark: str) -> bool:
        near, far = self.settings.end_wall_sure_m
        return near <= self._line(a, landmark, 1.0)[0] <= far

    def _corridor_line(self, kind: str, a: np.ndarray, z: float, var: float, landmark: str | None,
                       sign: float) -> bool:
        """Fuse z = a.c + sign l (c the camera's centre, l the landmark, or 0 without one); a
        landmark not in the map yet is added from z instead. True if fused or added."""
        h, H, J = self._line(a, landmark, sign)
        i = self.f.index(landmark) if landmark else None
        value = (z - h) * sign + (self.f.x.landmarks[i - N_CORE] if i is not None else 0.0)
        value_var = var + J @ self.f.P[:N_CORE, :N_CORE] @ J  # the landmark this sighting alone places
        if landmark and i is None:
            if kind == END_WALL and not self.sightings.confirmed(landmark, (value, value_var)):
                self.counters["end_wall_unconfirmed"] += 1
                return False
            self._place(landmark, value, -sign * J, var)
            self.counters["landmarks"] += 1
            return True
        ok = self.f.update([z - h], H, np.array([[var]]))[0].accepted
        self._count(kind, ok)
        if kind == END_WALL and self.sightings.disputed(landmark, ok, (value, value_var)):
            self.f.remove_landmark(landmark)
            self._place(landmark, value, -sign * J, var)
            self.counters["end_wall_resets"] += 1
        return ok

    def _place(self, landmark: str, value: float, J_core: np.ndarray, var: float) -> None:
        self.f.add_landmark(landmark, value, J_core, var)
        self.placed[landmark] = self.placed.get(landmark, 0) + 1

    def _line(self, a: np.ndarray, landmark: str | None, sign: float) -> tuple[float, np.ndarray, np.ndarray]:
        """h = a.c + sign l at the nominal state, its Jacobian H (1 x n; without the landmark's entry
        if it is not in the map) and the core part J of it."""
        x = self.f.x
        Rt = x.R @ self.t_cam
        J = np.zeros(N_CORE)
        J[P_] = a
        J[TH] = -a @ skew(Rt)
        h = float(a @ (x.p + Rt))
        H = np.zeros((1, self.f.n))
        H[0, :N_CORE] = J
        i = self.f.index(landmark) if landmark else None
        if i is not None:
            H[0, i] = sign
            h += sign * x.landmarks[i - N_CORE]
        return h, H, J

    def camera_centre(self) -> np.ndarray:
        """The camera's centre c = p + R t_cam at the nominal state (world)."""
        x = self.f.x
        return x.p + x.R @ self.t_cam

    def corridor_pose(self, corridor: str, direction: tuple[float, float],
                      camera: np.ndarray | None = None) -> tuple[float, float, float, float]:
        """The filter's own corridor pose in a corridor of its map: (lateral offset, its variance,
        end-wall distance, its variance) of the camera, as the vision's corridor pose defines them;
        NaN and -1 for what the map does not hold. ``camera``: the camera centre to measure from
        (default the filter's own): the map's landmarks are placed relative to it, so that a pose
        paired with an earlier /odom places the present map's centre line and end wall."""
        d = np.array([direction[0], direction[1], 0.0])
        shift = np.zeros(3) if camera is None else np.asarray(camera, dtype=float) - self.camera_centre()
        out = []
        for a, landmark, sign in ((np.array([-d[1], d[0], 0.0]), None if corridor == REFERENCE_CORRIDOR
                                   else f"centre:{corridor}", -1.0), (-d, f"end:{corridor}", 1.0)):
            if landmark and self.f.index(landmark) is None:
                out += [math.nan, -1.0]
                continue
            h, H, _ = self._line(a, landmark, sign)
            out += [h + float(a @ shift), float(H[0] @ self.f.P @ H[0])]
        return out[0], out[1], out[2], out[3]

    def odometry(self) -> tuple[list[float], np.ndarray, np.ndarray]:
        """(state list of state.py, pose covariance 6x6 in ROS order x y z roll pitch yaw about the
        world's axes, twist covariance 6x6 in base_link) at the filter's time."""
        return (self.state(), *self.covariances())

    def covariances(self) -> tuple[np.ndarray, np.ndarray]:
        """(pose, twist) covariances of ``odometry``."""
        R, P = self.f.x.R, self.f.P
        pose = P[_POSE_ROWS, _POSE_COLUMNS]
        twist = np.zeros((6, 6))
        twist[:3, :3] = R.T @ P[V_, V_] @ R
        twist[3:, 3:] = P[BG, BG] + self._rate_noise
        return pose, twist

    def state(self) -> list[float]:
        """The nominal state as a state.py list (rates: the last gyro mean less its bias; yaw
        continuous across +-pi)."""
        x = self.f.x
        R, w = x.R, np.asarray(self.gyro) - x.bg
        yaw = yaw_of(R)
        self.yaw = yaw + 2.0 * math.pi * round((self.yaw - yaw) / (2.0 * math.pi))
        state = [*x.p, self.yaw, math.asin(max(-1.0, min(1.0, -R[2, 0]))), math.atan2(R[2, 1], R[2, 2]), *x.v, *w]
        return [float(v) for v in state]

    def landmarks(self) -> dict[str, float]:
        """The map: 'end:<corridor frame>' (the end wall's coordinate along the corridor's
        direction) and 'centre:<corridor frame>' (the centre line's along its left normal), m."""
        return dict(zip(self.f.names, self.f.x.landmarks))

