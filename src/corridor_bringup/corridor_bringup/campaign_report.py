"""A campaign's results from its rows (one per flight): campaign.json, campaign.csv,
report.md (per cell of the grid) and the distribution plots (no ROS).

A flight succeeds when its supervisor exited 0 with the mission complete and no crash.
The lateral deviation of a flight is its largest one (summary `max_lateral_deviation_m`),
its attitude error the median over its accepted frames (`attitude_error_median_deg`). The
figures of a flight that died or timed out (whatever its run wrote before it was stopped)
are not a cell's: they are listed apart, and the cell's statistics leave them out.
"""
from __future__ import annotations

import csv
import json
import math
from collections.abc import Iterable
from pathlib import Path

import numpy as np

from corridor_bringup.campaign_flight import DIED, OK, TIMEOUT

EXCLUDED = (DIED, TIMEOUT)
"""Statuses whose figures the cell statistics leave out."""
FIGURES = ("sim_time_s", "distance_flown_m", "max_lateral_deviation_m", "vision_frames", "vision_rejected",
           "attitude_error_median_deg")


def _strict(v: object) -> object:
    """JSON without NaN or infinities: null instead."""
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, dict):
        return {k: _strict(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_strict(x) for x in v]
    return v


def succeeded(row: dict) -> bool:
    return row["status"] == OK and bool(row.get("mission_complete")) and not row.get("crashed")


def _numbers(rows: Iterable[dict], key: str) -> np.ndarray:
    return np.array([r[key] for r in rows if isinstance(r.get(key), (int, float)) and math.isfinite(r[key])], float)


def cell_stats(rows: list[dict]) -> dict:
    """Success rate, lateral deviation (median, p95), vision failure rate, attitude error of one
    cell; the figures from its flights that neither died nor timed out."""
    counted = [r for r in rows if r["status"] not in EXCLUDED]
    lateral, attitude, p99 = (_numbers(counted, k) for k in
                              ("max_lateral_deviation_m", "attitude_error_median_deg", "attitude_error_p99_deg"))
    frames = int(_numbers(counted, "vision_frames").sum())
    return {
        "flights": len(rows),
        "failed": sum(r["status"] != OK for r in rows),
        "success_rate": sum(map(succeeded, rows)) / len(rows),
        "lateral_median_m": float(np.median(lateral)) if len(lateral) else None,
        "lateral_p95_m": float(np.percentile(lateral, 95)) if len(lateral) else None,
        "vision_failure_rate": float(_numbers(counted, "vision_rejected").sum() / frames) if frames else None,
        "attitude_median_deg": float(np.median(attitude)) if len(attitude) else None,
        "attitude_p99_max_deg": float(p99.max()) if len(p99) else None,
    }


def by_cell(rows: list[dict]) -> dict[str, list[dict]]:
    cells: dict[str, list[dict]] = {}
    for r in rows:
        cells.setdefault(r["cell"], []).append(r)
    return cells


def _fmt(v: object, spec: str = ".3f") -> str:
    return "–" if v is None else format(v, spec) if isinstance(v, float) else str(v)


def _link(path: str | None) -> str:
    return f"[{path}]({path})" if path else "–"


def report_md(rows: list[dict]) -> str:
    """report.md: one table row per cell, every flight with its console log, then the figures
    of the flights left out of the statistics."""
    lines = ["# Campaign report", "",
             (f"{len(rows)} flights, {sum(map(succeeded, rows))} successful (exit 0, mission complete, no crash); "
              "lateral deviation: each flight's largest; attitude error: each flight's median over its "
              "accepted frames (the worst flight's p99 beside it)."), "",
             ("| cell | flights | failed | success rate | lateral dev. median [m] | lateral dev. p95 [m] | "
              "vision failure rate | attitude error median [deg] | attitude error p99, worst [deg] |"),
             "|---|---|---|---|---|---|---|---|---|"]
    for cell, members in by_cell(rows).items():
        s = cell_stats(members)
        lines.append(f"| {cell} | {s['flights']} | {s['failed']} | {_fmt(s['success_rate'], '.0%')} | "
                     f"{_fmt(s['lateral_median_m'])} | {_fmt(s['lateral_p95_m'])} | "
                     f"{_fmt(s['vision_failure_rate'], '.1%')} | {_fmt(s['attitude_median_deg'])} | "
                     f"{_fmt(s['attitude_p99_max_deg'])} |")
    lines += ["", "## Flights", "", "| flight | status | exit code | console log |", "|---|---|---|---|"]
    lines += [f"| {r['flight']} | {r['status']} | {_fmt(r['exit_code'])} | {_link(r.get('console_log'))} |"
              for r in rows]
    apart = [r for r in rows if r["status"] in EXCLUDED]
    if apart:
        lines += ["", "## Left out of the statistics (died or timed out)", "",
                  "| flight | status | " + " | ".join(FIGURES) + " |", "|---|---|" + "---|" * len(FIGURES)]
        lines += [f"| {r['flight']} | {r['status']} | " + " | ".join(_fmt(r.get(k)) for k in FIGURES) + " |"
                  for r in apart]
    lines += ["", "Plots: `success_rate.png`, `lateral_deviation.png`, `attitude_error.png`.", ""]
    return "\n".join(lines)


def _csv_value(v: object) -> object:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    return json.dumps(v) if isinstance(v, (dict, list)) else v


def write_tables(out: Path, rows: list[dict]) -> list[Path]:
    """campaign.json (strict JSON) and campaign.csv (every key of any row; lists and mappings as JSON)."""
    (out / "campaign.json").write_text(json.dumps(_strict(rows), indent=1, allow_nan=False) + "\n")
    columns = list(dict.fromkeys(k for r in rows for k in r))
    with (out / "campaign.csv").open("w", newline="") as f:
        writer = csv.DictWriter(f, columns)
        writer.writeheader()
        writer.writerows({k: _csv_value(r.get(k)) for k in columns} for r in rows)
    return [out / "campaign.json", out / "campaign.csv"]


def write_plots(out: Path, rows: list[dict]) -> list[Path]:
    """success_rate.png, lateral_deviation.png and attitude_error.png, one bar or box per cell."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cells = by_cell(rows)
    names = list(cells)
    width = max(6.0, 1.2 * len(names))
    paths = []
    fig, ax = plt.subplots(figsize=(width, 4.5))
    ax.bar(range(len(names)), [cell_stats(m)["success_rate"] for m in cells.values()], color="tab:green")
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("success rate")
    paths.append(("success_rate.png", fig, ax))
    for png, key, label in (("lateral_deviation.png", "max_lateral_deviation_m", "largest lateral deviation [m]"),
                            ("attitude_error.png", "attitude_error_median_deg", "median attitude error [deg]")):
        fig, ax = plt.subplots(figsize=(width, 4.5))
        data = [_numbers(m, key) for m in cells.values()]
        ax.boxplot([d if len(d) else [np.nan] for d in data], positions=range(len(names)), widths=0.5)
        for i, d in enumerate(data):
            ax.plot(np.full(len(d), i) + np.linspace(-0.12, 0.12, len(d)), d, "k.", alpha=0.6)
        ax.set_ylabel(label)
        paths.append((png, fig, ax))
    for png, fig, ax in paths:
        ax.set_xticks(range(len(names)), names, rotation=20, ha="right", fontsize=8)
        ax.set_title(f"{png[:-4].replace('_', ' ')} per cell ({len(rows)} flights)")
        ax.grid(alpha=0.3, axis="y")
        fig.tight_layout()
        fig.savefig(out / png, dpi=100)
        plt.close(fig)
    return [out / png for png, _, _ in paths]


def write_results(out: Path, rows: list[dict]) -> list[Path]:
    """Every results file of the campaign; the paths written."""
    written = write_tables(out, rows)
    (out / "report.md").write_text(report_md(rows))
    return written + [out / "report.md"] + write_plots(out, rows)
