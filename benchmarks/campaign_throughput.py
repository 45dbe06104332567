"""Campaign throughput and determinism: the same flights of test_turn at 320x240 with
`--workers 1` and with `--workers 2`, in one run, through ./scripts/campaign.sh.

    python benchmarks/campaign_throughput.py [--flights 8] [--duration 30] [--out bags/bench_campaign]

Prints the throughput table (flights per hour of wall time, whole command included: set-up,
cluster start, results), the load average before and after, and for every seed the largest
difference of the /ground_truth/odom positions between its serial and its parallel bag
(over the samples both have) and both sample counts.
The last line reads `speedup R` (throughput with 2 workers over the serial one).
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from corridor_bringup.run_report import read_run

REPO = Path(__file__).resolve().parents[1]


def campaign(spec: Path, out: Path, workers: int) -> float:
    """Wall seconds of one campaign command; its rows must all be exit 0."""
    start = time.monotonic()
    subprocess.run([str(REPO / "scripts" / "campaign.sh"), str(spec), "--workers", str(workers), "--out", str(out)],
                   check=True)
    wall = time.monotonic() - start
    rows = json.loads((out / "campaign.json").read_text())
    bad = [(r["flight"], r["status"]) for r in rows if r["status"] != "ok"]
    if bad:
        print(f"warning: flights not ok with {workers} worker(s): {bad}", file=sys.stderr)
    return wall


def trajectory_difference(a: Path, b: Path) -> tuple[float, bool, int, int]:
    """(largest |Δ position| in m, same stamps, samples of a, samples of b) of two bags' ground
    truth, over the samples both have: a flight may go on for a few periods after mission
    complete, depending on the load (the supervisor stops it on wall time)."""
    ra, rb = read_run(a), read_run(b)
    n = min(len(ra.t), len(rb.t))
    diff = float(np.abs(ra.position[:n] - rb.position[:n]).max())
    return diff, bool(np.array_equal(ra.t[:n], rb.t[:n])), len(ra.t), len(rb.t)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--flights", type=int, default=8)
    parser.add_argument("--duration", type=float, default=30.0, help="sim seconds at most (test_turn ends before)")
    parser.add_argument("--out", type=Path, default=REPO / "bags" / "bench_campaign")
    args = parser.parse_args()
    shutil.rmtree(args.out, ignore_errors=True)
    args.out.mkdir(parents=True)
    spec = args.out / "throughput.yaml"
    spec.write_text(f"name: throughput\nscenes: [test_turn]\nseeds: {{from: 0, to: {args.flights - 1}}}\n"
                    f"resolution: 320x240\nduration: {args.duration}\n")
    load_before = os.getloadavg()
    walls = {w: campaign(spec, args.out / f"workers{w}", w) for w in (1, 2)}
    load_after = os.getloadavg()
    print(f"\nload average (1, 5, 15 min) before {load_before}, after {load_after}; {os.cpu_count()} CPUs")
    print("| workers | flights | wall [s] | flights per hour | speedup |\n|---|---|---|---|---|")
    for w, wall in walls.items():
        print(f"| {w} | {args.flights} | {wall:.1f} | {3600 * args.flights / wall:.1f} | {walls[1] / wall:.2f} |")
    print("\n| seed | max abs position difference, serial vs parallel [m] | same stamps | samples serial | "
          "samples parallel |\n|---|---|---|---|---|")
    worst = 0.0
    for seed in range(args.flights):
        name = f"test_turn_seed{seed}"
        diff, same, n1, n2 = trajectory_difference(args.out / "workers1" / "flights" / name,
                                                   args.out / "workers2" / "flights" / name)
        worst = max(worst, diff if same else float("inf"))
        print(f"| {seed} | {diff:.3g} | {same} | {n1} | {n2} |")
    print(f"deterministic {worst <= 1e-9} (worst {worst:.3g} m)")
    print(f"speedup {walls[1] / walls[2]:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
