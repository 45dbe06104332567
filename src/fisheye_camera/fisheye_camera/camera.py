"""The equidistant fisheye camera model (pure Python, no ROS), built from CameraInfo.

Equidistant model r = f * theta (docs/INTERFACES.md; the seed projects lines
through the fisheye in §3.1), pixel centres at integer coordinates (ROS
convention). The mount on the vehicle is in ``mount.py``.
"""
from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class FisheyeModel:
    """Equidistant fisheye: pixel radius r = f * theta from (cx, cy)."""

    width: int
    height: int
    f: float
    cx: float
    cy: float

    @classmethod
    def default(cls, width: int = 640, height: int = 480, fov_deg: float = 185.0) -> FisheyeModel:
        """Image circle inscribed in the shorter side, f = (min(W, H)/2) / (fov/2 in rad),
        centred on the image: (cx, cy) = ((W - 1)/2, (H - 1)/2) with integer pixel centres."""
        f = (min(width, height) / 2.0) / math.radians(fov_deg / 2.0)
        return cls(
            width=int(width),
            height=int(height),
            f=f,
            cx=(width - 1) / 2.0,
            cy=(height - 1) / 2.0,
        )

    @classmethod
    def from_camera_info(
        cls, width: int, height: int, K: Sequence[float], distortion_model: str, D: Sequence[float]
    ) -> FisheyeModel:
        """Build from sensor_msgs/CameraInfo fields; only equidistant with zero D."""
        if distortion_model != "equidistant":
            raise ValueError(f"distortion_model must be 'equidistant', not {distortion_model!r}")
        if any(abs(float(d)) > 0.0 for d in D):
            raise ValueError(f"distortion coefficients must be zero, got {list(D)}")
        k = np.asarray(K, dtype=float).reshape(3, 3)
        if not math.isclose(k[0, 0], k[1, 1], rel_tol=1e-9) or abs(k[0, 1]) > 0.0:
            raise ValueError("K must have fx == fy and zero skew")
        return cls(width=int(width), height=int(height), f=float(k[0, 0]), cx=float(k[0, 2]), cy=float(k[1, 2]))

    @property
    def fov_rad(self) -> float:
        """Full field of view of the inscribed image circle."""
        return min(self.width, self.height) / self.f

    def project(self, rays: np.ndarray) -> np.ndarray:
        """(N, 3) camera-frame rays (any length) -> (N, 2) pixels; valid beyond 90 deg."""
        rays = np.asarray(rays, dtype=float).reshape(-1, 3)
        rho = np.hypot(rays[:, 0], rays[:, 1])
        theta = np.arctan2(rho, rays[:, 2])
        with np.errstate(divide="ignore", invalid="ignore"):
            scale = np.where(rho > 0.0, self.f * theta / rho, 0.0)
        return np.column_stack([self.cx + scale * rays[:, 0], self.cy + scale * rays[:, 1]])

    def lift(self, pixels: np.ndarray) -> np.ndarray:
        """(N, 2) pixels -> (N, 3) unit camera-frame rays; valid beyond 90 deg."""
        pixels = np.asarray(pixels, dtype=float).reshape(-1, 2)
        du, dv = pixels[:, 0] - self.cx, pixels[:, 1] - self.cy
        r = np.hypot(du, dv)
        theta = r / self.f
        with np.errstate(divide="ignore", invalid="ignore"):
            s = np.where(r > 0.0, np.sin(theta) / r, 0.0)
        return np.column_stack([s * du, s * dv, np.cos(theta)])

    def in_circle(self, pixels: np.ndarray) -> np.ndarray:
        """True for pixels inside the image circle (theta <= fov/2)."""
        pixels = np.asarray(pixels, dtype=float).reshape(-1, 2)
        r = np.hypot(pixels[:, 0] - self.cx, pixels[:, 1] - self.cy)
        return r <= min(self.width, self.height) / 2.0

    def camera_info_fields(self) -> dict:
        """width, height, distortion_model, d, k, r, p as sensor_msgs/CameraInfo wants them."""
        f, cx, cy = self.f, self.cx, self.cy
        return {
            "width": self.width,
            "height": self.height,
            "distortion_model": "equidistant",
            "d": [0.0, 0.0, 0.0, 0.0],
            "k": [f, 0.0, cx, 0.0, f, cy, 0.0, 0.0, 1.0],
            "r": [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            "p": [f, 0.0, cx, 0.0, 0.0, f, cy, 0.0, 0.0, 0.0, 1.0, 0.0],
        }

    def calibration_yaml(self, camera_name: str = "fisheye") -> dict:
        """The camera_calibration_parsers YAML layout of this model."""
        info = self.camera_info_fields()

        def matrix(rows: int, cols: int, data: list[float]) -> dict:
            return {"rows": rows, "cols": cols, "data": [float(v) for v in data]}

        return {
            "image_width": self.width,
            "image_height": self.height,
            "camera_name": camera_name,
            "camera_matrix": matrix(3, 3, info["k"]),
            "distortion_model": info["distortion_model"],
            "distortion_coefficients": matrix(1, 4, info["d"]),
            "rectification_matrix": matrix(3, 3, info["r"]),
            "projection_matrix": matrix(3, 4, info["p"]),
        }

