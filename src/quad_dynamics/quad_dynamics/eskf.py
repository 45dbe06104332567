"""An error-state Kalman filter (ESKF) of the vehicle and the corridors it has seen (no ROS).

Nominal state: position p and velocity v (world), attitude R = R_world_base, gyro and
accelerometer biases, the flow sensor's scale factors and biases (two each, in the yaw frame
{V}), and the map: scalar landmarks (a corridor's end wall, a later corridor's centre line).
Error state (``ERR``): dp, dv, dtheta (a rotation about the world's axes, R_true = Exp(dtheta) R),
dbg, dba, dk, dfb, then one entry per landmark. As in J. Sola, "Quaternion kinematics for the
error-state Kalman filter" (2017), §5-7 (global error), and PX4's EKF2:

- ``propagate``: the nominal state on one (averaged) IMU sample, the covariance by
  F P F^T + Q with F = I + A dt (first order) over the filter's period;
- ``update``: one measurement (its residual, Jacobian and covariance), gated by the innovation's
  squared Mahalanobis distance, the covariance (I - K H) P (symmetrised), injection into the nominal state and the
  reset of the attitude error;
- ``add_landmark``: state augmentation with a landmark's value and its covariance with
  everything else, from the first measurement of it; ``remove_landmark``: its marginalisation
  (its row and column of P dropped), for a landmark placed again from new measurements.

The measurement models (flow, rangefinder, the vision's attitude and corridor pose) are in
fusion.py; this module knows only states, Jacobians and covariances.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

P_, V_, TH, BG, BA, FK, FB = (slice(0, 3), slice(3, 6), slice(6, 9), slice(9, 12), slice(12, 15),
                              slice(15, 17), slice(17, 19))
N_CORE = 19
_CORE_DIAGONAL = (np.arange(N_CORE), np.arange(N_CORE))
_I3 = np.eye(3)
GRAVITY = 9.81


def skew(w) -> np.ndarray:
    """[w]x: skew(w) @ u == w x u."""
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def exp_so3(w) -> np.ndarray:
    """Rodrigues: the rotation matrix of the rotation vector w, I + s K + c K^2 (K = [w]x), in
    floats (it runs twice a filter period)."""
    x, y, z = float(w[0]), float(w[1]), float(w[2])
    xx, yy, zz = x * x, y * y, z * z
    a2 = xx + yy + zz
    a = math.sqrt(a2)
    if a < 1e-9:
        s, c = 1.0, 0.0
    else:
        s, c = math.sin(a) / a, (1.0 - math.cos(a)) / a2
    xy, xz, yz = c * x * y, c * x * z, c * y * z
    return np.array([[1.0 - c * (yy + zz), xy - s * z, xz + s * y],
                     [xy + s * z, 1.0 - c * (xx + zz), yz - s * x],
                     [xz - s * y, yz + s * x, 1.0 - c * (xx + yy)]])


def log_so3(R: np.ndarray) -> np.ndarray:
    """The rotation vector of the rotation matrix R (angle below pi)."""
    c = max(-1.0, min(1.0, 0.5 * (R[0, 0] + R[1, 1] + R[2, 2] - 1.0)))
    a = math.acos(c)
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return 0.5 * v if a < 1e-9 else v * (a / (2.0 * math.sin(a)))


def inverse(S: np.ndarray) -> np.ndarray:
    """The inverse of a small symmetric positive-definite matrix: 1x1 to 3x3 in closed form (the
    update's innovation covariance; numpy's general solver costs more than the filter's period)."""
    n = S.shape[0]
    if n == 1:
        return 1.0 / S
    if n == 2:
        a, b, d = S[0, 0], S[0, 1], S[1, 1]
        return np.array([[d, -b], [-b, a]]) / (a * d - b * b)
    if n == 3:
        a, b, c, d, e, f = S[0, 0], S[0, 1], S[0, 2], S[1, 1], S[1, 2], S[2, 2]
        A, B, C = d * f - e * e, c * e - b * f, b * e - c * d
        det = a * A + b * B + c * C
        return np.array([[A, B, C], [B, a * f - c * c, b * c - a * e], [C, b * c - a * e, a * d - b * b]]) / det
    return np.linalg.inv(S)


@dataclass(frozen=True)
class ProcessNoise:
    """Continuous-time densities of the random inputs: white noise of the IMU, random walks of
    the biases and of the flow's errors (per sqrt(Hz))."""

    gyro: float
    accel: float
    gyro_bias_walk: float
    accel_bias_walk: float
    flow_scale_walk: float
    flow_bias_walk: float


@dataclass
class Nominal:
    """The nominal state; ``landmarks`` holds the map's values, in the order of their error entries."""

    p: np.ndarray
    v: np.ndarray
    R: np.ndarray
    bg: np.ndarray
    ba: np.ndarray
    k: np.ndarray
    fb: np.ndarray
    landmarks: list[float]

    def copy(self) -> Nominal:
        return Nominal(self.p.copy(), self.v.copy(), self.R.copy(), self.bg.copy(), self.ba.copy(),
                       self.k.copy(), self.fb.copy(), list(self.landmarks))


@dataclass(frozen=True)
class Outcome:
    """One update: accepted or rejected by the gate, and its squared Mahalanobis distance."""

    accepted: bool
    chi2: float


class ErrorStateFilter:
    """The ESKF (module docstring). ``gate_chi2[d]`` is the gate of a d-dimensional measurement."""

    def __init__(self, nominal: Nominal, sigma0: np.ndarray, noise: ProcessNoise, gate_chi2: dict[int, float],
                 g: float = GRAVITY):
        self.x = nominal
        self.P = np.diag(np.asarray(sigma0, dtype=float) ** 2)
        self.noise, self.gate_chi2, self.g = noise, gate_chi2, g
        self._gravity = np.array([0.0, 0.0, g])
        self.names: list[str] = []  # the landmarks, in the order of their error entries
        self._q_dt, self._q = None, np.zeros(N_CORE)

    @property
    def n(self) -> int:
        return self.P.shape[0]

    def index(self, landmark: str) -> int | None:
        """The error entry of a landmark, or None if it is not in the map yet."""
        return N_CORE + self.names.index(landmark) if landmark in self.names else None

    def propagate(self, gyro, accel, dt: float) -> None:
        """The nominal state and the covariance over dt on the mean gyro rate and specific force."""
        x = self.x
        w = np.asarray(gyro, dtype=float) - x.bg
        f = np.asarray(accel, dtype=float) - x.ba
        R = x.R
        Rf = R @ f
        a = Rf - self._gravity
        x.p = x.p + x.v * dt + 0.5 * a * dt * dt
        x.v = x.v + a * dt
        x.R = R @ exp_so3(w * dt)
        # F = I + A dt, A non-zero in the rows of dp, dv and dtheta only: F P F^T by those rows
        A = np.zeros((9, self.n))
        A[0, 3] = A[1, 4] = A[2, 5] = dt
        A[3:6, TH] = skew(Rf * -dt)
        A[3:6, BA] = A[6:9, BG] = R * -dt
        FP = self.P.copy()
        FP[0:9] += A @ self.P
        FP[:, 0:9] += FP @ A.T
        FP[_CORE_DIAGONAL] += self._walks(dt)
        self.P = FP

    def _walks(self, dt: float) -> np.ndarray:
        """Q's diagonal over dt for the core error state (landmarks: constant)."""
        if self._q_dt != dt:
            q = self.noise
            self._q = np.concatenate([[0.0] * 3, [q.accel**2 * dt] * 3, [q.gyro**2 * dt] * 3,
                                      [q.gyro_bias_walk**2 * dt] * 3, [q.accel_bias_walk**2 * dt] * 3,
                                      [q.flow_scale_walk**2 * dt] * 2, [q.flow_bias_walk**2 * dt] * 2])
            self._q_dt = dt
        return self._q

    def update(self, r, H: np.ndarray, Rm: np.ndarray, blocks: tuple[int, ...] | None = None) -> list[Outcome]:
        """Fuse measurements with residual r = z - h(x), Jacobian H (d x n) and covariance Rm.
        ``blocks`` splits the d rows into independent measurements of those sizes (default: one);
        each is fused if its squared Mahalanobis distance r_b^T S_b^-1 r_b is within the gate of
        its dimension, all that pass in one update. One Outcome per block."""
        r = np.atleast_1d(np.asarray(r, dtype=float))
        PHt = self.P @ H.T
        S = H @ PHt + Rm
        outcomes, keep, i = [], [], 0
        for size in blocks or (len(r),):
            b = slice(i, i + size)
            if size == 1:
                chi2 = r[i] * r[i] / S[i, i] if S[i, i] > 0.0 else math.inf
            elif size == 2:
                a, c, d = S[i, i], S[i, i + 1], S[i + 1, i + 1]
                det = a * d - c * c
                e, f = r[i], r[i + 1]
                chi2 = (d * e * e - 2.0 * c * e * f + a * f * f) / det if det > 0.0 else math.inf
            else:
                try:
                    chi2 = float(r[b] @ np.linalg.solve(S[b, b], r[b]))
                except np.linalg.LinAlgError:
                    chi2 = math.inf
            ok = math.isfinite(chi2) and chi2 <= self.gate_chi2[size]
            outcomes.append(Outcome(ok, chi2))
            if ok:
                keep.extend(range(i, i + size))
            i += size
        if not keep:
            return outcomes
        if len(keep) < len(r):
            r, PHt, S = r[keep], PHt[:, keep], S[np.ix_(keep, keep)]
        K = PHt @ inverse(S)
        P = self.P - K @ PHt.T  # (I - K H) P, symmetrised
        self.P = 0.5 * (P + P.T)
        self.inject(K @ r)
        return outcomes

    def inject(self, dx: np.ndarray) -> None:
        """Add the error estimate to the nominal state and reset it (Sola §7.2: the attitude
        error's reset Jacobian G = I - [dtheta / 2]x)."""
        x = self.x
        x.p += dx[P_]
        x.v += dx[V_]
        x.R = exp_so3(dx[TH]) @ x.R
        x.bg += dx[BG]
        x.ba += dx[BA]
        x.k += dx[FK]
        x.fb += dx[FB]
        for i in range(len(x.landmarks)):
            x.landmarks[i] += float(dx[N_CORE + i])
        G = _I3 - skew(0.5 * dx[TH])
        P = self.P
        P[TH, :] = G @ P[TH, :]
        P[:, TH] = P[:, TH] @ G.T

    def add_landmark(self, name: str, value: float, J_core: np.ndarray, variance: float) -> None:
        """A new landmark of the given value, whose error is J_core dx_core + noise (variance): its
        variance J P J^T + variance and its covariance P J with everything already estimated."""
        H = np.zeros(self.n)
        H[:N_CORE] = J_core
        PH = self.P @ H
        n = self.n
        P = np.zeros((n + 1, n + 1))
        P[:n, :n] = self.P
        P[:n, n] = P[n, :n] = PH
        P[n, n] = H @ PH + variance
        self.P = P
        self.names.append(name)
        self.x.landmarks.append(float(value))

    def remove_landmark(self, name: str) -> None:
        """Marginalise a landmark out: its entries of the state and of P go, the rest is kept."""
        i = N_CORE + self.names.index(name)
        keep = np.r_[0:i, i + 1:self.n]
        self.P = self.P[np.ix_(keep, keep)]
        del self.names[i - N_CORE]
        del self.x.landmarks[i - N_CORE]

    def snapshot(self) -> tuple[Nominal, np.ndarray, list[str]]:
        return self.x.copy(), self.P.copy(), list(self.names)

    def restore(self, snap: tuple[Nominal, np.ndarray, list[str]]) -> None:
        x, P, names = snap
        self.x, self.P, self.names = x.copy(), P.copy(), list(names)
