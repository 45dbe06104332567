"""Speed of the vp_attitude estimator core on 640x480 fisheye renders (not a timed test).

Runs the estimator on the labelled renders in src/vp_attitude/test/data/ (frames.json) a few
times each, on one core, and prints per-stage medians of process CPU time (wall-clock time on
this shared machine measures the other jobs more than the estimator): edges, great circles (plane
extraction), and the vanishing stage (directions, refit, acceptance) for each method.
`--clutter N` draws N random dark straight strokes (40-160 px) on every render, for frames
with hundreds of line planes. Last line: `ms_per_frame X` (median total, default method).

    source scripts/env.sh && python benchmarks/bench_vp.py [--repeat 5] [--clutter 150]
"""
from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # one core: before NumPy loads its BLAS
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import cv2  # noqa: E402
import numpy as np  # noqa: E402

from fisheye_camera.camera import FisheyeModel  # noqa: E402
from vp_attitude.edges import detect_edges, to_gray  # noqa: E402
from vp_attitude.estimator import attitude_from_planes, frame_rng, line_planes  # noqa: E402
from vp_attitude.great_circles import extract_planes  # noqa: E402
from vp_attitude.params import METHODS, VpParams  # noqa: E402

DATA = Path(__file__).resolve().parent.parent / "src" / "vp_attitude" / "test" / "data"


def cluttered(rgb: np.ndarray, strokes: int, rng: np.random.Generator) -> np.ndarray:
    """The render with random dark straight strokes (furniture, stripes) drawn over it."""
    out = rgb.copy()
    h, w = out.shape[:2]
    for _ in range(strokes):
        x, y = rng.uniform(0, w), rng.uniform(0, h)
        a, length = rng.uniform(0, np.pi), rng.uniform(40, 160)
        p1 = (int(x), int(y))
        p2 = (int(x + length * np.cos(a)), int(y + length * np.sin(a)))
        cv2.line(out, p1, p2, (30, 30, 30), 2, cv2.LINE_AA)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5, help="runs per image")
    ap.add_argument("--data", type=Path, default=DATA, help="folder with frames.json and its PNGs")
    ap.add_argument("--clutter", type=int, default=0, help="random strokes drawn on every image")
    args = ap.parse_args()
    cv2.setNumThreads(1)
    meta = json.loads((args.data / "frames.json").read_text())
    info = meta["camera_info"]
    model = FisheyeModel.from_camera_info(info["width"], info["height"], info["k"], info["distortion_model"], info["d"])
    params = VpParams.load()
    rng = np.random.default_rng(0)
    frames = [
        (
            cluttered(cv2.cvtColor(cv2.imread(str(args.data / f["file"])), cv2.COLOR_BGR2RGB), args.clutter, rng),
            np.asarray(f["R_cam_world"]).reshape(3, 3),
        )
        for f in meta["frames"]
    ]
    line_planes(frames[0][0], model, params, frame_rng(0, 0))  # warm the ray table
    stages: dict[str, list[float]] = {"edges": [], "great_circles": [], "planes": []}
    vp = {m: [] for m in METHODS}
    for k, (rgb, R) in enumerate(frames):
        for _ in range(args.repeat):
            t0 = time.process_time()
            e = detect_edges(to_gray(rgb), model, params)
            t1 = time.process_time()
            extract_planes(e, params, frame_rng(0, k))
            stages["edges"].append(1e3 * (t1 - t0))
            stages["great_circles"].append(1e3 * (time.process_time() - t1))
            evidence = line_planes(rgb, model, params, frame_rng(0, k))
            stages["planes"].append(evidence.planes)
            for m in METHODS:
                t2 = time.process_time()
                attitude_from_planes(evidence, R, params.replace(method=m), frame_rng(0, k))
                vp[m].append(1e3 * (time.process_time() - t2))
    lines = np.median(stages["edges"]) + np.median(stages["great_circles"])
    print(f"images {len(frames)} x {args.repeat} runs, {model.width}x{model.height}, clutter {args.clutter}, "
          f"load {os.getloadavg()[0]:.1f}")
    print(f"planes median {np.median(stages['planes']):.0f} max {np.max(stages['planes']):.0f}")
    print(f"edges_ms median {np.median(stages['edges']):.2f}")
    print(f"great_circles_ms median {np.median(stages['great_circles']):.2f}")
    for m in METHODS:
        print(f"vanishing_ms[{m}] median {np.median(vp[m]):.2f} p90 {np.percentile(vp[m], 90):.2f}")
    print(f"ms_per_frame {lines + np.median(vp[params.method]):.2f}")


if __name__ == "__main__":
    main()
