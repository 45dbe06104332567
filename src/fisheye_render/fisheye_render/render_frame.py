"""CLI: render one fisheye frame with base_link at a world pose, plus its CameraInfo YAML.

render_frame --xyz X Y Z --rpy R P Y -o PATH.png --camera-info PATH.yaml [--scene NAME]
(roll, pitch, yaw in degrees, extrinsic x-y-z = R_world_base = Rz(Y) Ry(P) Rx(R)).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import cv2
import yaml
from scipy.spatial.transform import Rotation

from corridor_world.scene import load_scene
from fisheye_camera.camera import FisheyeModel

from .renderer import PovrayMissing, Renderer, RenderError, RenderQuality, render_with_retry


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    p = argparse.ArgumentParser(prog="render_frame", description=__doc__.splitlines()[0])
    p.add_argument("--xyz", nargs=3, type=float, required=True, metavar=("X", "Y", "Z"))
    p.add_argument("--rpy", nargs=3, type=float, required=True, metavar=("R", "P", "Y"), help="degrees")
    p.add_argument("-o", "--output", required=True, type=Path, help="PNG path")
    p.add_argument("--camera-info", required=True, type=Path, help="CameraInfo YAML path")
    p.add_argument("--scene", default="two_corridors", help="scene name or YAML path")
    p.add_argument("--width", type=int, default=640)
    p.add_argument("--height", type=int, default=480)
    p.add_argument("--fov-deg", type=float, default=185.0)
    p.add_argument("--antialias", action="store_true")
    p.add_argument("--timeout", type=float, default=60.0, help="render timeout, seconds")
    return p.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        scene = load_scene(args.scene)
    except ValueError as exc:
        print(f"render_frame: {exc}", file=sys.stderr)
        return 2
    model = FisheyeModel.default(args.width, args.height, args.fov_deg)
    R_world_base = Rotation.from_euler("xyz", args.rpy, degrees=True).as_matrix()
    try:
        with Renderer(scene, model, RenderQuality(antialias=args.antialias), timeout_s=args.timeout) as r:
            image, _ = render_with_retry(r, R_world_base, args.xyz)
            trace_s = r.last_trace_s
    except (PovrayMissing, RenderError) as exc:
        print(f"render_frame: {exc}", file=sys.stderr)
        return 1
    args.output.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(args.output), image[:, :, ::-1]):
        print(f"render_frame: cannot write {args.output}", file=sys.stderr)
        return 1
    args.camera_info.parent.mkdir(parents=True, exist_ok=True)
    args.camera_info.write_text(yaml.safe_dump(model.calibration_yaml(), sort_keys=False))
    print(f"render_frame: wrote {args.output} ({args.width}x{args.height}, trace {trace_s:.3f} s) "
          f"and {args.camera_info}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
