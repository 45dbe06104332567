"""Accuracy of the corridor pose (lateral offset, end wall) on flight-like fisheye sequences.

Each scene is flown as a scripted track: down the first corridor's centre line with a slow
lateral weave (+-0.15 m) and height wave (1.4-1.6 m), small tilts and yaw noise, one frame per
--step-m; at the turn point the yaw turns by 90 deg in three frames; then down the next
corridor. The odometry is the truth plus a random-walk drift of --drift-m per frame. The
frames run through the vision core exactly as vp_attitude_node runs them (estimate_attitude,
then corridor_pose with its tracker), without ROS. Rendered frames are cached in --cache.

    source scripts/env.sh
    python benchmarks/eval_corridor.py --scenes benchmarks/scenes/furnished_*.yaml --resolution 640x480
    python benchmarks/eval_corridor.py ... --set corridor.near_m=2.5 --set canny_low=8
"""
from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import time
from pathlib import Path

import cv2
import numpy as np
import yaml
from scipy.spatial.transform import Rotation

from corridor_world.scene import Scene, load_scene, scene_path
from fisheye_camera.mount import R_BASE_CAM, p_world_cam
from fisheye_camera.share import share_dir
from fisheye_render.camera_sim import CameraSettings, SimulatedCamera, render_cost
from fisheye_render.renderer import Renderer, render_with_retry
from vp_attitude.corridor import CorridorParams, CorridorTracker, FrameLines, corridor_pose
from vp_attitude.estimator import estimate_attitude, frame_rng
from vp_attitude.params import VpParams
from vp_attitude.prediction import AttitudePredictor, OdomAttitude
from vp_attitude.uncertainty import isotropic

END_BINS_M = (0.0, 3.0, 6.0, 9.0, 12.0, 15.0)


def track(scene: Scene, step_m: float, rng: np.random.Generator) -> list[tuple[np.ndarray, np.ndarray, int]]:
    """(R_world_base, p_world_base, corridor index) of the scripted flight."""
    poses = []
    w = scene.width
    for i, c in enumerate(scene.corridors):
        heading = np.arctan2(c.direction[1], c.direction[0])
        last = i == len(scene.corridors) - 1
        a_end = c.length - (2.5 if last else w / 2)
        for a in np.arange(1.0 if i == 0 else w / 2 + 1.0, a_end + 1e-9, step_m):
            b = 0.15 * np.sin(2 * np.pi * a / 11.0) * min(1.0, 0.5 * w / 1.0) + rng.normal(0, 0.02)
            z = 1.5 + 0.1 * np.sin(2 * np.pi * a / 7.0)
            yaw = heading + np.radians(rng.normal(0, 2.0))
            roll, pitch = np.radians(rng.normal(0, 2.0, 2))
            R = Rotation.from_euler("ZYX", [yaw, pitch, roll]).as_matrix()
            xy = c.start + a * c.direction + b * c.perp
            poses.append((R, np.array([xy[0], xy[1], z]), i))
        if not last:
            nxt = scene.corridors[i + 1]
            turn = np.arctan2(nxt.direction[1], nxt.direction[0]) - heading
            turn = np.angle(np.exp(1j * turn))
            xy = c.start + (c.length - w / 2) * c.direction
            for f in (0.33, 0.67):
                R = Rotation.from_euler("ZYX", [heading + f * turn, 0.0, 0.0]).as_matrix()
                poses.append((R, np.array([xy[0], xy[1], 1.5]), i))
    return poses


def truth(scene: Scene, i: int, cam: np.ndarray) -> tuple[float, float, float]:
    """True lateral offset (+ left), end-wall distance and height of the camera in corridor i."""
    c = scene.corridors[i]
    d = cam[:2] - c.start
    return float(d @ c.perp), float(c.length - d @ c.direction), float(cam[2])


def rendered(scene: Scene, source: str, poses: list, camera: SimulatedCamera, cache: Path) -> list[np.ndarray]:
    """The track's frames, from the cache when rendered before with the same poses and camera."""
    files_text = [scene_path(source).read_text()] + ([scene.include_sdl.read_text()] if scene.include_sdl else [])
    key = hashlib.sha1(json.dumps([files_text, [p[1].round(6).tolist() for p in poses],
                                   [p[0].round(9).ravel().tolist() for p in poses],
                                   camera.model.camera_info_fields()], default=str).encode()).hexdigest()[:12]
    folder = cache / f"{scene.name}_{key}"
    files = [folder / f"{k:03d}.png" for k in range(len(poses))]
    if all(f.exists() for f in files):
        return [cv2.imread(str(f), cv2.IMREAD_UNCHANGED) for f in files]
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    with Renderer(scene, camera.source, timeout_s=60.0 * render_cost(camera.source)) as renderer:
        for k, (R, p, _) in enumerate(poses):
            image = camera.develop(render_with_retry(renderer, R, p)[0], k)
            if image.ndim == 3:
                image = cv2.cvtColor(image, cv2.COLOR_RGB2BGR)
            cv2.imwrite(str(files[k]), image)
            out.append(image)
            print(f"\r  rendered {k + 1}/{len(poses)} of {scene.name}", end="", flush=True)
    print()
    return out


