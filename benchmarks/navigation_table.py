"""The navigation's table of a campaign: per flight, the /odom yaw error's maximum, its lateral
error's p95 (in the world; and, for the fused filter, from its own centre line at the vision
instants: navigation_errors.py), the NEES of yaw and of the lateral position at the vision instants (mean, and the
fraction inside the 95 % chi-square bounds), the true path's maximum lateral deviation, and the
fused filter's rejected updates; then one line per cell (navigation setting). A flight is
complete when its mission ended at the last end wall; "early" when the planner ended it before
the vehicle ever came within the stop distance of the real one (no stop error: corridor_report.py).

    source scripts/env.sh
    python benchmarks/navigation_table.py /tmp/campaigns/navigation_fused [more campaign folders]
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
from corridor_table import flight_scene

from quad_dynamics.bag_streams import read_navigation
from quad_dynamics.navigation_errors import navigation_errors, relative_lateral, true_centre_lines
from quad_dynamics.params import load_vehicle
from quad_dynamics.replay import flight_settings, replay

COLUMNS = ("flight", "complete", "crash", "stop error m", "max lateral m", "odom yaw max °", "odom lateral p95 m",
           "odom lateral from own centre line p95 m",
           "NEES yaw mean (inside)", "NEES lateral mean (inside)", "rejected att / lat / end / flow / range")


def flight_row(flight: Path) -> dict:
    s = json.loads((flight / "summary.json").read_text())
    log = read_navigation(flight)
    errors = navigation_errors(log)
    e = errors.summary()
    scene = flight_scene(flight)
    rel = np.zeros(0)
    if "filter_start" in log.simulator:  # a fused flight: its map, from a replay (the same as online)
        r = replay(log, *flight_settings(log), load_vehicle().g)
        rel = np.abs(relative_lateral(log, errors, r.maps, true_centre_lines(scene.corridors)))
    e["odom_lateral_relative_p95_m"] = float(np.percentile(rel, 95)) if len(rel) else float("nan")
    sim = log.simulator
    rejected = " / ".join(sim.get(f"{k}_rejected", "–") for k in ("attitude", "lateral", "end_wall", "flow", "range"))
    complete = "no" if not s["mission_complete"] else "early" if s.get("stop_error_m") is None else "yes"
    return {"flight": flight.name, "complete": complete, "crash": s["crashed"], "stop_error_m": s.get("stop_error_m"),
            "max_lateral_m": s["max_lateral_deviation_m"], **e, "rejected": rejected}


def worst(values: np.ndarray) -> float:
    """The largest finite value (NaN if none: an inertial flight has no map)."""
    finite = values[np.isfinite(values)]
    return float(finite.max()) if len(finite) else float("nan")


def line(r: dict) -> str:
    stop = "–" if r["stop_error_m"] is None else f"{r['stop_error_m']:.2f}"
    return (f"| {r['flight']} | {r['complete']} | {'yes' if r['crash'] else 'no'} | {stop} | "
            f"{r['max_lateral_m']:.3f} | {r['odom_yaw_error_max_deg']:.3f} | {r['odom_lateral_error_p95_m']:.3f} | "
            f"{r['odom_lateral_relative_p95_m']:.3f} | "
            f"{r['nees_yaw_mean']:.2f} ({r['nees_yaw_inside']:.0%}) | "
            f"{r['nees_lateral_mean']:.2f} ({r['nees_lateral_inside']:.0%}) | {r['rejected']} |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("campaigns", nargs="+", type=Path)
    args = ap.parse_args()
    print("| " + " | ".join(COLUMNS) + " |")
    print("|" + "---|" * len(COLUMNS))
    cells: dict[str, list[dict]] = {}
    for campaign in args.campaigns:
        for flight in sorted(p.parent for p in campaign.rglob("summary.json")):
            r = flight_row(flight)
            cells.setdefault(flight.name.rsplit("_seed", 1)[0], []).append(r)
            print(line(r), flush=True)
    print()
    print("| cell | flights | complete (early) | max lateral m (max) | odom yaw max ° (max) | "
          "odom lateral p95 m (max) | from own centre line p95 m (max) | NEES yaw mean / inside (mean) | "
          "NEES lateral mean / inside (mean) |")
    print("|" + "---|" * 9)
    for cell, rows in cells.items():
        def col(key, rows=rows):
            return np.array([r[key] for r in rows], dtype=float)
        done = [r["complete"] for r in rows]
        print(f"| {cell} | {len(rows)} | {done.count('yes')} ({done.count('early')}) | "
              f"{col('max_lateral_m').max():.3f} | "
              f"{col('odom_yaw_error_max_deg').max():.3f} | {col('odom_lateral_error_p95_m').max():.3f} | "
              f"{worst(col('odom_lateral_relative_p95_m')):.3f} | "
              f"{np.nanmean(col('nees_yaw_mean')):.2f} / {np.nanmean(col('nees_yaw_inside')):.0%} | "
              f"{np.nanmean(col('nees_lateral_mean')):.2f} / {np.nanmean(col('nees_lateral_inside')):.0%} |")


if __name__ == "__main__":
    main()
