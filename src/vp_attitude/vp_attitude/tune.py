"""tune: re-run the estimator on a recorded flight for a grid of parameter values (seed §5.2).

    tune BAG [--set NAME=V1,V2,...]... [--json PATH] [--plot PATH.png] [--jobs N]
         [--image-topic T] [--camera-info-topic T] [--odom-topic T] [--ground-truth-topic T]

Reads the bag directly (rosbags; `bag_frames`) and scores every setting against the ground truth recorded
in the same bag (/ground_truth/odom at the image stamp, composed with the camera mount).
Each setting replays exactly what vp_attitude_node does on that stream: the prior of every
frame comes from the previous accepted estimate carried by /odom (AttitudePredictor), and the
per-frame random generator from the seed and the stamp. The prior-free stage (edges and
projection planes, `line_planes`) runs over frames in parallel on all cores, once per distinct
value of the parameters it depends on; the vanishing-point stage then runs per setting in
frame order.
"""
from __future__ import annotations

import argparse
import contextlib
import copy
import dataclasses
import itertools
import json
import multiprocessing
import os
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from .bag_frames import Frame, Topics, load_frames
from .estimator import PLANE_STAGE_FIELDS, VpResult, attitude_from_planes, draw_debug, frame_rng, line_planes
from .params import VpParams
from .prediction import AttitudePredictor
from .rotation import rotation_angle_deg
from .uncertainty import isotropic

DEFAULT_GRID = {"vp_threshold": [0.0005, 0.05, 0.1, 0.15, 0.22, 0.3, 0.6]}
FAILURE_DEG = 5.0


def _planes(args: tuple[Frame, VpParams]) -> tuple[VpResult, np.random.Generator]:
    frame, params = args
    rng = frame_rng(params.seed, frame.stamp_ns)
    return line_planes(frame.image, frame.model, params, rng), rng


