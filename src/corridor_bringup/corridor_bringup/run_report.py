"""A recorded run's summary.json, trajectory.png and errors.png, from its bag alone (no ROS)."""
from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore
from scipy.spatial.transform import Rotation

from fisheye_camera.mount import R_BASE_CAM
from corridor_world.scene import Scene, load_scene

NS = 1_000_000_000
CRASH_STATUS = "dynamics_node: simulator"
ERROR_LEVEL = 2


@dataclass
class RunData:
    """What a run bag holds, as arrays (times in seconds of sim time)."""

    t: np.ndarray                 # (N,) ground-truth odometry stamps
    position: np.ndarray          # (N, 3) true base_link position in world
    R_world_base: np.ndarray      # (N, 3, 3) true attitude
    setpoint_t: np.ndarray        # (M,)
    setpoint: np.ndarray          # (M, 3)
    vision_t: np.ndarray          # (K,) stamps of /vp_attitude/status
    vision_accepted: np.ndarray   # (K,) bool
    pose_t: np.ndarray            # (J,) stamps of accepted /vp_attitude/pose
    R_cam_world_est: np.ndarray   # (J, 3, 3)
    render_wall_s: float          # sum of per-frame POV-Ray time reported by render_node
    turn_position: np.ndarray | None
    mission_complete: bool
    crashed: bool                 # the simulator reported a crash on /diagnostics
    counts: dict[str, int]


def _stamp(header) -> int:
    return header.stamp.sec * NS + header.stamp.nanosec


def read_run(bag: Path) -> RunData:
    """Decode the topics a summary needs; a clear error when the bag lacks them."""
    typestore = get_typestore(Stores.ROS2_JAZZY)
    gt, sp, status, poses = [], [], [], []
    render_s, turn, complete, crashed = 0.0, None, False, False
    with AnyReader([Path(bag)], default_typestore=typestore) as reader:
        counts = {c.topic: c.msgcount for c in reader.connections}
        wanted = [c for c in reader.connections if c.topic in
                  ("/ground_truth/odom", "/setpoint", "/vp_attitude/status", "/vp_attitude/pose", "/diagnostics")]
        for conn, _, raw in reader.messages(connections=wanted):
            msg = reader.deserialize(raw, conn.msgtype)
            if conn.topic == "/ground_truth/odom":
                p, q = msg.pose.pose.position, msg.pose.pose.orientation
                gt.append((_stamp(msg.header), p.x, p.y, p.z, q.x, q.y, q.z, q.w))
            elif conn.topic == "/setpoint":
                p = msg.pose.position
                sp.append((_stamp(msg.header), p.x, p.y, p.z))
            elif conn.topic == "/vp_attitude/status":
                status.append((_stamp(msg.header), bool(msg.status) and msg.status[0].level == 0))
            elif conn.topic == "/vp_attitude/pose":
                q = msg.pose.orientation
                poses.append((_stamp(msg.header), q.x, q.y, q.z, q.w))
            else:
                for s in msg.status:
                    values = {kv.key: kv.value for kv in s.values}
                    if s.name == "render_node: frame" and "render_wall_s" in values:
                        render_s += float(values["render_wall_s"])
                    elif s.name == CRASH_STATUS and s.level == ERROR_LEVEL:
                        crashed = True
                    elif s.name == "planner_node: mission":
                        complete = complete or s.message == "mission complete"
                        if values.get("turn_position"):
                            turn = np.array([float(v) for v in values["turn_position"].split()])
    if not gt:
        raise ValueError(f"{bag}: no /ground_truth/odom messages: cannot summarise the run")
    gt_a = np.array(gt)
    order = np.argsort(gt_a[:, 0], kind="stable")
    gt_a = gt_a[order]
    sp_a = np.array(sp).reshape(-1, 4)
    st_a = np.array(status, dtype=float).reshape(-1, 2)
    po_a = np.array(poses).reshape(-1, 5)
    return RunData(
        t=gt_a[:, 0] / NS, position=gt_a[:, 1:4], R_world_base=Rotation.from_quat(gt_a[:, 4:8]).as_matrix(),
        setpoint_t=sp_a[:, 0] / NS, setpoint=sp_a[:, 1:4],
        vision_t=st_a[:, 0] / NS, vision_accepted=st_a[:, 1].astype(bool),
        pose_t=po_a[:, 0] / NS,
        R_cam_world_est=Rotation.from_quat(po_a[:, 1:5]).as_matrix() if len(po_a) else np.zeros((0, 3, 3)),
        render_wall_s=render_s, turn_position=turn, mission_complete=complete, crashed=crashed, counts=counts)


