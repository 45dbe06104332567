"""`estimate IMAGE --camera-info YAML [--prior-rpy R P Y] [--debug PATH.png]`: one image, one estimate."""
from __future__ import annotations

import argparse
import sys

import cv2
import numpy as np
import yaml
from scipy.spatial.transform import Rotation

from fisheye_camera.camera import FisheyeModel
from fisheye_camera.mount import R_world_cam, mount_rotation

from .estimator import draw_debug, estimate_attitude, frame_rng
from .params import MOUNT_PARAMETER, VpParams, load_parameter_dict
from .uncertainty import isotropic

ROUGH_PRIOR_SIGMA_DEG = 45.0
"""The CLI's prior is a rough guess: it labels the axes (any labelling within 45 deg of it is the
nearest one) but, with this sigma per axis, neither gates the jump nor picks the triad."""


def load_camera_info(path: str) -> FisheyeModel:
    """A camera_calibration_parsers YAML (image_width, camera_matrix, ...), a Kalibr camchain
    (pinhole-equi), or CameraInfo fields (width, k, d, ...)."""
    with open(path, encoding="utf-8") as fh:
        data = yaml.safe_load(fh)
    try:
        if "k" not in data:
            return FisheyeModel.from_calibration(data)
        return FisheyeModel.from_camera_info(
            data["width"], data["height"], data["k"], data["distortion_model"], data["d"]
        )
    except (KeyError, TypeError) as exc:
        raise ValueError(f"{path}: not a camera calibration / CameraInfo YAML ({exc})") from exc


def vehicle_rpy_deg(R_cam_world: np.ndarray, R_base_cam: np.ndarray) -> np.ndarray:
    """Roll, pitch, yaw (deg, ZYX) of R_world_base = R_cam_world^T R_base_cam^T."""
    R_world_base = R_cam_world.T @ R_base_cam.T
    yaw, pitch, roll = Rotation.from_matrix(R_world_base).as_euler("ZYX", degrees=True)
    return np.array([roll, pitch, yaw])


def main(argv: list[str] | None = None) -> int:
    """Print R_cam_world (quaternion x y z w), the vehicle's roll/pitch/yaw and the planes per direction."""
    ap = argparse.ArgumentParser(prog="estimate", description=__doc__)
    ap.add_argument("image", help="fisheye image (PNG/JPEG, colour or grey)")
    ap.add_argument("--camera-info", required=True, help="calibration YAML (equidistant model)")
    ap.add_argument("--prior-rpy", nargs=3, type=float, default=[0.0, 0.0, 0.0], metavar=("R", "P", "Y"),
                    help="predicted vehicle roll pitch yaw in degrees, only to label the directions: it must be within "
                         "45 deg of the truth (default level, yaw 0); the node's jump check is not applied")
    ap.add_argument("--params", help="params YAML with a vp_attitude_node section (default: the installed one)")
    ap.add_argument("--debug", metavar="PATH.png", help="write the debug image here")
    args = ap.parse_args(argv)

    bgr = cv2.imread(args.image, cv2.IMREAD_COLOR)
    if bgr is None:
        ap.error(f"cannot read image {args.image}")
    try:
        model = load_camera_info(args.camera_info)
        params = VpParams.load(args.params)
        mount = mount_rotation(load_parameter_dict(args.params)[MOUNT_PARAMETER])
    except (OSError, ValueError, KeyError) as exc:
        ap.error(str(exc))
    rgb = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
    r, p, y = np.radians(args.prior_rpy)
    prior = R_world_cam(Rotation.from_euler("ZYX", [y, p, r]).as_matrix(), mount).T
    rough = isotropic(ROUGH_PRIOR_SIGMA_DEG)
    result = estimate_attitude(rgb, model, prior, params, frame_rng(params.seed, 0), rough)

    print(f"result: {'accepted' if result.accepted else 'rejected: ' + result.reason}")
    if result.R_cam_world is not None:
        q = Rotation.from_matrix(result.R_cam_world).as_quat()
        print("R_cam_world quaternion (x y z w): " + " ".join(f"{v:.6f}" for v in q))
        rpy = vehicle_rpy_deg(result.R_cam_world, mount)
        print("vehicle roll pitch yaw (deg): " + " ".join(f"{v:.3f}" for v in rpy))
    x, yy, z = result.planes_per_direction
    print(f"planes: {result.planes} (world x {x}, y {yy}, z {z})")
    print(f"fit_rms_deg {result.fit_rms_deg:.3f} orthogonality_deg {result.orthogonality_deg:.3f} "
          f"jump_deg {result.jump_deg:.3f} ms {result.ms:.1f}")
    if args.debug:
        cv2.imwrite(args.debug, cv2.cvtColor(draw_debug(rgb, model, result), cv2.COLOR_RGB2BGR))
        print(f"debug image: {args.debug}")
    return 0 if result.accepted else 1


if __name__ == "__main__":
    sys.exit(main())
