"""Fly the mission for several seeds with ./scripts/sim.sh and tabulate their summary.json.

    python benchmarks/run_seeds.py [--seeds 0-9] [--scene two_corridors] [--out bags/seeds] [--tag T] [sim.sh options]

e.g. the drifting-navigation baseline without vision:
    python benchmarks/run_seeds.py --tag odometry --param planner_node:heading_source:=odometry

Prints a Markdown table (one row per seed) and writes it, with the raw summaries, to
<out>/seeds.md and <out>/seeds.json. The last line reads `passed K/N`: mission complete,
no crash, lateral deviation <= 0.3 m, vision failures <= 1 %.
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
COLUMNS = ("seed", "mission_complete", "crashed", "sim_time_s", "distance_flown_m", "vision_frames",
           "vision_rejected", "attitude_error_median_deg", "attitude_error_p99_deg", "max_lateral_deviation_m",
           "min_wall_clearance_m", "odom_yaw_error_final_deg", "odom_yaw_error_max_deg", "odom_position_error_final_m",
           "lockstep_timeouts", "wall_time_s", "render_time_s")


def seed_list(spec: str) -> list[int]:
    out = []
    for part in spec.split(","):
        lo, _, hi = part.partition("-")
        out.extend(range(int(lo), int(hi or lo) + 1))
    return out


def passed(s: dict) -> bool:
    frames = max(1, s["vision_frames"])
    if s["max_lateral_deviation_m"] is None:
        return False
    return (s["mission_complete"] and not s["crashed"] and s["max_lateral_deviation_m"] <= 0.3
            and s["vision_rejected"] / frames <= 0.01)


def cell(v) -> str:
    return f"{v:.3f}" if isinstance(v, float) else str(v)


def medians(summaries: list[dict]) -> str:
    """The median over the runs of the figures a comparison of settings needs."""
    keys = ("max_lateral_deviation_m", "odom_yaw_error_final_deg", "odom_position_error_final_m",
            "attitude_error_median_deg")
    parts = []
    for k in keys:
        values = sorted(s[k] for s in summaries if isinstance(s.get(k), (int, float)))
        parts.append(f"{k} {values[len(values) // 2]:.3f}" if values else f"{k} n/a")
    return "median " + ", ".join(parts)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="0-9")
    parser.add_argument("--scene", default="two_corridors")
    parser.add_argument("--out", default="bags/seeds")
    parser.add_argument("--tag", default="", help="suffix of the run folder names (e.g. the setting flown)")
    args, sim_args = parser.parse_known_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    summaries = []
    for seed in seed_list(args.seeds):
        name = f"{Path(args.scene).stem}_seed{seed}{'_' + args.tag if args.tag else ''}"
        if (out / name).exists():
            print(f"[seeds] {out / name} exists: reusing its summary", flush=True)
        else:
            print(f"[seeds] seed {seed} ...", flush=True)
            subprocess.run([str(REPO / "scripts" / "sim.sh"), "--scene", args.scene, "--seed", str(seed),
                            "--out", str(out), "--name", name, *sim_args], check=False)
        path = out / name / "summary.json"
        if not path.exists():
            print(f"[seeds] seed {seed}: no summary.json", file=sys.stderr)
            continue
        summaries.append(json.loads(path.read_text()))
    rows = ["| " + " | ".join(COLUMNS) + " | wall/render |", "|" + "---|" * (len(COLUMNS) + 1)]
    for s in summaries:
        timed = s.get("render_time_s") and s.get("wall_time_s")
        ratio = s["wall_time_s"] / s["render_time_s"] if timed else float("nan")
        rows.append("| " + " | ".join(cell(s.get(c)) for c in COLUMNS) + f" | {ratio:.2f} |")
    table = "\n".join(rows)
    print(table)
    (out / "seeds.md").write_text(table + "\n")
    (out / "seeds.json").write_text(json.dumps(summaries, indent=2) + "\n")
    print(medians(summaries))
    print(f"crashed {sum(bool(s['crashed']) for s in summaries)}/{len(summaries)}")
    print(f"passed {sum(passed(s) for s in summaries)}/{len(summaries)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
