"""A run's pictures: the top view and the error panels (matplotlib, no ROS)."""
from __future__ import annotations

from pathlib import Path

import matplotlib
import numpy as np

from corridor_bringup.corridor_report import plot_corridor_errors
from corridor_bringup.run_data import RunData
from corridor_world.scene import Scene

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)


def plot_trajectory(run: RunData, scene: Scene, path: Path) -> None:
    """Top view: walls, the flown path, the vehicle's own estimate, the setpoints and the turn point."""
    fig, ax = plt.subplots(figsize=(10, 8))
    for seg in scene.wall_segments():
        ax.plot(seg[:, 0], seg[:, 1], "k-", lw=2)
    ax.plot(run.position[:, 0], run.position[:, 1], "b-", lw=1, label="flown (ground truth)")
    if len(run.odom_t):
        ax.plot(run.odom_position[:, 0], run.odom_position[:, 1], "c--", lw=0.8, label="/odom estimate")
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


def plot_errors(run: RunData, scene: Scene, path: Path, attitude: tuple[np.ndarray, np.ndarray],
                odometry: tuple[np.ndarray, np.ndarray, np.ndarray],
                corridor: tuple[np.ndarray, np.ndarray] = (np.zeros(0), np.zeros((0, 4)))) -> None:
    """The vision's attitude error, the lateral deviation, the odometry's yaw and position
    errors, and the corridor pose's errors, against sim time."""
    t_err, err = attitude
    fig, (a1, a2, a3, a4) = plt.subplots(4, 1, figsize=(10, 10), sharex=True)
    a1.plot(t_err, err, "b.-", label="accepted estimates")
    rejected = run.vision_t[~run.vision_accepted]
    if len(rejected):
        a1.plot(rejected, np.zeros_like(rejected), "rx", label="rejected frames")
    a1.set_ylabel("attitude error [deg]")
    a1.legend(loc="best")
    a2.plot(run.t, scene.lateral_deviation(run.position[:, :2]), "k-")
    a2.set_ylabel("lateral deviation [m]")
    t_odom, yaw_err, pos_err = odometry
    a3.plot(t_odom, yaw_err, "m-", label="yaw error [deg]")
    a3.set_ylabel("odometry yaw error [deg]")
    a3b = a3.twinx()
    a3b.plot(t_odom, pos_err, "g-", label="position error [m]")
    a3b.set_ylabel("position error [m]", color="g")
    plot_corridor_errors(a4, *corridor)
    a4.set_xlabel("sim time [s]")
    for a in (a1, a2, a3, a4):
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
