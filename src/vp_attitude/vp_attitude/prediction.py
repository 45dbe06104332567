"""The predicted attitude that labels the directions and gates the jump (seed §3.2, step 10).

First frame: /odom's attitude composed with the camera mount. Afterwards: the previous
accepted estimate carried forward by /odom's rotation since then,
R_pred = R_odom(now) R_odom(prev)^T R_est(prev), so a constant yaw error of /odom
cancels and the labels stay right through turns. After too many consecutive
rejections the prediction restarts from /odom alone.

Its covariance (world axes, rad^2) follows the same composition: to first order the
prediction's error is e_odom(now) - e_odom(prev) + e_est(prev), so the declared
covariances add. /odom without a usable covariance counts with the default one.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fisheye_camera.mount import R_BASE_CAM


@dataclass(frozen=True)
class OdomAttitude:
    """/odom's attitude as R_cam_world (mount applied) and its declared covariance, if any."""

    R_cam_world: np.ndarray
    cov_world: np.ndarray | None = None


@dataclass(frozen=True)
class Prior:
    """A predicted R_cam_world and its covariance about the world's axes (rad^2)."""

    R_cam_world: np.ndarray
    cov_world: np.ndarray


class AttitudePredictor:
    """Keeps the last accepted estimate, its covariance and the /odom attitude it was taken with."""

    def __init__(self, R_base_cam: np.ndarray = R_BASE_CAM) -> None:
        self.level = np.asarray(R_base_cam, dtype=float).T
        """R_cam_world of a level vehicle heading along world +x (used when nothing else is known)."""
        self._estimate: Prior | None = None
        self._odom_at_estimate: OdomAttitude | None = None
        self.consecutive_rejections = 0

    def predict(self, odom: OdomAttitude | None, default_cov: np.ndarray) -> Prior:
        """The prior of a frame whose /odom attitude is `odom` (None: no /odom)."""

        def declared(o: OdomAttitude) -> np.ndarray:
            return default_cov if o.cov_world is None else o.cov_world

        est, then = self._estimate, self._odom_at_estimate
        if est is None:
            return Prior(self.level, default_cov) if odom is None else Prior(odom.R_cam_world, declared(odom))
        if odom is None or then is None:
            return Prior(est.R_cam_world, est.cov_world + default_cov)
        R = odom.R_cam_world @ then.R_cam_world.T @ est.R_cam_world
        return Prior(R, declared(odom) + declared(then) + est.cov_world)

    def update(
        self, accepted: Prior | None, odom: OdomAttitude | None, reinit_after: int
    ) -> None:
        """Record a frame's outcome: the accepted estimate and its covariance, or None."""
        if accepted is not None:
            self._estimate, self._odom_at_estimate = accepted, odom
            self.consecutive_rejections = 0
            return
        self.consecutive_rejections += 1
        if self.consecutive_rejections >= reinit_after:
            self._estimate = self._odom_at_estimate = None
