"""Accuracy targets on committed fisheye_render renders with ground truth (test/data/frames.json).

The frames are flight-like poses (height 0.8-2.2 m, roll/pitch within +-12 deg, any yaw,
some near the turn) from two_corridors and straight_70m, rendered with the Renderer's
defaults by `benchmarks/eval_vp.py --save`; the prior is the truth tilted by 2 deg (like /odom).
"""
from __future__ import annotations

import json
from pathlib import Path

import cv2
import numpy as np
from scipy.spatial.transform import Rotation

from fisheye_camera.camera import FisheyeModel
from vp_attitude.estimator import estimate_attitude, frame_rng
from vp_attitude.params import VpParams
from vp_attitude.rotation import rotation_angle_deg

DATA = Path(__file__).resolve().parent / "data"


def test_accuracy_targets_on_renders() -> None:
    meta = json.loads((DATA / "frames.json").read_text())
    info = meta["camera_info"]
    model = FisheyeModel.from_camera_info(info["width"], info["height"], info["k"], info["distortion_model"], info["d"])
    params = VpParams.load()
    rng = np.random.default_rng(0)
    errors, failures = [], []
    for k, frame in enumerate(meta["frames"]):
        rgb = cv2.cvtColor(cv2.imread(str(DATA / frame["file"])), cv2.COLOR_BGR2RGB)
        R = np.asarray(frame["R_cam_world"]).reshape(3, 3)
        prior = Rotation.from_rotvec(np.radians(2.0) * rng.standard_normal(3)).as_matrix() @ R
        res = estimate_attitude(rgb, model, prior, params, frame_rng(params.seed, k))
        err = rotation_angle_deg(res.R_cam_world, R) if res.R_cam_world is not None else np.inf
        if not res.accepted or err > 5.0:
            failures.append((frame["file"], res.reason, err))
        else:
            errors.append(err)
    assert len(meta["frames"]) >= 12 and {f["scene"] for f in meta["frames"]} == {"two_corridors", "straight_70m"}
    assert failures == []
    assert np.median(errors) <= 0.3
    assert max(errors) <= 2.0
