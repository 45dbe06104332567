"""Stage 1: edge pixels on the unit sphere (seed §3.1).

Canny on the grey image inside the image circle, minus a margin at the rim (the rim
is itself a great circle whose normal is the optical axis). Edge pixels are grouped
in 8-connected components and lifted to unit rays with the equidistant model
(theta = r / f); each pixel also gets the normal of the great circle its gradient
suggests (the seed's use of the Canny gradient for robustness).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import cv2
import numpy as np

from fisheye_render.camera import FisheyeModel

from .params import VpParams


@dataclass(frozen=True)
class EdgePixels:
    """Edge pixels sorted by component (index arrays share one order)."""

    pixels: np.ndarray        # (N, 2) int32 u, v
    rays: np.ndarray          # (N, 3) unit rays, camera frame
    pixel_normals: np.ndarray # (N, 3) unit normal of the local great circle (from the gradient)
    component: np.ndarray     # (N,) component id 0..C-1, non-decreasing
    starts: np.ndarray        # (C + 1,) first index of each component, then N


@lru_cache(maxsize=8)
def _ray_table(model: FisheyeModel) -> np.ndarray:
    """(H, W, 3) float32 unit ray of every pixel centre."""
    v, u = np.mgrid[0 : model.height, 0 : model.width]
    pixels = np.column_stack([u.ravel(), v.ravel()])
    return model.lift(pixels).astype(np.float32).reshape(model.height, model.width, 3)


@lru_cache(maxsize=32)
def rim_mask(model: FisheyeModel, margin_px: float) -> np.ndarray:
    """uint8 mask, 255 strictly inside the image circle shrunk by margin_px."""
    v, u = np.mgrid[0 : model.height, 0 : model.width]
    radius = min(model.width, model.height) / 2.0 - margin_px
    inside = np.hypot(u - model.cx, v - model.cy) < radius
    return np.where(inside, 255, 0).astype(np.uint8)


def to_gray(image: np.ndarray) -> np.ndarray:
    """uint8 grey from (H, W) grey or (H, W, 3) RGB."""
    if image.ndim == 2:
        return np.ascontiguousarray(image, dtype=np.uint8)
    if image.ndim == 3 and image.shape[2] == 3:
        return cv2.cvtColor(np.ascontiguousarray(image, dtype=np.uint8), cv2.COLOR_RGB2GRAY)
    raise ValueError(f"image must be (H, W) or (H, W, 3), got shape {image.shape}")


def detect_edges(gray: np.ndarray, model: FisheyeModel, params: VpParams) -> EdgePixels:
    """Canny edges inside the image circle, in components, lifted to the sphere."""
    if params.blur_kernel > 1:
        k = params.blur_kernel | 1
        gray = cv2.GaussianBlur(gray, (k, k), 0)
    edges = cv2.Canny(gray, params.canny_low, params.canny_high, L2gradient=True)
    edges = cv2.bitwise_and(edges, rim_mask(model, params.rim_margin_px))
    _, labels, stats, _ = cv2.connectedComponentsWithStats(edges, connectivity=8, ltype=cv2.CV_32S)
    keep = stats[:, cv2.CC_STAT_AREA] >= params.min_component_pixels
    keep[0] = False
    new_id = np.cumsum(keep) - 1
    found = cv2.findNonZero(edges)
    uv = np.zeros((0, 2), np.int32) if found is None else found.reshape(-1, 2)
    lab = labels[uv[:, 1], uv[:, 0]]
    sel = keep[lab]
    uv, lab = uv[sel], lab[sel]
    order = np.argsort(lab, kind="stable")
    uv, component = uv[order], new_id[lab[order]]
    us, vs = uv[:, 0], uv[:, 1]
    starts = np.concatenate([[0], np.cumsum(stats[keep, cv2.CC_STAT_AREA])]).astype(np.int64)

    rays = _ray_table(model).reshape(-1, 3)[vs * model.width + us].astype(np.float64)
    pixel_normals = _gradient_normals(gray, us, vs, rays, model)
    return EdgePixels(
        pixels=uv,
        rays=rays,
        pixel_normals=pixel_normals,
        component=component.astype(np.int64),
        starts=starts,
    )


def _gradient_normals(
    gray: np.ndarray, us: np.ndarray, vs: np.ndarray, rays: np.ndarray, model: FisheyeModel
) -> np.ndarray:
    """Normal of the great circle through each ray along the edge's image tangent (Sobel gradient)."""
    flat = vs * gray.shape[1] + us
    gx = cv2.Sobel(gray, cv2.CV_32F, 1, 0, ksize=3).reshape(-1)[flat]
    gy = cv2.Sobel(gray, cv2.CV_32F, 0, 1, ksize=3).reshape(-1)[flat]
    norm = np.hypot(gx, gy)
    norm[norm == 0.0] = 1.0
    ahead = model.lift(np.column_stack([us - gy / norm, vs + gx / norm]))
    n = np.cross(rays, ahead)
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
