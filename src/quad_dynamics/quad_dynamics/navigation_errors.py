"""The navigation estimate against the ground truth (no ROS): yaw and lateral errors and their
normalised estimation error squared (NEES), from a bag's /odom covariances.

The lateral error is /odom's position error across the corridor the vehicle is in (the normal of
the corridor frame of the vision's latest corridor pose; the first corridor's before any): in the
first corridor, its error in the offset from the centre line (the world's x axis). In a later
corridor it carries the position error along the first that the turn turned across; the fused
filter places that corridor's centre line with the same error (a landmark of its map), so its
offset from its own centre line, ``relative_lateral``, is what it flies on: that error needs the
scene's true centre lines and the filter's map (a replay's, replay.py: the same as online).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from fisheye_camera import contract

from .bag_streams import NavigationLog

CHI2_1_BOUNDS = (0.000982, 5.024)
"""The 95 % two-sided bounds of a chi-square with one degree of freedom."""


@dataclass(frozen=True)
class NavigationErrors:
    """Per /odom stamp (``t`` s): yaw error (deg) and lateral error (m) with their NEES; the
    vision instants' mask (accepted frames)."""

    t: np.ndarray
    yaw_deg: np.ndarray
    lateral_m: np.ndarray
    nees_yaw: np.ndarray
    nees_lateral: np.ndarray
    at_vision: np.ndarray

    def summary(self) -> dict[str, float]:
        """The targets' figures: max |yaw error|, p95 |lateral error|, and per NEES its mean over the
        vision instants and the fraction of them inside the 95 % bounds."""
        # not t = 0: the start pose defines world, its error is 0 by construction (NEES 0, below the bounds)
        v = self.at_vision & (self.t > 0.0) & np.isfinite(self.nees_yaw) & np.isfinite(self.nees_lateral)
        out = {"odom_yaw_error_max_deg": float(np.max(np.abs(self.yaw_deg))),
               "odom_lateral_error_p95_m": float(np.percentile(np.abs(self.lateral_m), 95)),
               "vision_instants": int(v.sum())}
        for name, nees in (("yaw", self.nees_yaw[v]), ("lateral", self.nees_lateral[v])):
            lo, hi = CHI2_1_BOUNDS
            out[f"nees_{name}_mean"] = float(np.mean(nees)) if len(nees) else math.nan
            out[f"nees_{name}_inside"] = float(np.mean((nees >= lo) & (nees <= hi))) if len(nees) else math.nan
        return out


def relative_lateral(log: NavigationLog, errors: NavigationErrors, maps: list[tuple[int, dict[str, float]]],
                     centre_lines: dict[str, float]) -> np.ndarray:
    """At the instants of the filter's ``maps`` (stamp, landmarks): the error of /odom's offset from
    the filter's own centre line of the corridor it is in (``centre_lines``: the true ones, by
    corridor frame id; the first corridor's is 0 and no landmark)."""
    frames = log.corridor_frames
    frame_t = np.array([f[0] for f in frames], dtype=np.int64)
    out = []
    for t_ns, landmarks in maps:
        i = int(np.searchsorted(errors.t, t_ns * 1e-9 - 1e-6))
        if i >= len(errors.t) or abs(errors.t[i] - t_ns * 1e-9) > 1e-6:
            continue
        k = int(np.searchsorted(frame_t, t_ns, side="right")) - 1
        frame = frames[k][1] if k >= 0 else "corridor_+x"
        estimated = landmarks.get(f"centre:{frame}", 0.0 if frame == "corridor_+x" else None)
        if estimated is not None:
            out.append(errors.lateral_m[i] - (estimated - centre_lines.get(frame, 0.0)))
    return np.array(out)


def true_centre_lines(corridors) -> dict[str, float]:
    """corridor frame id -> the centre line's coordinate along the corridor's left normal, for
    scene corridors (start on the centre line, direction an axis)."""
    out = {}
    for c in corridors:
        d = np.asarray(c.direction, dtype=float)
        frame = f"corridor_{'+' if d.sum() > 0 else '-'}{'x' if abs(d[0]) > 0.5 else 'y'}"
        out.setdefault(frame, float(np.asarray(c.start) @ np.array([-d[1], d[0]])))
    return out


def normal_of(frame_id: str) -> np.ndarray:
    axis, sign = contract.CORRIDOR_FRAMES[frame_id]
    d = np.zeros(2)
    d[axis] = sign
    return np.array([-d[1], d[0]])


def navigation_errors(log: NavigationLog, odom: dict | None = None) -> NavigationErrors:
    """Errors of ``odom`` (stamp -> OdomRecord; default: the bag's own /odom) at the truth's stamps."""
    odom = log.odom if odom is None else odom
    index = {int(t): i for i, t in enumerate(log.truth_t)}
    stamps = np.array(sorted(t for t in odom if t in index), dtype=np.int64)
    i = np.array([index[t] for t in stamps])
    est_q = np.array([odom[t].orientation for t in stamps])
    e_rot = Rotation.from_quat(est_q) * Rotation.from_quat(log.truth_q[i]).inv()
    yaw = np.degrees(np.angle(np.exp(1j * (Rotation.from_quat(est_q).as_euler("ZYX")[:, 0]
                                            - Rotation.from_quat(log.truth_q[i]).as_euler("ZYX")[:, 0]))))
    frames = log.corridor_frames
    frame_t = np.array([f[0] for f in frames], dtype=np.int64)
    k = np.searchsorted(frame_t, stamps, side="right") - 1
    normals = np.array([normal_of(frames[j][1]) if j >= 0 else np.array([0.0, 1.0]) for j in k])
    d = np.array([odom[t].position[:2] for t in stamps]) - log.truth_position[i, :2]
    lateral = np.einsum("ij,ij->i", d, normals)
    P = np.array([odom[t].pose_cov for t in stamps])
    var_lat = np.einsum("ij,ijk,ik->i", normals, P[:, 0:2, 0:2], normals)
    e_yaw = e_rot.as_rotvec()[:, 2]
    vision_t = {m.t_ns for m in log.vision}
    at_vision = np.array([t in vision_t for t in stamps])
    with np.errstate(divide="ignore", invalid="ignore"):
        return NavigationErrors(stamps * 1e-9, yaw, lateral, e_yaw**2 / P[:, 5, 5], lateral**2 / var_lat, at_vision)
