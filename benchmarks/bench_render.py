"""Render benchmark: wall time per frame against POV-Ray's own trace time.

Renders frames of a scene along its first corridor with fisheye_render's
long-lived Renderer (the way render_node does), pausing --gap seconds between
frames as the lockstep does while vision and planner run, and the same poses
with one POV-Ray process per frame (the naive way) for reference.
Last line: ``wall_over_trace R`` = median(wall) / median(trace) of the Renderer.

    source scripts/env.sh && python benchmarks/bench_render.py [--frames 10] [--width 640 --height 480]
"""
from __future__ import annotations

import argparse
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np
from scipy.spatial.transform import Rotation

from corridor_world.scene import load_scene
from fisheye_camera.camera import FisheyeModel
from fisheye_render.renderer import _TRACE_RE, Renderer, RenderQuality
from fisheye_render.sdl import camera_sdl, lights_sdl, scene_sdl


def poses(n: int) -> list[tuple[np.ndarray, np.ndarray]]:
    """Poses along the first corridor with a little attitude and lateral motion."""
    rng = np.random.default_rng(1)
    out = []
    for k in range(n):
        rpy = rng.normal(0.0, 3.0, 3)
        out.append((Rotation.from_euler("xyz", rpy, degrees=True).as_matrix(),
                    np.array([3.0 + 2.5 * k, rng.uniform(-0.4, 0.4), rng.uniform(1.2, 1.8)])))
    return out


def per_process(scene, model, quality, pose) -> tuple[float, float]:
    """One POV-Ray process for one frame: (wall s, trace s)."""
    with tempfile.TemporaryDirectory() as tmp:
        sdl = scene_sdl(scene) + camera_sdl(model, *pose) + lights_sdl()
        Path(tmp, "frame.pov").write_text(sdl)
        start = time.monotonic()
        out = subprocess.run(["povray", "-D", f"+W{model.width}", f"+H{model.height}", *quality.flags(),
                              "+Oframe.png", "frame.pov"], cwd=tmp, capture_output=True, text=True, check=True)
        wall = time.monotonic() - start
    return wall, float(_TRACE_RE.search(out.stderr + out.stdout).group(1))


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scene", default="two_corridors")
    p.add_argument("--frames", type=int, default=10)
    p.add_argument("--width", type=int, default=640)
    p.add_argument("--height", type=int, default=480)
    p.add_argument("--gap", type=float, default=0.3, help="idle seconds between frames (lockstep work)")
    p.add_argument("--baseline-frames", type=int, default=3, help="per-process frames for reference")
    args = p.parse_args()
    scene, model, quality = load_scene(args.scene), FisheyeModel.default(args.width, args.height), RenderQuality()
    path = poses(args.frames)
    walls, traces = [], []
    with Renderer(scene, model, quality) as renderer:
        time.sleep(1.0)
        for k, pose in enumerate(path):
            start = time.monotonic()
            renderer.render(*pose)
            walls.append(time.monotonic() - start)
            traces.append(renderer.last_trace_s)
            print(f"frame {k:2d}  wall {walls[-1]:.3f} s  trace {traces[-1]:.3f} s  ratio {walls[-1] / traces[-1]:.2f}")
            time.sleep(args.gap)
    for k, pose in enumerate(path[:args.baseline_frames]):
        wall, trace = per_process(scene, model, quality, pose)
        print(f"per-process frame {k}  wall {wall:.3f} s  trace {trace:.3f} s  ratio {wall / trace:.2f}")
    w, t = statistics.median(walls), statistics.median(traces)
    print(f"renderer {args.width}x{args.height} {args.scene}: median wall {w:.3f} s, median trace {t:.3f} s, "
          f"mean wall {statistics.mean(walls):.3f} s, mean trace {statistics.mean(traces):.3f} s")
    print(f"wall_over_trace {w / t:.3f}")


if __name__ == "__main__":
    main()
