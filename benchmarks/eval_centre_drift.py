#!/usr/bin/env python3
"""How far ahead the planner should carry the measured centre line along its drift (`drift_lead`).

With the inertial navigation the true centre line drifts in `/odom`'s frame, and the planner sees it
once per vision update: the line of a corridor pose, carried along the move of the last two
(planner.py, `_centre`). This replays campaign bags, open loop: at every vision instant t_k of a
flight, the line the planner would hold for the next update (the pose's, plus `lead` times the
per-update move of the last two poses; a missed pose keeps the last) against where the true centre
line lies in `/odom`'s frame 0.5 and 1 update later (the odometry's lateral error then). The
odometry's drift does not depend on the small lateral corrections, so open loop is a fair stand-in.

    python benchmarks/eval_centre_drift.py bags/campaigns/drift_vision bags/campaigns/furnished_scenes \
        [--leads 0 0.25 0.5]
"""
from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np
from corridor_table import flight_scene

from corridor_bringup.corridor_report import corridor_errors, corridor_of, read_corridor
from corridor_bringup.run_data import RunData, read_run
from corridor_world.scene import Scene

JUMP_M = 0.5
"""A pose moving the line by more than this is ignored (the planner's centre_jump_m)."""


def _odom_error(run: RunData, perp: np.ndarray, t: np.ndarray) -> np.ndarray:
    """/odom's position error along `perp` (a corridor's left normal) at stamps t."""
    k = np.clip(np.searchsorted(run.t, t), 0, len(run.t) - 1)
    ko = np.clip(np.searchsorted(run.odom_t, t), 0, len(run.odom_t) - 1)
    return (run.odom_position[ko, :2] - run.position[k, :2]) @ perp


def measured_lines(flight: Path) -> tuple[list[tuple[int, float, float]], RunData, Scene]:
    """(corridor, t_k, where the corridor pose puts the centre line in /odom's frame along the
    corridor's left normal, NaN unseen) at each vision instant, the run and its scene. The true line
    lies where /odom's error puts it (`_odom_error`); the pose's line, that far off by the lateral
    offset's error (`corridor_errors`)."""
    scene, run, cr = flight_scene(flight), read_run(flight), read_corridor(flight)
    axis_at = dict(zip(cr.t, map(tuple, cr.axis)))
    rows = []
    for t, err in zip(*corridor_errors(cr, run, scene)):
        axis, sign = axis_at[t]
        i = corridor_of(scene, axis, sign) if axis >= 0 else None
        if i is not None:
            rows.append((i, float(t), float(_odom_error(run, scene.corridors[i].perp, np.array([t]))[0]) - err[1]))
    return rows, run, scene


def prediction_errors(rows: list[tuple[int, float, float]], run: RunData, scene: Scene, lead: float,
                      period: float) -> np.ndarray:
    """(K, 2) the held line minus the true line's place in /odom's frame, 0.5 and 1 update on."""
    out, corridor, line, drift, missed = [], None, None, 0.0, 0
    for i, t, measured in rows:
        if i != corridor:
            corridor, line, drift, missed = i, None, 0.0, 0
        if math.isnan(measured) or (line is not None and abs(measured - line) > JUMP_M):
            missed += 1
        else:
            if line is not None:
                drift = (measured - line) / (missed + 1)
            line, missed = measured, 0
        if line is None:
            continue
        truth = _odom_error(run, scene.corridors[i].perp, t + period * np.array([0.5, 1.0]))
        out.append(line + lead * drift - truth)
    return np.array(out).reshape(-1, 2)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("campaigns", nargs="+", type=Path, help="campaign output folders (with flights/)")
    ap.add_argument("--leads", nargs="+", type=float, default=[0.0, 0.25, 0.5])
    ap.add_argument("--period", type=float, default=1.0, help="vision period, s")
    args = ap.parse_args()
    for campaign in args.campaigns:
        flights = sorted(p for p in (campaign / "flights").iterdir() if (p / "summary.json").exists())
        data = [measured_lines(f) for f in flights]
        print(f"{campaign.name}: {len(flights)} flights")
        for lead in args.leads:
            per = [prediction_errors(*d, lead, args.period) for d in data]
            pooled = np.abs(np.vstack(per))
            worst = [float(np.abs(p).max()) for p in per if len(p)]
            print(f"  lead {lead:4.2f}: rms {math.sqrt((pooled[:, 0] ** 2).mean()):.4f} / "
                  f"{math.sqrt((pooled[:, 1] ** 2).mean()):.4f} m (0.5 / 1 update on), p99 "
                  f"{np.percentile(pooled, 99):.3f} m, worst per flight median {np.median(worst):.3f} "
                  f"max {max(worst):.3f} m, flights over 0.08 m {sum(w > 0.08 for w in worst)}")


if __name__ == "__main__":
    main()
