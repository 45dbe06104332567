"""A fisheye frame of eval_corridor's track with the corridor pose's side lines drawn on it: the
junction picked per side (green), the lines the floor texture calls markings (red), the other long floor lines (yellow).

    source scripts/env.sh
    python benchmarks/plot_junctions.py benchmarks/scenes/furnished_factory_lanes.yaml 5 docs/furnished_junctions.png
"""
from __future__ import annotations

import argparse
import math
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
from vp_attitude import corridor, junctions  # noqa: E402
from vp_attitude.corridor_track import SKIRTING_M  # noqa: E402
from vp_attitude.estimator import estimate_attitude, frame_rng  # noqa: E402
from vp_attitude.params import VpParams  # noqa: E402
from vp_attitude.uncertainty import isotropic  # noqa: E402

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
    image = ec.rendered(scene, args.scene, poses, camera, args.cache)[args.frame]
    R_wb, p_wb, _ = poses[args.frame]
    R_cw = (R_wb @ R_BASE_CAM).T
    gray = cv2.cvtColor(image, cv2.COLOR_BGR2GRAY) if image.ndim == 3 else image
    result = estimate_attitude(gray, camera.model, R_cw, VpParams.load(), frame_rng(0, args.frame), isotropic(0.5))
    params = corridor.CorridorParams(**ec.corridor_defaults())
    h = float(p_world_cam(R_wb, p_wb)[2])
    R_C_cam, axis, _ = corridor.corridor_frame(result.R_cam_world)
    rays_C = camera.model.lift(result.edge_pixels) @ R_C_cam.T
    grouped = junctions.rays_by_plane(rays_C, result.edge_plane)
    cands = junctions.candidates(result.plane_normals @ R_C_cam.T, grouped, np.flatnonzero(result.plane_labels == axis),
                                 0, True, h, params)
    texture = junctions.floor_texture(rays_C, result.edge_plane, result.plane_labels, axis, h,
                                      math.sin(math.radians(params.min_depression_deg)))
    out = image.copy() if image.ndim == 3 else cv2.cvtColor(image, cv2.COLOR_GRAY2BGR)
    for side in (1.0, -1.0):
        own = junctions.physical_lines([c for c in cands if c.position * side > 0.0 and c.lo <= params.near_m
                                        and c.hi >= -params.near_m], 0.5 * params.side_gate_m)
        pick = junctions.side_junction(cands, side, params, texture, junctions.MIN_TEXTURE,
                                       (SKIRTING_M, h, 1.0 / camera.model.f, False)).line
        for c in own:
            kind = junctions.verdict(c.position, texture, junctions.MIN_TEXTURE).kind
            picked = pick is not None and abs(c.position - pick.position) < 1e-9
            colour = COLOURS["junction"] if picked else COLOURS["marking" if kind == "marking" else "other"]
            draw_line(out, camera.model, R_C_cam, c.position, h, colour)
    cv2.imwrite(str(args.out), out)
    print(f"{args.out}: {scene.name} frame {args.frame}")


if __name__ == "__main__":
    main()
