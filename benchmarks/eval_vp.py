"""Accuracy of vp_attitude_node on flight-like fisheye renders, through the node's topics.

Poses: height 0.8-2.2 m, roll and pitch within +-12 deg, any yaw, anywhere in the
corridors with 0.35 m wall clearance, a third of them within 4 m of the turn. Each frame
is rendered with fisheye_render's Renderer (the render_node's defaults) and sent to a
vp_attitude_node in this process as /fisheye/camera_info, /odom and /fisheye/image_raw,
stamped one vision period apart; /vp_attitude/pose and /vp_attitude/status are read back.
/odom's attitude is the truth rotated (about the world's axes) by white noise of
--prior-noise-deg per axis, redrawn every frame, plus a drift of --prior-drift-deg-per-min
about a fixed random axis; its covariance declares both (sigma^2 = noise^2 + drift angle^2
per axis; all zeros, "no covariance", when both are 0). The node's prior is its own chain:
the previous estimate carried by /odom's relative rotation.
Failure = rejected, or error > 5 deg. Prints per-scene and overall figures for each method.

    source scripts/env.sh
    python benchmarks/eval_vp.py --scenes two_corridors,straight_70m --frames 80 --prior-noise-deg 5
    python benchmarks/eval_vp.py --save DIR ...     # also keep PNGs + frames.json
    python benchmarks/eval_vp.py --load DIR [--set vp_threshold=0.12 ...]   # re-evaluate a saved set
    python benchmarks/eval_vp.py --lens t265 --sensor realistic --encoding mono8 ...   # a real camera
"""
from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

import cv2
import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from scipy.spatial.transform import Rotation
from sensor_msgs.msg import CameraInfo, Image

