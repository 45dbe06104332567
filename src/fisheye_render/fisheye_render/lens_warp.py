"""A real lens from POV-Ray's exact equidistant fisheye (no ROS).

POV-Ray has no Kannala-Brandt camera. So the scene is rendered through an ideal equidistant
fisheye (square, its circle over the lens's whole field) fine enough that no lens pixel is
magnified from it: its focal length is at least the lens's largest local scale, radial
(f d theta_d / d theta) and tangential (f theta_d / theta), at any angle of the field. One map,
made once, then carries every frame to the lens's pixels (``cv2.remap``, bilinear); pixels whose
ray lies beyond the lens's field are black, as a real lens's surround.
"""
from __future__ import annotations

import math

import cv2
import numpy as np

from fisheye_camera.camera import FisheyeModel
from fisheye_camera.lenses import Lens

_SCALE_SAMPLES = 2048


def source_model(lens: Lens) -> FisheyeModel:
    """The ideal square fisheye that renders ``lens``: its circle spans the lens's field, its focal
    length is the lens's largest local scale (pixels per radian) over the field."""
    m = lens.model
    half = math.radians(lens.field_deg / 2.0)
    theta = np.linspace(1e-6, half, _SCALE_SAMPLES)
    scale = max(m.fx, m.fy) * np.maximum(m.theta_d_slope(theta), m.theta_d(theta) / theta).max()
    size = int(math.ceil(2.0 * half * scale))
    return FisheyeModel.default(size, size, lens.field_deg)


class LensWarp:
    """The map from the ideal ``source`` render (`source_model`; the lens itself when ideal) to the
    lens's image, and each lens pixel's ray angle."""

    def __init__(self, lens: Lens, source: FisheyeModel) -> None:
        self.lens, self.source = lens, source
        m = lens.model
        v, u = np.mgrid[0:m.height, 0:m.width]
        rays = m.lift(np.column_stack([u.ravel(), v.ravel()]).astype(float))
        self.rays = rays.astype(np.float32)
        theta = np.arccos(np.clip(rays[:, 2], -1.0, 1.0))
        self.inside = (theta <= math.radians(lens.field_deg / 2.0)).reshape(m.height, m.width)
        self.theta = theta.reshape(m.height, m.width).astype(np.float32)
        self.map_u, self.map_v = self._maps(self.rays)
        self._jac: np.ndarray | None = None

    def _maps(self, rays: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """float32 source coordinates of each lens pixel's ray; -1 (black) beyond the field."""
        m = self.lens.model
        px = self.source.project(rays.astype(float)).astype(np.float32)
        px[~self.inside.ravel()] = -1.0
        return px[:, 0].reshape(m.height, m.width), px[:, 1].reshape(m.height, m.width)

    def apply(self, source_image: np.ndarray) -> np.ndarray:
        """The lens's image of one source render (any channels, uint8)."""
        return cv2.remap(source_image, self.map_u, self.map_v, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT)

    def apply_rotated(self, source_image: np.ndarray, rotvecs: np.ndarray) -> np.ndarray:
        """The mean of the lens's images with the camera turned by each (K, 3) small rotation
        vector (the camera's attitude during the exposure against its mid-exposure one, camera
        frame). Each view's map is the map plus its first-order change with the rotation (`_jacobian`)."""
        jac = self._jacobian()
        total = np.zeros((self.lens.model.height, self.lens.model.width, *source_image.shape[2:]), np.float32)
        for w in rotvecs.astype(np.float32):
            mu = self.map_u + jac[0] @ w
            mv = self.map_v + jac[1] @ w
            total += cv2.remap(source_image, mu, mv, cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT)
        return np.clip(np.rint(total / len(rotvecs)), 0, 255).astype(np.uint8)

    def _jacobian(self) -> np.ndarray:
        """(2, H, W, 3) float32 d(source u, v) / d(rotation vector) of each lens pixel's map, by central
        differences over 1 mrad (made once)."""
        if self._jac is None:
            m, h = self.lens.model, 1e-3
            rays = self.rays.astype(float)
            jac = np.zeros((2, m.height * m.width, 3), np.float32)
            for i, axis in enumerate(np.eye(3)):
                plus = self.source.project(rays + h * np.cross(axis, rays))
                minus = self.source.project(rays - h * np.cross(axis, rays))
                jac[:, :, i] = ((plus - minus) / (2 * h)).T
            jac[:, ~self.inside.ravel()] = 0.0
            self._jac = jac.reshape(2, m.height, m.width, 3)
        return self._jac