def run_scene(scene: Scene, poses: list, images: list, model, vp: VpParams, cp: CorridorParams,
              drift_m: float, seed: int, tracker: CorridorTracker | None = None) -> list[dict]:
    """One record per frame: truth, the corridor pose, and the vision's ms (`tracker`: the corridor
    pose's memory, left as the last frame left it; a new one if None)."""
    rng = np.random.default_rng(seed)
    predictor, tracker = AttitudePredictor(), tracker if tracker is not None else CorridorTracker(cp)
    drift = np.zeros(3)
    rows = []
    for k, ((R_wb, p_wb, i), image) in enumerate(zip(poses, images)):
        drift[:2] += rng.normal(0.0, drift_m, 2)
        gray = image if image.ndim == 2 else cv2.cvtColor(image, cv2.COLOR_BGR2GRAY)
        R_cw = (R_wb @ R_BASE_CAM).T
        odom = OdomAttitude(R_cw, isotropic(0.5))
        prior = predictor.predict(odom, isotropic(vp.default_prior_sigma_deg))
        t_ns = k * 1_000_000_000
        result = estimate_attitude(gray, model, prior.R_cam_world, vp, frame_rng(vp.seed, t_ns), prior.cov_world)
        predictor.update(result.as_prior(), odom, vp.reinit_after_rejections)
        cam = p_world_cam(R_wb, p_wb)
        lat_t, end_t, h_t = truth(scene, i, cam)
        row = dict(k=k, corridor=i, accepted=result.accepted, vision_ms=result.ms, corridor_ms=np.nan,
                   lateral_true=lat_t, end_true=end_t, lateral=np.nan, end=np.nan, width=np.nan, source=result.reason)
        if result.accepted:
            lines = FrameLines(result.plane_normals, result.plane_labels, model.lift(result.edge_pixels),
                               result.edge_plane, result.R_cam_world, math.radians(result.pixel_deg))
            p_odom = cam + drift
            t0 = time.perf_counter()
            pose = corridor_pose(lines, p_odom, R_cw.T, 1e-4, tracker)
            row["corridor_ms"] = 1e3 * (time.perf_counter() - t0)
            axis_ok = np.allclose(np.eye(2)[pose.along_axis] * pose.along_sign, scene.corridors[i].direction)
            if axis_ok:
                row |= dict(lateral=pose.lateral_m, end=pose.end_m, width=pose.width_m, source=pose.lateral_source)
            else:
                row |= dict(source="other_axis")
        rows.append(row)
    return rows


def end_errors(rows: list[dict]) -> dict[str, tuple[np.ndarray, int]]:
    """Per END_BINS_M range bin of the true distance: the end wall's |error| % of the frames that saw
    it, and the bin's frame count."""
    seen = np.array([r["end"] for r in rows], float)
    end_t = np.array([r["end_true"] for r in rows], float)
    pct = np.abs(100.0 * (seen - end_t) / end_t)
    out = {}
    for lo, hi in zip(END_BINS_M[:-1], END_BINS_M[1:]):
        m = (end_t >= lo) & (end_t < hi)
        out[f"{lo:.0f}-{hi:.0f}"] = (pct[m & np.isfinite(pct)], int(m.sum()))
    return out


def summarise(name: str, rows: list[dict], width: float) -> dict:
    """Lateral error median/p95/max, share seen, end-wall error per distance bin."""
    lat = np.array([r["lateral"] - r["lateral_true"] for r in rows if np.isfinite(r["lateral"])])
    bins = {k: f"{np.median(v):.1f}/{v.max():.1f} ({len(v)}/{n})" if len(v) else f"- (0/{n})"
            for k, (v, n) in end_errors(rows).items()}
    widths = np.array([r["width"] for r in rows if np.isfinite(r["width"])])
    return dict(
        scene=name, frames=len(rows), accepted=sum(r["accepted"] for r in rows),
        lateral_seen=len(lat),
        lat_med=float(np.median(np.abs(lat))) if len(lat) else np.nan,
        lat_p95=float(np.percentile(np.abs(lat), 95)) if len(lat) else np.nan,
        lat_max=float(np.max(np.abs(lat))) if len(lat) else np.nan,
        width_err=float(np.median(widths) - width) if len(widths) else np.nan,
        vision_ms=float(np.median([r["vision_ms"] for r in rows])),
        corridor_ms=float(np.nanmedian([r["corridor_ms"] for r in rows])),
        end_bins=bins,
    )


