"""Cost of a real camera, in one run: the lens's remap and the sensor against the frame's render
wall time, and the vision's time per pixel on the real lens's image against the ideal 640x480.

For each camera the same poses along two_corridors' first corridor are rendered with the
long-lived Renderer (as render_node does), developed by SimulatedCamera (remap, sensor), and the
estimator runs on the result (true prior; process CPU time, one core).
Last lines: ``develop_over_render`` per camera, ``vision_us_per_pixel`` per camera.

    source scripts/env.sh && python benchmarks/bench_camera.py [--frames 8] [--repeat 3]
"""
from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # one core: before NumPy loads its BLAS
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
from scipy.spatial.transform import Rotation  # noqa: E402

from corridor_world.scene import load_scene  # noqa: E402
from fisheye_camera.mount import R_BASE_CAM  # noqa: E402
from fisheye_render.camera_sim import CameraSettings, SimulatedCamera  # noqa: E402
from fisheye_render.renderer import Renderer  # noqa: E402
from vp_attitude.estimator import estimate_attitude, frame_rng  # noqa: E402
from vp_attitude.params import VpParams  # noqa: E402

CAMERAS = {
    "ideal 640x480 clean rgb8": CameraSettings(),
    "t265 848x800 realistic mono8": CameraSettings(lens="t265", sensor="realistic", encoding="mono8"),
}


def poses(n: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """Poses along the first corridor with a little attitude and lateral motion."""
    rng = np.random.default_rng(1)
    return [(Rotation.from_euler("xyz", rng.normal(0.0, 3.0, 3), degrees=True).as_matrix(),
             np.array([3.0 + 2.5 * k, rng.uniform(-0.4, 0.4), rng.uniform(1.2, 1.8)])) for k in range(n)]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=8)
    ap.add_argument("--repeat", type=int, default=3, help="vision runs per frame (the median is kept)")
    args = ap.parse_args()
    scene, params = load_scene("two_corridors"), VpParams.load()
    print(f"load {os.getloadavg()[0]:.1f}")
    figures = {}
    print("| camera | render wall ms | remap + sensor ms | ratio | vision ms | vision us / pixel |\n"
          "|---|---|---|---|---|---|")
    for label, settings in CAMERAS.items():
        camera = SimulatedCamera(settings)
        render_s, develop_s, vision_s = [], [], []
        with Renderer(scene, camera.source) as renderer:
            renderer.render(*poses(1)[0])           # POV-Ray's parse
            for k, (R, p) in enumerate(poses(args.frames)):
                start = time.perf_counter()
                raw = renderer.render(R, p)
                render_s.append(time.perf_counter() - start)
                image = camera.develop(raw, k, np.array([0.0, 0.0, 0.3]))
                develop_s.append(camera.last_develop_s)
                R_cam_world = (R @ R_BASE_CAM).T
                runs = []
                for _ in range(args.repeat):
                    start = time.process_time()
                    result = estimate_attitude(image, camera.model, R_cam_world, params, frame_rng(params.seed, k))
                    runs.append(time.process_time() - start)
                vision_s.append(statistics.median(runs))
                assert result.accepted, result.reason
        m = camera.model
        render_ms, develop_ms = 1e3 * statistics.median(render_s), 1e3 * statistics.median(develop_s)
        vision_ms = 1e3 * statistics.median(vision_s)
        print(f"| {label} | {render_ms:.0f} | {develop_ms:.1f} | {develop_ms / render_ms:.3f} | {vision_ms:.1f} | "
              f"{1e3 * vision_ms / (m.width * m.height):.4f} |")
        figures[label] = (develop_ms / render_ms, 1e3 * vision_ms / (m.width * m.height))
    for label, (ratio, per_pixel) in figures.items():
        print(f"develop_over_render {label}: {ratio:.3f}")
        print(f"vision_us_per_pixel {label}: {per_pixel:.4f}")


if __name__ == "__main__":
    main()
