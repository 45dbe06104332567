"""The corridor pose and the vision turn in a run's summary and errors.png (no ROS).

/vp_attitude/corridor (docs/INTERFACES.md, "Corridor pose") against ground truth at the
same stamps, and where the planner turned and stopped against where the range rule of the
seed (§5.3) would have: the first vision instant at which the true distance to the end
wall, along the corridor's axis, is under the planner's turn (stop) distance.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

from corridor_bringup.run_data import RunData
from corridor_world.scene import Scene
from fisheye_camera import contract
from fisheye_camera.mount import p_world_cam

END_ERROR_RANGE_M = 6.0
"""m: ``end_distance_error_median_pct`` is taken over the frames whose true end-wall distance is
under this (README, summary.json)."""


@dataclass
class CorridorRun:
    """The corridor poses of a run and the planner's phase at each vision instant."""

    t: np.ndarray            # (K,) stamps, s
    axis: np.ndarray         # (K, 2) world axis and sign of the corridor frame's x
    values: np.ndarray       # (K, 3) end, lateral, height (NaN unseen)
    phase_t: np.ndarray      # (P,) planner status stamps, s
    phase: list[str]         # (P,) planner phase at each


def read_corridor(bag: Path) -> CorridorRun:
    """/vp_attitude/corridor and the planner's status from a run bag."""
    rows, phases = [], []
    with AnyReader([Path(bag)], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        wanted = [c for c in reader.connections if c.topic in (contract.VP_CORRIDOR, contract.DIAGNOSTICS)]
        for conn, _, raw in reader.messages(connections=wanted):
            msg = reader.deserialize(raw, conn.msgtype)
            t = contract.to_ns(msg.header.stamp.sec, msg.header.stamp.nanosec) / 1e9
            if conn.topic == contract.VP_CORRIDOR:
                axis, sign = contract.CORRIDOR_FRAMES.get(msg.header.frame_id, (-1, 0.0))
                p, cov = msg.pose.pose.position, msg.pose.covariance
                seen = [cov[i] >= 0.0 for i in (contract.CORRIDOR_END, contract.CORRIDOR_LATERAL,
                                                 contract.CORRIDOR_HEIGHT)]
                vals = [v if s else math.nan for v, s in zip((p.x, p.y, p.z), seen)]
                rows.append((t, axis, sign, *vals))
            else:
                phases += [(t, {kv.key: kv.value for kv in s.values}.get("phase", "")) for s in msg.status
                           if s.name == contract.PLANNER_STATUS]
    a = np.array(rows, dtype=float).reshape(-1, 6)
    return CorridorRun(a[:, 0], a[:, 1:3], a[:, 3:6], np.array([t for t, _ in phases]), [p for _, p in phases])


def _truth_at(run: RunData, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Ground-truth camera positions at stamps t (those found), and the found mask."""
    idx = np.searchsorted(run.t, t)
    ok = (idx < len(run.t)) & (np.abs(run.t[np.minimum(idx, len(run.t) - 1)] - t) < 1e-6)
    cams = np.array([p_world_cam(run.R_world_base[i], run.position[i]) for i in idx[ok]]).reshape(-1, 3)
    return cams, ok


def corridor_of(scene: Scene, axis: int, sign: float) -> int | None:
    """The scene corridor whose direction is the world axis `axis` with `sign`."""
    for i, c in enumerate(scene.corridors):
        if abs(c.direction[int(axis)] - sign) < 1e-9:
            return i
    return None


def corridor_errors(cr: CorridorRun, run: RunData, scene: Scene) -> tuple[np.ndarray, np.ndarray]:
    """(stamps, (K, 4) errors): end-wall distance error in % of the true distance (NaN beyond
    END_ERROR_RANGE_M), lateral error m, height error m, and the true end distance m."""
    cams, ok = _truth_at(run, cr.t)
    out = np.full((int(ok.sum()), 4), np.nan)
    for k, (cam, (axis, sign), (end, lat, h)) in enumerate(zip(cams, cr.axis[ok], cr.values[ok])):
        i = corridor_of(scene, axis, sign) if axis >= 0 else None
        if i is None:
            continue
        c = scene.corridors[i]
        a, b = (cam[:2] - c.start) @ c.direction, (cam[:2] - c.start) @ c.perp
        true_end = c.length - a
        out[k] = (100.0 * (end - true_end) / true_end if true_end < END_ERROR_RANGE_M else np.nan,
                  lat - b, h - cam[2], true_end)
    return cr.t[ok], out


def _rule_instant(run: RunData, scene: Scene, t: np.ndarray, corridor: int, distance: float) -> float | None:
    """The first of the instants t at which the true distance ahead to the end wall of
    `corridor`, along its axis, is under `distance` (the range rule); in a corridor after a
    turn, once past the junction (before it, the ray along the new axis meets the old wall)."""
    cams, ok = _truth_at(run, t)
    c = scene.corridors[corridor]
    heading = math.atan2(c.direction[1], c.direction[0])
    for tk, cam in zip(t[ok], cams):
        past = corridor == 0 or (cam[:2] - c.start) @ c.direction >= scene.width / 2.0
        if past and scene.inside(cam[:2]) and scene.range_along(cam[:2], heading) < distance:
            return float(tk)
    return None


def _position_at(run: RunData, t: float) -> np.ndarray:
    return run.position[min(int(np.searchsorted(run.t, t)), len(run.t) - 1), :2]


def turn_and_stop_errors(cr: CorridorRun, run: RunData, scene: Scene) -> tuple[float | None, float | None]:
    """Distances (m, ground truth) from the planner's turn and stop to the range rule's."""
    turn_d = float(run.planner.get("turn_distance_m", 2.5))
    stop_d = float(run.planner.get("stop_distance_m", 2.5))
    phases = np.array(cr.phase)
    turned = cr.phase_t[phases != "first_corridor"] if len(phases) else np.zeros(0)
    stopped = cr.phase_t[phases == "complete"] if len(phases) else np.zeros(0)
    instants = np.unique(cr.phase_t)
    turn_error = stop_error = None
    if scene.turn and len(turned):
        rule = _rule_instant(run, scene, instants, 0, turn_d)
        if rule is not None:
            turn_error = float(np.linalg.norm(_position_at(run, turned[0]) - _position_at(run, rule)))
    if len(stopped):
        last = len(scene.corridors) - 1
        after = instants[instants >= turned[0]] if len(turned) else instants
        rule = _rule_instant(run, scene, after, last, stop_d)
        if rule is not None:
            stop_error = float(np.linalg.norm(run.position[-1, :2] - _position_at(run, rule)))
    return turn_error, stop_error


def corridor_summary(bag: Path, run: RunData, scene: Scene) -> tuple[dict, tuple[np.ndarray, np.ndarray]]:
    """The summary.json keys of the corridor pose and the turn, and the errors for the plot."""
    cr = read_corridor(bag)
    t, err = corridor_errors(cr, run, scene)
    turn_error, stop_error = turn_and_stop_errors(cr, run, scene)

    def percentile(col: int, q: float = 50.0) -> float | None:
        v = err[:, col][np.isfinite(err[:, col])] if len(err) else np.zeros(0)
        return float(np.percentile(np.abs(v), q)) if len(v) else None

    keys = {
        "lateral_estimate_error_median_m": percentile(1),
        "lateral_estimate_error_p95_m": percentile(1, 95.0),
        "height_estimate_error_median_m": percentile(2),
        "end_distance_error_median_pct": percentile(0),
        "turn_trigger": run.planner.get("turn_trigger"),
        "lateral_source": run.planner.get("lateral_source"),
        "turn_error_m": turn_error,
        "stop_error_m": stop_error,
    }
    return keys, (t, err)


def plot_corridor_errors(ax, t: np.ndarray, err: np.ndarray) -> None:
    """errors.png's corridor-pose panel: lateral and height errors (cm), end-wall error (%)."""
    if len(t):
        ax.plot(t, 100.0 * err[:, 1], "b.-", label="lateral offset error [cm]")
        ax.plot(t, 100.0 * err[:, 2], "g.-", label="height error [cm]")
        ax.plot(t, err[:, 0], "r.-", label=f"end-wall distance error [%] (< {END_ERROR_RANGE_M:g} m)")
    ax.set_ylabel("corridor pose error")
    ax.legend(loc="best", fontsize=8)
