"""Speed of the vp_attitude estimator core on 640x480 fisheye renders (not a timed test).

Runs estimate_attitude on the labelled renders in src/vp_attitude/test/data/
(frames.json) a few times each, one core, and prints per-stage and total medians.
Last line: `ms_per_frame X` (median wall-clock time over all runs).

    source scripts/env.sh && python benchmarks/bench_vp.py [--repeat 5]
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
from vp_attitude.estimator import estimate_attitude, frame_rng  # noqa: E402
from vp_attitude.great_circles import extract_planes  # noqa: E402
from vp_attitude.params import VpParams  # noqa: E402

DATA = Path(__file__).resolve().parent.parent / "src" / "vp_attitude" / "test" / "data"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5, help="runs per image")
    ap.add_argument("--data", type=Path, default=DATA, help="folder with frames.json and its PNGs")
    args = ap.parse_args()
    cv2.setNumThreads(1)
    meta = json.loads((args.data / "frames.json").read_text())
    info = meta["camera_info"]
    model = FisheyeModel.from_camera_info(info["width"], info["height"], info["k"], info["distortion_model"], info["d"])
    params = VpParams.load()
    frames = [
        (
            cv2.cvtColor(cv2.imread(str(args.data / f["file"])), cv2.COLOR_BGR2RGB),
            np.asarray(f["R_cam_world"]).reshape(3, 3),
        )
        for f in meta["frames"]
    ]
    estimate_attitude(frames[0][0], model, frames[0][1], params, frame_rng(0, 0))  # warm the ray table
    total, cpu, edges_ms, planes_ms = [], [], [], []
    for k, (rgb, R) in enumerate(frames):
        for r in range(args.repeat):
            t0 = time.perf_counter()
            gray = to_gray(rgb)
            e = detect_edges(gray, model, params)
            t1 = time.perf_counter()
            extract_planes(e, params, frame_rng(0, k))
            t2 = time.perf_counter()
            edges_ms.append(1e3 * (t1 - t0))
            planes_ms.append(1e3 * (t2 - t1))
            t0, c0 = time.perf_counter(), time.process_time()
            estimate_attitude(rgb, model, R, params, frame_rng(0, k))
            total.append(1e3 * (time.perf_counter() - t0))
            cpu.append(1e3 * (time.process_time() - c0))
    print(f"images {len(frames)} x {args.repeat} runs, {model.width}x{model.height}")
    print(f"edges_ms median {np.median(edges_ms):.2f}")
    print(f"great_circles_ms median {np.median(planes_ms):.2f}")
    print(f"total_ms median {np.median(total):.2f} p90 {np.percentile(total, 90):.2f} max {np.max(total):.2f}")
    print(f"cpu_ms median {np.median(cpu):.2f} (process CPU time: less sensitive to a busy machine)")
    print(f"ms_per_frame {np.median(total):.2f}")


if __name__ == "__main__":
    main()
