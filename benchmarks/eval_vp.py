"""Accuracy of the vp_attitude estimator on flight-like fisheye renders (issue 4 targets).

Poses: height 0.8-2.2 m, roll and pitch within +-12 deg, any yaw, anywhere in the
corridors with 0.35 m wall clearance, a third of them within 4 m of the turn. Each frame
is rendered with fisheye_render's Renderer (the render_node's defaults) and estimated with
a prior = truth tilted by Gaussian noise (--prior-noise-deg per axis; in flight the prior is the
previous estimate carried forward by /odom, good to a few tenths of a degree).
Failure = rejected, or error > 5 deg. Prints per-scene and overall figures.

    source scripts/env.sh
    python benchmarks/eval_vp.py --scenes two_corridors,straight_70m --frames 100 --seed 1
    python benchmarks/eval_vp.py --save DIR ...     # also keep PNGs + frames.json
    python benchmarks/eval_vp.py --load DIR [--set vp_threshold=0.12 ...]   # re-evaluate a saved set
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import cv2
import numpy as np
from scipy.spatial.transform import Rotation

from fisheye_camera.camera import FisheyeModel
from fisheye_camera.mount import R_BASE_CAM
from fisheye_render.renderer import Renderer, render_with_retry
from corridor_world.scene import Scene, load_scene
from vp_attitude.estimator import estimate_attitude, frame_rng
from vp_attitude.params import VpParams
from vp_attitude.rotation import rotation_angle_deg

FAIL_DEG = 5.0


def flight_pose(
    scene: Scene, rng: np.random.Generator, tilt_deg: float = 12.0, heights: tuple[float, float] = (0.8, 2.2)
) -> tuple[np.ndarray, np.ndarray]:
    """(R_world_base, p_world_base) of a random flight-like pose inside the scene."""
    while True:
        i = int(rng.integers(len(scene.corridors)))
        c = scene.corridors[i]
        near_turn = len(scene.corridors) > 1 and rng.random() < 1.0 / 3.0
        if near_turn:
            a = rng.uniform(c.length - 4.0, c.length) if i == 0 else rng.uniform(-scene.width / 2, 4.0)
        else:
            a = rng.uniform(0.0, c.length)
        b = rng.uniform(-scene.width / 2, scene.width / 2)
        xy = c.start + a * c.direction + b * c.perp
        if scene.inside(xy) and scene.wall_clearance(xy) > 0.35:
            break
    roll, pitch = np.radians(rng.uniform(-tilt_deg, tilt_deg, 2))
    R_world_base = Rotation.from_euler("ZYX", [rng.uniform(-np.pi, np.pi), pitch, roll]).as_matrix()
    return R_world_base, np.array([xy[0], xy[1], rng.uniform(*heights)])


def render_set(
    scenes: list[str], frames: int, seed: int, model: FisheyeModel, save: Path | None, **pose_kw
) -> list[dict]:
    """Render `frames` poses per scene; returns frame records (with the image under 'rgb')."""
    records = []
    for name in scenes:
        scene = load_scene(name)
        rng = np.random.default_rng([seed, len(records)])
        with Renderer(scene, model) as renderer:
            for k in range(frames):
                R_world_base, p = flight_pose(scene, rng, **pose_kw)
                rgb, _ = render_with_retry(renderer, R_world_base, p)
                rec = dict(
                    file=f"{scene.name}_{k:03d}.png",
                    scene=scene.name,
                    R_cam_world=(R_world_base @ R_BASE_CAM).T.ravel().tolist(),
                    position=p.tolist(),
                    rpy_deg=Rotation.from_matrix(R_world_base).as_euler("ZYX", degrees=True)[::-1].tolist(),
                    rgb=rgb,
                )
                if save is not None:
                    cv2.imwrite(str(save / rec["file"]), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
                records.append(rec)
    if save is not None:
        frames = [{k: v for k, v in r.items() if k != "rgb"} for r in records]
        meta = dict(camera_info=model.camera_info_fields(), frames=frames)
        (save / "frames.json").write_text(json.dumps(meta, indent=1))
    return records


def load_set(folder: Path) -> tuple[FisheyeModel, list[dict]]:
    """A saved set: frames.json and its PNGs."""
    meta = json.loads((folder / "frames.json").read_text())
    info = meta["camera_info"]
    model = FisheyeModel.from_camera_info(info["width"], info["height"], info["k"], info["distortion_model"], info["d"])
    for rec in meta["frames"]:
        rec["rgb"] = cv2.cvtColor(cv2.imread(str(folder / rec["file"])), cv2.COLOR_BGR2RGB)
    return model, meta["frames"]


def evaluate(records: list[dict], model: FisheyeModel, params: VpParams, prior_noise_deg: float, seed: int) -> dict:
    """Per-frame errors and outcomes; prints a summary per scene and overall."""
    rng = np.random.default_rng(seed)
    rows = []
    for k, rec in enumerate(records):
        R = np.asarray(rec["R_cam_world"]).reshape(3, 3)
        prior = Rotation.from_rotvec(np.radians(prior_noise_deg) * rng.standard_normal(3)).as_matrix() @ R
        res = estimate_attitude(rec["rgb"], model, prior, params, frame_rng(params.seed, k))
        err = rotation_angle_deg(res.R_cam_world, R) if res.R_cam_world is not None else float("nan")
        rows.append((rec["scene"], rec["file"], res.accepted, res.reason, err, res.planes_per_direction, res.ms))
    summary = {}
    for name in sorted({r[0] for r in rows}) + ["all"]:
        sel = [r for r in rows if name in ("all", r[0])]
        ok = np.array([r[4] for r in sel if r[2]])
        fails = [r for r in sel if not r[2] or not r[4] <= FAIL_DEG]
        summary[name] = s = dict(
            frames=len(sel),
            failures=len(fails),
            failure_pct=100.0 * len(fails) / len(sel),
            median_deg=float(np.median(ok)) if ok.size else float("nan"),
            p99_deg=float(np.percentile(ok, 99)) if ok.size else float("nan"),
            ms_median=float(np.median([r[6] for r in sel])),
        )
        print(f"{name:>16}: frames {s['frames']} failures {s['failures']} ({s['failure_pct']:.1f} %) "
              f"median {s['median_deg']:.3f} deg p99 {s['p99_deg']:.3f} deg ms {s['ms_median']:.1f}")
        if name == "all":
            for r in fails:
                print(f"    fail {r[1]}: {r[3]} error {r[4]:.2f} deg planes/direction {r[5]}")
    return summary


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", default="two_corridors,straight_70m", help="comma-separated scene names or YAML paths")
    ap.add_argument("--frames", type=int, default=50, help="frames per scene")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--size", nargs=2, type=int, default=[640, 480], metavar=("W", "H"), help="image size to render")
    ap.add_argument("--prior-noise-deg", type=float, default=1.0)
    ap.add_argument("--tilt-deg", type=float, default=12.0, help="roll and pitch uniform within +-this (stress: 20)")
    ap.add_argument("--heights", nargs=2, type=float, default=[0.8, 2.2], metavar=("MIN", "MAX"))
    ap.add_argument("--save", type=Path, help="write the renders and frames.json here")
    ap.add_argument("--load", type=Path, help="evaluate a saved set instead of rendering")
    ap.add_argument("--set", nargs="*", default=[], metavar="NAME=VALUE", help="estimator parameter overrides")
    args = ap.parse_args()
    params = VpParams.load().replace(**dict(kv.split("=", 1) for kv in args.set))
    if args.load is not None:
        model, records = load_set(args.load)
    else:
        model = FisheyeModel.default(*args.size)
        if args.save is not None:
            args.save.mkdir(parents=True, exist_ok=True)
        records = render_set(
            args.scenes.split(","), args.frames, args.seed, model, args.save,
            tilt_deg=args.tilt_deg, heights=tuple(args.heights),
        )
    evaluate(records, model, params, args.prior_noise_deg, args.seed)


if __name__ == "__main__":
    main()
