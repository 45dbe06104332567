"""A fisheye frame of eval_corridor's track with the corridor pose's side lines drawn on it, after
the vision core has run on the track's frames up to it: the junction picked per side (green), the
lines the frames so far call markings (red: floor joints continuing beyond them), the other long
floor lines (yellow).

    source scripts/env.sh
    python benchmarks/plot_junctions.py benchmarks/scenes/furnished_factory_lanes.yaml 5 docs/furnished_junctions.png
"""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import eval_corridor as ec  # noqa: E402

from corridor_world.scene import load_scene  # noqa: E402
from fisheye_camera.mount import R_BASE_CAM, p_world_cam  # noqa: E402
from fisheye_render.camera_sim import CameraSettings, SimulatedCamera  # noqa: E402
from vp_attitude import corridor  # noqa: E402
from vp_attitude.corridor_track import MARKING_LLR  # noqa: E402
from vp_attitude.params import VpParams  # noqa: E402

COLOURS = {"junction": (40, 220, 40), "marking": (40, 40, 255), "other": (40, 220, 240)}  # BGR


def draw_line(image: np.ndarray, model, R_C_cam: np.ndarray, y: float, h: float, colour) -> None:
    """The floor line at lateral y (corridor frame C, camera at the origin) from 6 m behind to 12 m ahead."""
    pts = np.array([[x, y, -h] for x in np.linspace(-6.0, 12.0, 200)])
    px = model.project(pts @ R_C_cam)
    px = px[np.all(np.isfinite(px), axis=1)].round().astype(np.int32)
    cv2.polylines(image, [px.reshape(-1, 1, 2)], False, colour, 2, cv2.LINE_AA)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scene")
    ap.add_argument("frame", type=int)
    ap.add_argument("out", type=Path)
    ap.add_argument("--cache", type=Path, default=Path(os.environ.get("TMPDIR", "/tmp")) / "eval_corridor")
    args = ap.parse_args()
    scene = load_scene(args.scene)
    camera = SimulatedCamera(CameraSettings())
    poses = ec.track(scene, 1.0, np.random.default_rng([0, 7]))
    images = ec.rendered(scene, args.scene, poses, camera, args.cache)[:args.frame + 1]
    params = corridor.CorridorParams(**ec.corridor_defaults())
    tracker = corridor.CorridorTracker(params)
    ec.run_scene(scene, poses[:args.frame + 1], images, camera.model, VpParams.load(), params, 0.0, 0, tracker)
    R_wb, p_wb, _ = poses[args.frame]
    h = float(p_world_cam(R_wb, p_wb)[2])
    R_C_cam, _, _ = corridor.corridor_frame((R_wb @ R_BASE_CAM).T)
    image = images[-1]
    out = image.copy() if image.ndim == 3 else cv2.cvtColor(image, cv2.COLOR_GRAY2BGR)
    for side, seen in tracker.markings.lines.items():
        for line in seen:
            if line.unseen == 0:
                colour = COLOURS["marking" if line.llr > MARKING_LLR else "other"]
                draw_line(out, camera.model, R_C_cam, line.position, h, colour)
        pick = tracker.tracks.get(f"floor{side:+.0f}")
        if pick is not None and pick.value is not None:
            draw_line(out, camera.model, R_C_cam, pick.value, h, COLOURS["junction"])
    cv2.imwrite(str(args.out), out)
    print(f"{args.out}: {scene.name} frame {args.frame}")


if __name__ == "__main__":
    main()
