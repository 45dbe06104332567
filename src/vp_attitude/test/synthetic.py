"""Synthetic fisheye images of a Manhattan corridor (test helper, no POV-Ray)."""
from __future__ import annotations

import cv2
import numpy as np
from scipy.spatial.transform import Rotation

from fisheye_camera.camera import FisheyeModel
from fisheye_camera.mount import R_BASE_CAM


def corridor_segments(width: float = 2.4, height: float = 3.0, tile: float = 0.6) -> np.ndarray:
    """(S, 2, 3) world segments: floor tile grid, wall-floor and wall-ceiling lines, wall verticals."""
    half = width / 2.0
    segs = []
    xs = np.arange(-10.0, 40.0 + 1e-9, tile)
    for x in xs:
        segs.append([[x, -half, 0.0], [x, half, 0.0]])
    for y in np.arange(-half, half + 1e-9, tile):
        segs.append([[-10.0, y, 0.0], [40.0, y, 0.0]])
    for y in (-half, half):
        segs.append([[-10.0, y, height], [40.0, y, height]])
        for x in np.arange(-10.0, 40.0, 2.0):
            segs.append([[x, y, 0.0], [x, y, height]])
    return np.asarray(segs, dtype=float)


def camera_rotation(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """R_cam_world for a vehicle attitude (radians, ZYX)."""
    R_world_base = Rotation.from_euler("ZYX", [yaw, pitch, roll]).as_matrix()
    return (R_world_base @ R_BASE_CAM).T


def render_lines(
    model: FisheyeModel, R_cam_world: np.ndarray, cam_pos: np.ndarray, segments: np.ndarray
) -> np.ndarray:
    """Grey uint8 image: segments drawn as dark anti-aliased curves on a light background."""
    img = np.full((model.height, model.width), 180, np.uint8)
    t = np.linspace(0.0, 1.0, 400)[:, None]
    for a, b in segments:
        pts = a + t * (b - a)
        rays = (pts - cam_pos) @ R_cam_world.T
        rays /= np.linalg.norm(rays, axis=1, keepdims=True)
        visible = np.arccos(np.clip(rays[:, 2], -1, 1)) < np.radians(92.0)
        px = model.project(rays)
        for run in np.split(np.arange(len(t)), np.flatnonzero(np.diff(visible.astype(int))) + 1):
            if visible[run[0]] and len(run) > 1:
                cv2.polylines(img, [np.round(px[run] * 16).astype(np.int32)], False, 60, 2, cv2.LINE_AA, shift=4)
    v, u = np.mgrid[0 : model.height, 0 : model.width]
    img[~model.in_circle(np.column_stack([u.ravel(), v.ravel()])).reshape(img.shape)] = 0
    return img