def print_end_pooled(records: dict[str, list[dict]]) -> None:
    """The end wall's |error| % over every scene's frames, per range bin: median and 90th percentile."""
    out = [f"{k}: {np.median(v):.1f}/{np.percentile(v, 90):.1f} ({len(v)})"
           for k, (v, _) in end_errors([r for rs in records.values() for r in rs]).items() if len(v)]
    if out:
        print("all: end-wall |err| % median/p90 (frames) per range m  " + "  ".join(out))


def corridor_defaults() -> dict:
    """The corridor pose's parameters in config/corridor.yaml."""
    data = yaml.safe_load((share_dir("vp_attitude") / "config" / "corridor.yaml").read_text())
    return data["vp_attitude_node"]["ros__parameters"]["corridor"]


def parse_set(items: list[str]) -> tuple[dict, dict]:
    """--set name=value (VpParams) and corridor.name=value (CorridorParams)."""
    vp, cor = {}, {}
    for item in items:
        k, v = item.split("=", 1)
        (cor if k.startswith("corridor.") else vp)[k.removeprefix("corridor.")] = yaml.safe_load(v)
    return vp, cor


def frames_parser(doc: str) -> argparse.ArgumentParser:
    """A command line over the tracks' frames: --scenes, --resolution and --cache (the rendered frames)."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("--scenes", nargs="+", required=True)
    ap.add_argument("--resolution", default="640x480")
    ap.add_argument("--cache", type=Path, default=Path(os.environ.get("TMPDIR", "/tmp")) / "eval_corridor")
    return ap


def simulated_camera(resolution: str, lens: str = "ideal") -> SimulatedCamera:
    """The simulated camera of a WxH resolution."""
    w, h = (int(v) for v in resolution.split("x"))
    return SimulatedCamera(CameraSettings(lens=lens, width=w, height=h))


def main() -> None:
    ap = frames_parser(__doc__)
    ap.add_argument("--lens", default="ideal")
    ap.add_argument("--step-m", type=float, default=1.0)
    ap.add_argument("--drift-m", type=float, default=0.02)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--set", action="append", default=[])
    ap.add_argument("--json", type=Path, help="write every frame's record here")
    ap.add_argument("--verbose", action="store_true", help="print every frame")
    args = ap.parse_args()
    camera = simulated_camera(args.resolution, args.lens)
    vp_over, cor_over = parse_set(args.set)
    vp = VpParams.load().replace(**vp_over)
    cp = CorridorParams(**(corridor_defaults() | cor_over))
    summaries, records = [], {}
    for name in args.scenes:
        scene = load_scene(name)
        poses = track(scene, args.step_m, np.random.default_rng([args.seed, 7]))
        images = rendered(scene, name, poses, camera, args.cache)
        rows = run_scene(scene, poses, images, camera.model, vp, cp, args.drift_m, args.seed)
        records[scene.name] = rows
        if args.verbose:
            for r in rows:
                print(f"  {r['k']:3d} c{r['corridor']} {r['source']:12s} lat {r['lateral']:+.3f} "
                      f"(true {r['lateral_true']:+.3f}) end {r['end']:6.2f} (true {r['end_true']:6.2f}) "
                      f"w {r['width']:.2f}")
        summaries.append(summarise(scene.name, rows, scene.width))
    print(f"{'scene':28s} {'frames':>6s} {'acc':>4s} {'lat':>4s} {'med':>6s} {'p95':>6s} {'max':>6s} "
          f"{'w_err':>6s} {'ms':>5s} {'c_ms':>5s}  end-wall |err| % median/max (seen/frames) per range m")
    for s in summaries:
        print(f"{s['scene']:28s} {s['frames']:6d} {s['accepted']:4d} {s['lateral_seen']:4d} {s['lat_med']:6.3f} "
              f"{s['lat_p95']:6.3f} {s['lat_max']:6.3f} {s['width_err']:+6.3f} {s['vision_ms']:5.1f} "
              f"{s['corridor_ms']:5.1f}  "
              + "  ".join(f"{k}: {v}" for k, v in s["end_bins"].items()))
    all_lat = np.array([r["lateral"] - r["lateral_true"] for rows in records.values() for r in rows
                        if np.isfinite(r["lateral"])])
    if len(all_lat):
        a = np.abs(all_lat)
        print(f"all: lateral |err| median {np.median(a):.3f} m, p95 {np.percentile(a, 95):.3f} m, "
              f"max {np.max(a):.3f} m over {len(a)} frames")
    print_end_pooled(records)
    if args.json:
        args.json.write_text(json.dumps(records, indent=0, default=float))


if __name__ == "__main__":
    main()