def attitude_errors_deg(run: RunData) -> tuple[np.ndarray, np.ndarray]:
    """(stamps, angle of R_est · R_true^T) for every accepted estimate with ground truth at its stamp."""
    idx = np.searchsorted(run.t, run.pose_t)
    ok = (idx < len(run.t)) & (np.abs(run.t[np.minimum(idx, len(run.t) - 1)] - run.pose_t) < 1e-6)
    R_true = np.transpose(run.R_world_base[idx[ok]] @ R_BASE_CAM, (0, 2, 1))
    delta = run.R_cam_world_est[ok] @ np.transpose(R_true, (0, 2, 1))
    return run.pose_t[ok], np.degrees(Rotation.from_matrix(delta).magnitude()) if ok.any() else np.zeros(0)


def summarize(run: RunData, scene: Scene, crashed: bool = False, **extra) -> dict:
    """The summary.json fields of issue 5 (plus whatever the caller adds: wall time, seed, ...);
    `crashed`: a crash seen outside the bag (the simulator's log or exit)."""
    xy = run.position[:, :2]
    _, err = attitude_errors_deg(run)
    summary = {
        "mission_complete": run.mission_complete,
        "crashed": run.crashed or crashed,
        "sim_time_s": float(run.t[-1]),
        "render_time_s": run.render_wall_s,
        "distance_flown_m": float(np.linalg.norm(np.diff(run.position, axis=0), axis=1).sum()),
        "vision_frames": int(len(run.vision_t)),
        "vision_rejected": int((~run.vision_accepted).sum()),
        "attitude_error_median_deg": float(np.median(err)) if len(err) else None,
        "attitude_error_p99_deg": float(np.percentile(err, 99)) if len(err) else None,
        "max_lateral_deviation_m": float(np.max(scene.lateral_deviation(xy))),
        "min_wall_clearance_m": float(np.min(scene.wall_clearance(xy))),
        "scene": scene.name,
        "recorded_counts": run.counts,
    }
    summary.update(extra)
    if "wall_time_s" in summary and summary["wall_time_s"]:
        summary["real_time_factor"] = summary["sim_time_s"] / summary["wall_time_s"]
    return summary


def plot_trajectory(run: RunData, scene: Scene, path: Path) -> None:
    """Top view: walls, the flown path, the setpoints and the turn point."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(10, 8))
    for seg in scene.wall_segments():
        ax.plot(seg[:, 0], seg[:, 1], "k-", lw=2)
    ax.plot(run.position[:, 0], run.position[:, 1], "b-", lw=1, label="flown (ground truth)")
    ax.plot(run.setpoint[:, 0], run.setpoint[:, 1], "r.", ms=4, label="setpoints")
    if run.turn_position is not None:
        ax.plot(*run.turn_position[:2], "g*", ms=16, label="turn taken")
    ax.set_aspect("equal")
    ax.set_xlabel("x world [m]")
    ax.set_ylabel("y world [m]")
    ax.set_title(f"{scene.name}: top view")
    ax.legend(loc="best")
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_errors(run: RunData, scene: Scene, path: Path) -> None:
    """Attitude error of the vision and lateral deviation against time."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t_err, err = attitude_errors_deg(run)
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(10, 6), sharex=True)
    a1.plot(t_err, err, "b.-", label="accepted estimates")
    rejected = run.vision_t[~run.vision_accepted]
    if len(rejected):
        a1.plot(rejected, np.zeros_like(rejected), "rx", label="rejected frames")
    a1.set_ylabel("attitude error [deg]")
    a1.legend(loc="best")
    a1.grid(alpha=0.3)
    a2.plot(run.t, scene.lateral_deviation(run.position[:, :2]), "k-")
    a2.set_ylabel("lateral deviation [m]")
    a2.set_xlabel("sim time [s]")
    a2.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_report(bag: Path, scene_name: str, crashed: bool = False, **extra) -> dict:
    """summary.json, trajectory.png and errors.png beside the bag's files."""
    bag = Path(bag)
    scene = load_scene(scene_name)
    run = read_run(bag)
    summary = summarize(run, scene, crashed, **extra)
    (bag / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    plot_trajectory(run, scene, bag / "trajectory.png")
    plot_errors(run, scene, bag / "errors.png")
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
