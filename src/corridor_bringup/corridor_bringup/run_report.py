"""A recorded run's summary.json, trajectory.png and errors.png, from its bag alone (no ROS)."""
from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from corridor_bringup.corridor_report import corridor_summary
from corridor_bringup.run_data import RunData, read_run
from corridor_bringup.run_plots import plot_errors, plot_trajectory
from corridor_world.scene import Scene, load_scene
from fisheye_camera.mount import R_BASE_CAM


def _at_stamps(t: np.ndarray, stamps: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Indices into ``t`` of the entries of ``stamps`` found in it (to 1 µs), and that mask."""
    idx = np.searchsorted(t, stamps)
    ok = (idx < len(t)) & (np.abs(t[np.minimum(idx, len(t) - 1)] - stamps) < 1e-6)
    return idx[ok], ok


def attitude_errors_deg(run: RunData) -> tuple[np.ndarray, np.ndarray]:
    """(stamps, angle of R_est · R_true^T) for every accepted estimate with ground truth at its stamp."""
    idx, ok = _at_stamps(run.t, run.pose_t)
    if not ok.any():
        return run.pose_t[ok], np.zeros(0)
    R_true = np.transpose(run.R_world_base[idx] @ R_BASE_CAM, (0, 2, 1))
    delta = run.R_cam_world_est[ok] @ np.transpose(R_true, (0, 2, 1))
    return run.pose_t[ok], np.degrees(Rotation.from_matrix(delta).magnitude())


def odometry_errors(run: RunData) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(stamps, yaw error deg, horizontal position error m) of /odom against ground truth at
    the same stamps; the yaw error is estimate minus truth, wrapped to (-180, 180]."""
    idx, ok = _at_stamps(run.t, run.odom_t)
    if not ok.any():
        return np.zeros(0), np.zeros(0), np.zeros(0)
    yaw_est = Rotation.from_matrix(run.odom_R_world_base[ok]).as_euler("ZYX")[:, 0]
    yaw_true = Rotation.from_matrix(run.R_world_base[idx]).as_euler("ZYX")[:, 0]
    yaw_err = np.degrees(np.angle(np.exp(1j * (yaw_est - yaw_true))))
    pos_err = np.linalg.norm(run.odom_position[ok, :2] - run.position[idx, :2], axis=1)
    return run.odom_t[ok], yaw_err, pos_err


def _stat(values: np.ndarray, q: float | None = None) -> float | None:
    if not len(values):
        return None
    return float(np.median(values) if q is None else np.percentile(values, q))


def _seconds(values: dict[str, str], key: str) -> float | None:
    """A status value in seconds; None where it is absent or empty."""
    return float(values[key]) if values.get(key) else None


def safety_summary(run: RunData) -> dict:
    """The planner's safety counters and the failsafe landing (its start, the touchdown)."""
    counts = {k: int(run.planner.get(k, 0)) for k in ("setpoints_clamped", "holds_end_wall", "holds_rejected")}
    return {**counts, "failsafe_landing_s": _seconds(run.planner, "failsafe_landing_s"),
            "landed_at_s": _seconds(run.simulator, "landed_at_s")}


def summarize(run: RunData, scene: Scene, crashed: bool = False, **extra) -> dict:
    """The summary.json fields (README, "The main job"), plus what the caller adds (wall time,
    seed, ...); ``crashed``: a crash seen outside the bag (the simulator's log or exit)."""
    xy = run.position[:, :2]
    _, err = attitude_errors_deg(run)
    _, yaw_err, pos_err = odometry_errors(run)
    summary = {
        "mission_complete": run.mission_complete,
        "crashed": run.crashed or crashed,
        "sim_time_s": float(run.t[-1]),
        "render_time_s": run.render_wall_s,
        "distance_flown_m": float(np.linalg.norm(np.diff(run.position, axis=0), axis=1).sum()),
        "vision_frames": int(len(run.vision_t)),
        "vision_rejected": int((~run.vision_accepted).sum()),
        "attitude_error_median_deg": _stat(err),
        "attitude_error_p99_deg": _stat(err, 99),
        "max_lateral_deviation_m": float(np.max(scene.lateral_deviation(xy))),
        "min_wall_clearance_m": float(np.min(scene.wall_clearance(xy))),
        "render_failures": run.render_failures,
        "lockstep_timeouts": int(run.simulator.get("lockstep_timeouts", 0)),
        "setpoints_rejected": int(run.simulator.get("setpoints_rejected", 0)),
        "odom_yaw_error_final_deg": float(yaw_err[-1]) if len(yaw_err) else None,
        "odom_yaw_error_max_deg": float(np.max(np.abs(yaw_err))) if len(yaw_err) else None,
        "odom_position_error_final_m": float(pos_err[-1]) if len(pos_err) else None,
        "noise_profile": run.simulator.get("noise_profile"),
        "heading_source": run.planner.get("heading_source"),
        **safety_summary(run),
        "scene": scene.name,
        "recorded_counts": run.counts,
    }
    summary.update(extra)
    if summary.get("wall_time_s"):
        summary["real_time_factor"] = summary["sim_time_s"] / summary["wall_time_s"]
    return summary


def _strict(value):
    """NaN and infinities as null, recursively: summary.json is strict JSON."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _strict(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_strict(v) for v in value]
    return value


def write_summary(path: Path, summary: dict) -> None:
    """summary.json as strict JSON (``null`` where a figure is undefined, never NaN)."""
    Path(path).write_text(json.dumps(_strict(summary), indent=2, allow_nan=False) + "\n")


def write_report(bag: Path, scene_name: str, crashed: bool = False, **extra) -> dict:
    """summary.json, trajectory.png and errors.png beside the bag's files."""
    bag = Path(bag)
    scene = load_scene(scene_name)
    run = read_run(bag)
    corridor_keys, corridor_errors = corridor_summary(bag, run, scene)
    summary = _strict(summarize(run, scene, crashed, **corridor_keys, **extra))
    write_summary(bag / "summary.json", summary)
    plot_trajectory(run, scene, bag / "trajectory.png")
    plot_errors(run, scene, bag / "errors.png", attitude_errors_deg(run), odometry_errors(run), corridor_errors)
    return summary


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Write summary.json and plots for a recorded run bag.")
    parser.add_argument("bag", type=Path)
    parser.add_argument("--scene", required=True, help="scene name or path the run flew")
    args = parser.parse_args(argv)
    try:
        summary = write_report(args.bag, args.scene)
    except (ValueError, FileNotFoundError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    print(json.dumps(summary, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