def plane_stage(frames: list[Frame], params: VpParams, pool: ProcessPoolExecutor | None):
    """`line_planes` of every frame (in parallel when a pool is given), with each frame's generator."""
    work = [(f, params) for f in frames]
    return list(pool.map(_planes, work, chunksize=max(1, len(work) // 16)) if pool else map(_planes, work))


def replay(frames: list[Frame], planes, params: VpParams) -> list[VpResult]:
    """The node's sequence of estimates on these frames (prior chain included)."""
    predictor, results = AttitudePredictor(), []
    for frame, (evidence, rng) in zip(frames, planes):
        prior = predictor.predict(frame.odom, isotropic(params.default_prior_sigma_deg))
        result = attitude_from_planes(evidence, prior.R_cam_world, params, copy.deepcopy(rng), prior.cov_world)
        predictor.update(result.as_prior(), frame.odom, params.reinit_after_rejections)
        results.append(result)
    return results


def score(frames: list[Frame], results: list[VpResult]) -> dict:
    """Frames, accepted, failure rate (rejected or error > 5 deg), median/p99 error, ms per frame."""
    errors = np.array([rotation_angle_deg(r.R_cam_world, f.R_true) for f, r in zip(frames, results) if r.accepted])
    failures = sum(not r.accepted for r in results) + int((errors > FAILURE_DEG).sum())
    return {
        "frames": len(results),
        "accepted": int(len(errors)),
        "failure_rate": failures / len(results),
        "median_error_deg": float(np.median(errors)) if len(errors) else None,
        "p99_error_deg": float(np.percentile(errors, 99)) if len(errors) else None,
        "ms_per_frame": float(np.mean([r.ms for r in results])),
    }


def grid(settings: dict[str, list]) -> list[dict]:
    """Every combination of the given values."""
    names = list(settings)
    return [dict(zip(names, values)) for values in itertools.product(*(settings[n] for n in names))]


def tune(frames: list[Frame], base: VpParams, settings: dict[str, list], jobs: int) -> list[dict]:
    """One row per combination, in grid order."""
    combos = grid(settings)
    rows: list[dict | None] = [None] * len(combos)
    by_plane_stage: dict[tuple, list[int]] = {}
    for i, combo in enumerate(combos):
        key = tuple(sorted((k, v) for k, v in combo.items() if k in PLANE_STAGE_FIELDS))
        by_plane_stage.setdefault(key, []).append(i)
    pool = ProcessPoolExecutor(jobs, mp_context=multiprocessing.get_context("forkserver")) if jobs > 1 else None
    with pool or contextlib.nullcontext():
        for key, members in by_plane_stage.items():
            planes = plane_stage(frames, base.replace(**dict(key)), pool)
            for i in members:
                params = base.replace(**combos[i])
                rows[i] = {"params": combos[i], **score(frames, replay(frames, planes, params))}
    return rows


def best_row(rows: list[dict]) -> dict:
    """Lowest failure rate, then lowest median error."""
    return min(rows, key=lambda r: (r["failure_rate"], r["median_error_deg"] if r["median_error_deg"] is not None
                                    else float("inf")))


def _fmt(v: float | None) -> str:
    return "-" if v is None else f"{v:.3f}"


def markdown(rows: list[dict]) -> str:
    names = list(rows[0]["params"])
    head = names + ["frames", "accepted", "failure rate", "median err (deg)", "p99 err (deg)", "ms/frame"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        lines.append("| " + " | ".join([*(str(r["params"][n]) for n in names), str(r["frames"]), str(r["accepted"]),
                                         f"{100 * r['failure_rate']:.1f} %", _fmt(r["median_error_deg"]),
                                         _fmt(r["p99_error_deg"]), f"{r['ms_per_frame']:.1f}"]) + " |")
    return "\n".join(lines)


def plot(rows: list[dict], frames: list[Frame], base: VpParams, path: Path) -> Path:
    """Failure rate and median error against the first parameter; and, beside it, the seed's
    Figs. 5.2/5.3 on one frame: the line classification for the largest, the best and the
    smallest value. Returns the second PNG's path."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    name = next(iter(rows[0]["params"]))
    others = sorted({tuple((k, v) for k, v in r["params"].items() if k != name) for r in rows})
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4))
    for other in others:
        sel = [r for r in rows if tuple((k, v) for k, v in r["params"].items() if k != name) == other]
        x = [r["params"][name] for r in sel]
        label = ", ".join(f"{k}={v}" for k, v in other) or None
        a1.plot(x, [100 * r["failure_rate"] for r in sel], "o-", label=label)
        a2.plot(x, [np.nan if r["median_error_deg"] is None else r["median_error_deg"] for r in sel], "o-", label=label)
    for ax, title in ((a1, "failure rate [%] (rejected or error > 5 deg)"), (a2, "median attitude error [deg]")):
        ax.set_xscale("log")
        ax.set_xlabel(name)
        ax.set_title(title)
        ax.grid(alpha=0.3)
        if len(others) > 1:
            ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)

    best = best_row(rows)
    values = sorted({r["params"][name] for r in rows})
    chosen = [("too large", max(values)), ("best", best["params"][name]), ("too small", min(values))]
    frame = frames[len(frames) // 2]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.4))
    evidence = plane_stage([frame], base.replace(**{k: v for k, v in best["params"].items()
                                                     if k in PLANE_STAGE_FIELDS}), None)
    for ax, (what, value) in zip(axes, chosen):
        params = base.replace(**{**best["params"], name: value})
        result = attitude_from_planes(evidence[0][0], frame.R_true, params, copy.deepcopy(evidence[0][1]))
        ax.imshow(draw_debug(frame.image, frame.model, result))
        ax.set_title(f"{what}: {name} = {value}\n{result.reason}, planes x/y/z {result.planes_per_direction}")
        ax.axis("off")
    fig.suptitle(f"line classification at t = {frame.stamp_ns * 1e-9:.1f} s (red x, green y, blue z, grey: none)")
    fig.tight_layout(rect=(0, 0, 1, 0.9))
    second = path.with_name(path.stem + "_classification" + path.suffix)
    fig.savefig(second, dpi=110)
    plt.close(fig)
    return second


def parse_set(items: list[str]) -> dict[str, list]:
    """NAME=V1,V2,... pairs, each name a VpParams field."""
    fields = {f.name: f.type for f in dataclasses.fields(VpParams)}
    out = {}
    for item in items:
        name, sep, values = item.partition("=")
        if not sep or not values:
            raise ValueError(f"--set {item!r}: expected NAME=V1,V2,...")
        if name not in fields:
            raise ValueError(f"--set {name}: not a vp_attitude parameter (known: {', '.join(sorted(fields))})")
        cast = {"int": int, "float": float, "str": str}[fields[name]]
        out[name] = [cast(v) for v in values.split(",")]
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="tune", description=__doc__.splitlines()[0])
    parser.add_argument("bag", type=Path)
    parser.add_argument("--set", action="append", default=[], metavar="NAME=V1,V2,...",
                        help="values of one parameter (repeatable; default vp_threshold=0.0005,...,0.6)")
    parser.add_argument("--params", help="vp_attitude_node params YAML for the other values (default: installed)")
    parser.add_argument("--json", type=Path)
    parser.add_argument("--plot", type=Path)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    for field in dataclasses.fields(Topics):
        parser.add_argument(f"--{field.name.replace('_', '-')}-topic", dest=field.name, default=field.default,
                            help="the bag's topic of this stream (a real camera driver's names)")
    args = parser.parse_args(argv)
    try:
        settings = parse_set(args.set) if args.set else DEFAULT_GRID
        base = VpParams.load(args.params)
        frames = load_frames(args.bag, Topics(*(getattr(args, f.name) for f in dataclasses.fields(Topics))))
    except (ValueError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    print(f"[tune] {len(frames)} frames from {args.bag}, {len(grid(settings))} settings, {args.jobs} jobs",
          file=sys.stderr)
    rows = tune(frames, base, settings, args.jobs)
    best = best_row(rows)
    print(markdown(rows))
    print(f"\nbest: {', '.join(f'{k}={v}' for k, v in best['params'].items())} "
          f"(failure rate {100 * best['failure_rate']:.1f} %, median error {best['median_error_deg']} deg)")
    if args.json:
        args.json.write_text(json.dumps({"rows": rows, "best": best}, indent=2) + "\n")
    if args.plot:
        second = plot(rows, frames, base, args.plot)
        print(f"plots: {args.plot}, {second}")
    return 0
