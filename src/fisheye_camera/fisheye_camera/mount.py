"""The camera's mount on the vehicle and the frame ids (pure Python, no ROS).

Optical axis straight down out of the underside, top of the image forward
(docs/INTERFACES.md, "Frames"). The vision takes the mount as a parameter whose
default is this value.
"""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from scipy.spatial.transform import Rotation

WORLD_FRAME = "world"
ODOM_FRAME = "odom"
BASE_FRAME = "base_link"
CAMERA_FRAME = "fisheye_optical_frame"

R_BASE_CAM: np.ndarray = np.array(
    [
        [0.0, -1.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 0.0, -1.0],
    ]
)
"""Columns = camera axes in base_link: x_cam = -y_base, y_cam = -x_base, z_cam = -z_base."""

T_BASE_CAM: np.ndarray = np.array([0.0, 0.0, -0.10])
"""Camera optical centre in base_link, metres."""


def mount_rotation(rpy_deg: Sequence[float]) -> np.ndarray:
    """R_base_cam from the mount's extrinsic xyz roll, pitch, yaw in degrees."""
    return Rotation.from_euler("xyz", rpy_deg, degrees=True).as_matrix()


def mount_rpy_deg(R_base_cam: np.ndarray = R_BASE_CAM) -> list[float]:
    """The mount's extrinsic xyz roll, pitch, yaw in degrees (inverse of ``mount_rotation``)."""
    return [float(v) for v in Rotation.from_matrix(R_base_cam).as_euler("xyz", degrees=True)]


def R_world_cam(R_world_base: np.ndarray, R_base_cam: np.ndarray = R_BASE_CAM) -> np.ndarray:
    """Camera axes in world: R_world_base @ R_base_cam (R_cam_world is its transpose)."""
    return np.asarray(R_world_base, dtype=float) @ R_base_cam


def R_cam_world(quaternion_xyzw: Sequence[float], R_base_cam: np.ndarray = R_BASE_CAM) -> np.ndarray:
    """World axes in the camera frame from a base_link orientation quaternion (x, y, z, w)."""
    return R_world_cam(Rotation.from_quat(quaternion_xyzw).as_matrix(), R_base_cam).T


def p_world_cam(R_world_base: np.ndarray, p_world_base: np.ndarray) -> np.ndarray:
    """Camera optical centre in world."""
    return np.asarray(p_world_base, dtype=float) + np.asarray(R_world_base, dtype=float) @ T_BASE_CAM
