"""One markdown table of a campaign's flights: completion, crash, the failsafe, the lateral deviation,
the frames, the attitude, the odometry's drift and the corridor pose's errors against ground truth
(the lateral estimate's median and p95 recomputed from each bag, the end wall's median under 6 m and
its worst per range up to 15 m), the turn and the stop.

    source scripts/env.sh
    python benchmarks/corridor_table.py bags/campaigns/furnished_scenes [more campaign folders]
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from corridor_bringup.corridor_report import corridor_errors, read_corridor
from corridor_bringup.run_data import read_run
from corridor_world.scene import Scene, load_scene

END_BINS_M = (0.0, 3.0, 6.0, 9.0, 12.0, 15.0)


def fmt(value, spec: str = ".3f") -> str:
    return "–" if value is None else format(value, spec)


def flight_scene(flight: Path) -> Scene:
    """A campaign flight's scene (its summary.json's): benchmarks/scenes/NAME.yaml, else the packaged one."""
    name = json.loads((flight / "summary.json").read_text())["scene"]
    own = Path(__file__).resolve().parent / "scenes" / f"{name}.yaml"
    return load_scene(str(own) if own.exists() else name)


def row(flight: Path) -> str:
    """The flight's table row (its summary.json and its bag)."""
    s = json.loads((flight / "summary.json").read_text())
    scene = flight_scene(flight)
    _, err = corridor_errors(read_corridor(flight), read_run(flight), scene)
    lat = np.abs(err[:, 1][np.isfinite(err[:, 1])]) if len(err) else np.zeros(0)
    end_pct = np.abs(err[:, 0]) if len(err) else np.zeros(0)
    true_end = err[:, 3] if len(err) else np.zeros(0)
    worst = []
    for lo, hi in zip(END_BINS_M[:-1], END_BINS_M[1:]):
        v = end_pct[(true_end >= lo) & (true_end < hi) & np.isfinite(end_pct)]
        worst.append(f"{v.max():.1f}" if len(v) else "–")
    rejected = s.get("vision_rejected") or 0
    return (f"| {flight.name} | {'yes' if s['mission_complete'] else 'no'} | {'yes' if s['crashed'] else 'no'} | "
            f"{fmt(s.get('failsafe_landing_s'), '.1f')} | {fmt(s['max_lateral_deviation_m'])} | "
            f"{s['vision_frames']} ({rejected}) | {fmt(s['attitude_error_median_deg'])} / "
            f"{fmt(s['attitude_error_p99_deg'])} | {fmt(s['odom_position_error_final_m'], '.2f')} | "
            f"{fmt(float(np.median(lat)) if len(lat) else None)} / "
            f"{fmt(float(np.percentile(lat, 95)) if len(lat) else None)} | "
            f"{fmt(s.get('end_distance_error_median_pct'), '.2f')} | {' / '.join(worst)} | "
            f"{fmt(s.get('turn_error_m'), '.2f')} | {fmt(s.get('stop_error_m'), '.2f')} |")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("campaigns", nargs="+", type=Path)
    args = ap.parse_args()
    print("| flight | complete | crash | failsafe s | max lateral m | frames (rejected) | attitude median / p99 ° | "
          "odom pos end m | lateral est. err median / p95 m | end-wall err % (< 6 m) | "
          "end-wall worst % 0-3 / 3-6 / 6-9 / 9-12 / 12-15 m | turn err m | stop err m |")
    print("|" + "---|" * 13)
    for campaign in args.campaigns:
        for flight in sorted((campaign / "flights").iterdir()):
            if (flight / "summary.json").exists():
                print(row(flight))


if __name__ == "__main__":
    main()
