"""CPU time of the vision per frame, the estimator and the corridor pose, on eval_corridor's cached
frames (render them first with benchmarks/eval_corridor.py). Run it from two checkouts on the same
frames to compare (A/B, alternated):

    source scripts/env.sh
    python benchmarks/bench_corridor.py --scenes two_corridors benchmarks/scenes/furnished_factory_lanes.yaml
"""
from __future__ import annotations

import argparse
import inspect
import math
import os
import sys
import time
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import eval_corridor as ec  # noqa: E402

from corridor_world.scene import load_scene  # noqa: E402
from fisheye_camera.mount import R_BASE_CAM, p_world_cam  # noqa: E402
from fisheye_render.camera_sim import CameraSettings, SimulatedCamera  # noqa: E402
from vp_attitude import corridor  # noqa: E402
from vp_attitude.estimator import estimate_attitude, frame_rng  # noqa: E402
from vp_attitude.params import VpParams  # noqa: E402
from vp_attitude.uncertainty import isotropic  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", nargs="+", required=True)
    ap.add_argument("--resolution", default="640x480")
    ap.add_argument("--cache", type=Path, default=Path(os.environ.get("TMPDIR", "/tmp")) / "eval_corridor")
    args = ap.parse_args()
    w, h = (int(v) for v in args.resolution.split("x"))
    camera = SimulatedCamera(CameraSettings(width=w, height=h))
    vp = VpParams.load()
    params = corridor.CorridorParams(**ec.corridor_defaults())
    with_pixel = "pixel_rad" in inspect.signature(corridor.FrameLines).parameters
    t_vision, t_corridor = [], []
    for name in args.scenes:
        scene = load_scene(name)
        poses = ec.track(scene, 1.0, np.random.default_rng([0, 7]))
        images = ec.rendered(scene, name, poses, camera, args.cache)
        tracker = corridor.CorridorTracker(params)
        for k, ((R_wb, p_wb, _), image) in enumerate(zip(poses, images)):
            gray = cv2.cvtColor(image, cv2.COLOR_BGR2GRAY) if image.ndim == 3 else image
            R_cw = (R_wb @ R_BASE_CAM).T
            t0 = time.process_time()
            result = estimate_attitude(gray, camera.model, R_cw, vp, frame_rng(0, k), isotropic(0.5))
            t1 = time.process_time()
            if not result.accepted:
                continue
            extra = (math.radians(result.pixel_deg),) if with_pixel else ()
            lines = corridor.FrameLines(result.plane_normals, result.plane_labels,
                                        camera.model.lift(result.edge_pixels), result.edge_plane,
                                        result.R_cam_world, *extra)
            t2 = time.process_time()
            corridor.corridor_pose(lines, p_world_cam(R_wb, p_wb), R_cw.T, 1e-4, tracker)
            t3 = time.process_time()
            t_vision.append(t1 - t0)
            t_corridor.append(t3 - t2)
    v, c = 1e3 * np.median(t_vision), 1e3 * np.median(t_corridor)
    print(f"{corridor.__file__}: {len(t_vision)} frames, estimator {v:.2f} ms, corridor pose {c:.2f} ms, "
          f"total {v + c:.2f} ms (medians, CPU)")


if __name__ == "__main__":
    main()
