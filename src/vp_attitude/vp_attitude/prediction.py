"""The predicted attitude that labels the directions and bounds the jump (issue 4, step 4).

First frame: /odom's attitude composed with the camera mount. Afterwards: the previous
accepted estimate carried forward by /odom's rotation since then,
R_pred = R_odom(now) R_odom(prev)^T R_est(prev), so a constant yaw error of /odom
cancels and the labels stay right through turns. After too many consecutive
rejections the prediction restarts from /odom alone.
"""
from __future__ import annotations

import numpy as np

from fisheye_camera.mount import R_BASE_CAM

LEVEL_R_CAM_WORLD: np.ndarray = R_BASE_CAM.T
"""R_cam_world of a level vehicle heading along world +x (used when nothing else is known)."""


def camera_from_base(R_world_base: np.ndarray) -> np.ndarray:
    """R_cam_world = (R_world_base R_base_cam)^T (INTERFACES.md, ground truth for vision)."""
    return (np.asarray(R_world_base, dtype=float) @ R_BASE_CAM).T


class AttitudePredictor:
    """Keeps the last accepted estimate and the /odom attitude it was taken with."""

    def __init__(self) -> None:
        self._estimate: np.ndarray | None = None
        self._odom_at_estimate: np.ndarray | None = None
        self.consecutive_rejections = 0

    def predict(self, R_odom: np.ndarray | None) -> np.ndarray:
        """Predicted R_cam_world for a frame whose /odom attitude (camera frame) is R_odom."""
        if self._estimate is None:
            return LEVEL_R_CAM_WORLD.copy() if R_odom is None else R_odom
        if R_odom is None or self._odom_at_estimate is None:
            return self._estimate
        return R_odom @ self._odom_at_estimate.T @ self._estimate

    def update(
        self, accepted: bool, R_cam_world: np.ndarray | None, R_odom: np.ndarray | None, reinit_after: int
    ) -> None:
        """Record a frame's outcome."""
        if accepted:
            self._estimate, self._odom_at_estimate = R_cam_world, R_odom
            self.consecutive_rejections = 0
            return
        self.consecutive_rejections += 1
        if self.consecutive_rejections >= reinit_after:
            self._estimate = self._odom_at_estimate = None