from corridor_world.scene import Scene, load_scene
from fisheye_camera import contract
from fisheye_camera.camera import FisheyeModel
from fisheye_camera.messages import set_stamp, stamp_ns
from fisheye_camera.mount import R_BASE_CAM
from fisheye_camera.ros import QOS
from fisheye_camera.share import run_defaults
from fisheye_render.camera_sim import ENCODINGS, CameraSettings, SimulatedCamera, render_cost
from fisheye_render.renderer import Renderer, render_with_retry
from vp_attitude.node import VpAttitudeNode
from vp_attitude.params import METHODS, VpParams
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
    scenes: list[str], frames: int, seed: int, camera: SimulatedCamera, save: Path | None, rate_sigma: float = 0.0,
    **pose_kw
) -> list[dict]:
    """Render `frames` poses per scene through the camera (lens, sensor; body rates of `rate_sigma`
    rad/s per axis for the motion blur); returns frame records (with the image under 'rgb')."""
    records = []
    model = camera.model
    for name in scenes:
        scene = load_scene(name)
        rng = np.random.default_rng([seed, len(records)])
        # no lockstep waits here: a generous timeout, so a loaded machine does not end the run
        with Renderer(scene, camera.source, timeout_s=60.0 * render_cost(camera.source)) as renderer:
            for k in range(frames):
                R_world_base, p = flight_pose(scene, rng, **pose_kw)
                render, _ = render_with_retry(renderer, R_world_base, p)
                rgb = camera.develop(render, len(records), rate_sigma * rng.standard_normal(3))
                rec = dict(
                    file=f"{scene.name}_{k:03d}.png",
                    scene=scene.name,
                    R_cam_world=(R_world_base @ R_BASE_CAM).T.ravel().tolist(),
                    position=p.tolist(),
                    rpy_deg=Rotation.from_matrix(R_world_base).as_euler("ZYX", degrees=True)[::-1].tolist(),
                    rgb=rgb,
                )
                if save is not None:
                    cv2.imwrite(str(save / rec["file"]), rgb if rgb.ndim == 2 else cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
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
        image = cv2.imread(str(folder / rec["file"]), cv2.IMREAD_UNCHANGED)
        rec["rgb"] = image if image.ndim == 2 else cv2.cvtColor(image, cv2.COLOR_BGR2RGB)
    return model, meta["frames"]


class NodeDriver:
    """A vp_attitude_node and a peer that feeds it frames and waits for each frame's status."""

    def __init__(self, overrides: dict) -> None:
        self.ctx = rclpy.Context()
        rclpy.init(context=self.ctx)
        self.node = VpAttitudeNode(context=self.ctx, parameter_overrides=[Parameter(k, value=v)
                                                                          for k, v in overrides.items()])
        self.peer = rclpy.create_node("eval_vp_peer", context=self.ctx)
        self.pubs = {t: self.peer.create_publisher(m, t, QOS) for t, m in (
            (contract.CAMERA_INFO, CameraInfo), (contract.ODOM, Odometry), (contract.IMAGE, Image))}
        self.poses: dict[int, PoseStamped] = {}
        self.statuses: dict[int, dict] = {}
        self.peer.create_subscription(PoseStamped, contract.VP_POSE,
                                      lambda m: self.poses.update({stamp_ns(m.header.stamp): m}), QOS)
        self.peer.create_subscription(DiagnosticArray, contract.VP_STATUS, self._on_status, QOS)
        self.executor = SingleThreadedExecutor(context=self.ctx)
        for n in (self.node, self.peer):
            self.executor.add_node(n)
        self._spin_until(lambda: all(p.get_subscription_count() > 0 for p in self.pubs.values()), 20.0)

    def _on_status(self, msg: DiagnosticArray) -> None:
        if not msg.status or msg.status[0].name != contract.VISION_FRAME_STATUS:
            return
        s = msg.status[0]
        self.statuses[stamp_ns(msg.header.stamp)] = {"message": s.message, **{kv.key: kv.value for kv in s.values}}

    def _spin_until(self, done, timeout_s: float) -> None:
        deadline = time.monotonic() + timeout_s
        while not done():
            if time.monotonic() > deadline:
                raise TimeoutError("vp_attitude_node did not answer")
            self.executor.spin_once(timeout_sec=0.05)

    def frame(self, t_ns: int, info: CameraInfo, odom: Odometry, image: Image) -> tuple[dict, PoseStamped | None]:
        for msg in (info, odom, image):
            set_stamp(msg.header.stamp, t_ns)
        self.pubs[contract.CAMERA_INFO].publish(info)
        self.pubs[contract.ODOM].publish(odom)
        self.pubs[contract.IMAGE].publish(image)
        self._spin_until(lambda: t_ns in self.statuses, 30.0)
        self._spin_until(lambda: self.statuses[t_ns]["message"] != "accepted" or t_ns in self.poses, 5.0)
        return self.statuses[t_ns], self.poses.get(t_ns)

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()
        self.peer.destroy_node()
        rclpy.shutdown(context=self.ctx)


def odometry(R_cam_world: np.ndarray, error_rotvec: np.ndarray, sigma_rad: float) -> Odometry:
    """/odom whose attitude is the truth rotated by error_rotvec about the world's axes."""
    R_world_base = Rotation.from_rotvec(error_rotvec).as_matrix() @ R_cam_world.T @ R_BASE_CAM.T
    msg = Odometry()
    msg.header.frame_id, msg.child_frame_id = "world", "base_link"
    o = msg.pose.pose.orientation
    o.x, o.y, o.z, o.w = (float(v) for v in Rotation.from_matrix(R_world_base).as_quat())
    cov = np.zeros((6, 6))
    cov[3:, 3:] = sigma_rad**2 * np.eye(3)
    msg.pose.covariance = cov.ravel().tolist()
    return msg


def image_message(rgb: np.ndarray) -> Image:
    """rgb8, or mono8 for a (H, W) image."""
    channels = 1 if rgb.ndim == 2 else 3
    msg = Image(height=rgb.shape[0], width=rgb.shape[1], encoding="mono8" if channels == 1 else "rgb8",
                step=rgb.shape[1] * channels)
    msg.header.frame_id = "fisheye_optical_frame"
    msg.data = np.ascontiguousarray(rgb).tobytes()
    return msg


def camera_info_message(model: FisheyeModel) -> CameraInfo:
    f = model.camera_info_fields()
    msg = CameraInfo(width=f["width"], height=f["height"], distortion_model=f["distortion_model"])
    msg.d, msg.k, msg.r, msg.p = f["d"], f["k"], f["r"], f["p"]
    msg.header.frame_id = "fisheye_optical_frame"
    return msg


def run_node(records: list[dict], model: FisheyeModel, overrides: dict, args: argparse.Namespace) -> list[tuple]:
    """(scene, file, accepted, reason, error_deg, planes_per_direction, ms) per frame, in order."""
    rng = np.random.default_rng(args.seed)
    axis = rng.standard_normal(3)
    axis /= np.linalg.norm(axis)
    period_ns = contract.period_ns(args.period_s)
    driver = NodeDriver(overrides)
    rows = []
    try:
        for k, rec in enumerate(records):
            t_ns = (k + 1) * period_ns
            R = np.asarray(rec["R_cam_world"]).reshape(3, 3)
            drift = np.radians(args.prior_drift_deg_per_min) * t_ns / 60e9
            error = np.radians(args.prior_noise_deg) * rng.standard_normal(3) + drift * axis
            sigma = float(np.hypot(np.radians(args.prior_noise_deg), drift))
            status, pose = driver.frame(t_ns, camera_info_message(model), odometry(R, error, sigma),
                                        image_message(rec["rgb"]))
            err = float("nan")
            if pose is not None:
                q = pose.pose.orientation
                err = rotation_angle_deg(Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix(), R)
            rows.append((rec["scene"], rec["file"], pose is not None, status["message"], err,
                         status.get("planes_per_direction"), float(status["ms"])))
    finally:
        driver.close()
    return rows


def summarise(method: str, rows: list[tuple]) -> dict:
    """Per-scene and overall figures; prints one line each, and the failures."""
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
        print(f"| {method} | {name} | {s['frames']} | {s['failures']} ({s['failure_pct']:.1f} %) | "
              f"{s['median_deg']:.3f} | {s['p99_deg']:.3f} | {s['ms_median']:.1f} |")
        if name == "all":
            for r in fails:
                print(f"    fail {r[1]}: {r[3]} error {r[4]:.2f} deg planes/direction {r[5]}")
    return summary


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", default="two_corridors,straight_70m", help="comma-separated scene names or YAML paths")
    ap.add_argument("--frames", type=int, default=50, help="frames per scene")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--size", nargs=2, type=int, default=[640, 480], metavar=("W", "H"),
                    help="image size to render (the ideal lens)")
    ap.add_argument("--lens", default="ideal", help="ideal, a lens profile or a calibration .yaml (run.yaml's lens)")
    ap.add_argument("--sensor", default="clean", help="clean, realistic or a .yaml (run.yaml's sensor)")
    ap.add_argument("--encoding", default="rgb8", choices=ENCODINGS)
    ap.add_argument("--rate-sigma", type=float, default=0.2,
                    help="body rates per axis for the sensor's motion blur, rad/s")
    ap.add_argument("--prior-noise-deg", type=float, default=1.0, help="/odom attitude white noise, sigma per axis")
    ap.add_argument("--prior-drift-deg-per-min", type=float, default=0.0, help="/odom attitude drift rate")
    ap.add_argument("--period-s", type=float, default=run_defaults()["vision_period_s"],
                    help="sim time between frames (default: the vision period)")
    ap.add_argument("--methods", default=",".join(METHODS), help=f"comma-separated, of {METHODS}")
    ap.add_argument("--tilt-deg", type=float, default=12.0, help="roll and pitch uniform within +-this (stress: 20)")
    ap.add_argument("--heights", nargs=2, type=float, default=[0.8, 2.2], metavar=("MIN", "MAX"))
    ap.add_argument("--save", type=Path, help="write the renders and frames.json here")
    ap.add_argument("--load", type=Path, help="evaluate a saved set instead of rendering")
    ap.add_argument("--set", nargs="*", default=[], metavar="NAME=VALUE", help="node parameter overrides")
    ap.add_argument("--json", type=Path, help="write the summaries here")
    args = ap.parse_args()
    overrides = dict(kv.split("=", 1) for kv in args.set)
    typed = VpParams.load().replace(**overrides)
    overrides = {k: getattr(typed, k) for k in overrides}
    if args.load is not None:
        model, records = load_set(args.load)
    else:
        camera = SimulatedCamera(CameraSettings(args.lens, args.sensor, args.encoding, *args.size, seed=args.seed))
        model = camera.model
        if args.save is not None:
            args.save.mkdir(parents=True, exist_ok=True)
        records = render_set(
            args.scenes.split(","), args.frames, args.seed, camera, args.save, args.rate_sigma,
            tilt_deg=args.tilt_deg, heights=tuple(args.heights),
        )
    print(f"lens {args.lens}, sensor {args.sensor}, {model.width}x{model.height} {args.encoding}; "
          f"prior noise {args.prior_noise_deg} deg/axis, drift {args.prior_drift_deg_per_min} deg/min, "
          f"period {args.period_s} s, load {os.getloadavg()[0]:.1f}")
    print("| method | set | frames | failures | median deg | p99 deg | ms median |\n|---|---|---|---|---|---|---|")
    summaries = {m: summarise(m, run_node(records, model, {**overrides, "method": m}, args))
                 for m in args.methods.split(",")}
    if args.json is not None:
        args.json.write_text(json.dumps(summaries, indent=1))


if __name__ == "__main__":
    main()
