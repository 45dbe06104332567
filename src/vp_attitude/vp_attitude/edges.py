"""Stage 1: edge pixels on the unit sphere (seed §3.1).

Canny on the grey image inside the image circle, minus a margin at the rim (the rim
is itself a great circle whose normal is the optical axis), and inside the field the lens
lights (a real lens's black surround may begin inside the image circle); only the circle's bounding
box is processed, the fisheye sees nothing outside it. Edge pixels are grouped
in 8-connected components and lifted to unit rays with the camera's model (a table made
once per CameraInfo); each pixel also gets the normal of the great circle its gradient
suggests (the seed's use of the Canny gradient for robustness).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import cv2
import numpy as np

from fisheye_camera.camera import FisheyeModel

from .params import VpParams


@dataclass(frozen=True)
class EdgePixels:
    """Edge pixels sorted by component (index arrays share one order)."""

    pixels: np.ndarray        # (N, 2) int32 u, v
    rays: np.ndarray          # (N, 3) float32 unit rays, camera frame (the ray table's precision)
    pixel_normals: np.ndarray # (N, 3) float32 unit normal of the local great circle (from the gradient)
    component: np.ndarray     # (N,) component id 0..C-1, non-decreasing
    starts: np.ndarray        # (C + 1,) first index of each component, then N


BOX_PAD_PX = 4
"""Pixels kept around the image circle's bounding box: the blur, Sobel and Canny's non-maximum
suppression each read one pixel further, so the edges inside the circle (its rim included)
are those of the whole image."""


@lru_cache(maxsize=8)
def circle_box(model: FisheyeModel) -> tuple[slice, slice]:
    """Rows and columns of the image circle's bounding box widened by BOX_PAD_PX, within the image."""
    ru = model.circle_radius_px + BOX_PAD_PX
    rv = model.circle_radius_px * model.fy / model.fx + BOX_PAD_PX
    return (
        slice(max(0, math.floor(model.cy - rv)), min(model.height, math.ceil(model.cy + rv) + 1)),
        slice(max(0, math.floor(model.cx - ru)), min(model.width, math.ceil(model.cx + ru) + 1)),
    )


def _box_pixels(model: FisheyeModel) -> np.ndarray:
    """(h * w, 2) float u, v of the pixel centres of circle_box, row by row."""
    rows, cols = circle_box(model)
    v, u = np.mgrid[rows, cols]
    return np.column_stack([u.ravel(), v.ravel()]).astype(float)


@lru_cache(maxsize=8)
def _ray_table(model: FisheyeModel) -> np.ndarray:
    """(h * w, 3, 3) float32 over circle_box: the unit ray of every pixel centre, and its cross
    products with the ray's derivatives along u and along v (central differences over half a pixel),
    the two terms of _gradient_normals."""
    pixels = _box_pixels(model)
    rays = model.lift(pixels)
    table = [rays]
    for step in ([0.5, 0.0], [0.0, 0.5]):
        table.append(cross(rays, model.lift(pixels + step) - model.lift(pixels - step)))
    return np.stack(table, axis=1).astype(np.float32)


@lru_cache(maxsize=32)
def rim_mask(model: FisheyeModel, margin_px: float) -> np.ndarray:
    """uint8 mask over circle_box, 255 strictly inside the image circle shrunk by margin_px (FisheyeModel.in_circle)."""
    rows, cols = circle_box(model)
    inside = model.in_circle(_box_pixels(model), margin_px)
    return np.where(inside, 255, 0).astype(np.uint8).reshape(rows.stop - rows.start, cols.stop - cols.start)


RING_STRIDE = 4
"""The lit field's ring profile samples every RING_STRIDE-th row and column of the circle's box."""


@lru_cache(maxsize=8)
def _rings(model: FisheyeModel) -> tuple[np.ndarray, int]:
    """Ring index floor(theta_d * f_min) of the sampled box pixels inside the image circle (-1
    outside), and the number of rings."""
    rows, cols = circle_box(model)
    v, u = np.mgrid[rows, cols][:, ::RING_STRIDE, ::RING_STRIDE]
    pixels = np.column_stack([u.ravel(), v.ravel()]).astype(float)
    ring = np.floor(model.normalized_radius(pixels) * model.f_min).astype(np.int64)
    ring[~model.in_circle(pixels)] = -1
    return ring.reshape(u.shape), int(ring.max()) + 1


def lit_rings(gray_box: np.ndarray, model: FisheyeModel, dark_level: float) -> int:
    """Rings of the image circle (1 px of theta_d * f_min wide, counted from the centre) up to the
    last one whose mean grey reaches ``dark_level``: a lens whose field ends inside the image
    circle leaves a black surround (no light), whose rim is no edge of the scene."""
    ring, count = _rings(model)
    sample = gray_box[::RING_STRIDE, ::RING_STRIDE]
    inside = ring >= 0
    idx = ring[inside]
    sums = np.bincount(idx, weights=sample[inside], minlength=count)
    counts = np.bincount(idx, minlength=count)
    lit = np.flatnonzero(sums >= dark_level * np.maximum(counts, 1))
    return int(lit[-1]) + 1 if len(lit) else 0


@lru_cache(maxsize=32)
def lit_mask(model: FisheyeModel, margin_px: float, rings: int) -> np.ndarray:
    """rim_mask of the field lit up to ``rings`` (lit_rings): the whole circle's when all are lit."""
    if rings >= _rings(model)[1]:
        return rim_mask(model, margin_px)
    rows, cols = circle_box(model)
    pixels = _box_pixels(model)
    inside = model.normalized_radius(pixels) * model.f_min < rings - margin_px
    return np.where(inside, 255, 0).astype(np.uint8).reshape(rows.stop - rows.start, cols.stop - cols.start)


def to_gray(image: np.ndarray) -> np.ndarray:
    """uint8 grey from (H, W) grey or (H, W, 3) RGB."""
    if image.ndim == 2:
        return np.ascontiguousarray(image, dtype=np.uint8)
    if image.ndim == 3 and image.shape[2] == 3:
        return cv2.cvtColor(np.ascontiguousarray(image, dtype=np.uint8), cv2.COLOR_RGB2GRAY)
    raise ValueError(f"image must be (H, W) or (H, W, 3), got shape {image.shape}")


def bright_level(gray: np.ndarray, mask: np.ndarray) -> float:
    """The 99th-percentile grey level inside the mask (a contrast reference robust to small highlights)."""
    hist = cv2.calcHist([gray], [0], mask, [256], [0, 256]).ravel()
    total = hist.sum()
    if total == 0:
        return 0.0
    return float(np.searchsorted(np.cumsum(hist), 0.99 * total))


def detect_edges(gray: np.ndarray, model: FisheyeModel, params: VpParams) -> EdgePixels:
    """Canny edges inside the image circle, split at junctions, in components, lifted to the sphere.

    The Canny thresholds hold for images whose bright level (99th percentile) reaches
    `canny_reference_level`; darker images get proportionally lower ones (gradients scale with light)."""
    rows, cols = circle_box(model)
    gray = gray[rows, cols]
    if params.blur_kernel > 1:
        k = params.blur_kernel | 1
        gray = cv2.GaussianBlur(gray, (k, k), 0)
    mask = lit_mask(model, params.rim_margin_px, lit_rings(gray, model, params.min_image_level / 2.0))
    scale = min(1.0, bright_level(gray, mask) / params.canny_reference_level)
    dx = cv2.Sobel(gray, cv2.CV_16S, 1, 0, ksize=3)
    dy = cv2.Sobel(gray, cv2.CV_16S, 0, 1, ksize=3)
    edges = cv2.Canny(dx, dy, scale * params.canny_low, scale * params.canny_high, L2gradient=True)
    edges = cv2.bitwise_and(edges, mask)
    found = cv2.findNonZero(edges)
    uv = np.zeros((0, 2), np.int32) if found is None else found.reshape(-1, 2)
    flat = uv[:, 1] * gray.shape[1] + uv[:, 0]
    gx = dx.reshape(-1).take(flat).astype(np.float32)
    gy = dy.reshape(-1).take(flat).astype(np.float32)
    junction = _junctions(uv, gx, gy, gray.shape, params.junction_angle_deg)
    edges.reshape(-1)[flat.compress(junction)] = 0
    free = np.flatnonzero(~junction)

    _, labels = cv2.connectedComponents(edges, connectivity=8, ltype=cv2.CV_32S)
    lab = labels.reshape(-1).take(flat.take(free))
    area = np.bincount(lab, minlength=1)
    keep = area >= params.min_component_pixels
    keep[0] = False
    sel = keep.take(lab)
    lab = lab.compress(sel)
    order = np.argsort(lab.astype(np.uint16 if len(area) <= 1 << 16 else np.int64), kind="stable")
    pick = free.compress(sel).take(order)
    gx, gy, flat = gx.take(pick), gy.take(pick), flat.take(pick)
    component = (np.cumsum(keep) - 1).take(lab.take(order))
    starts = np.concatenate([[0], np.cumsum(area.compress(keep))]).astype(np.int64)

    table = _ray_table(model).take(flat, axis=0)
    return EdgePixels(
        pixels=uv.take(pick, axis=0) + np.array([cols.start, rows.start], np.int32),
        rays=np.ascontiguousarray(table[:, 0]),
        pixel_normals=_gradient_normals(gx, gy, table[:, 1:]),
        component=component.astype(np.int64),
        starts=starts,
    )


def _junctions(uv: np.ndarray, gx: np.ndarray, gy: np.ndarray, shape: tuple[int, int], angle_deg: float) -> np.ndarray:
    """Edge pixels (u, v in an image of `shape`) with an 8-neighbour whose edge orientation differs
    by more than angle_deg.

    Removing them cuts crossings (tile corners, T-junctions) so each component follows one line.
    Orientations are compared as doubled angles (modulo 180 deg): cos 2a = gx^2 - gy^2, sin 2a = 2 gx gy
    for the unit gradient. Each neighbour pair is checked once (4 forward offsets) and marks both.
    """
    n = len(uv)
    norm2 = gx * gx + gy * gy
    safe = np.where(norm2 > 0.0, norm2, 1.0)
    c2, s2 = (gx * gx - gy * gy) / safe, 2.0 * gx * gy / safe
    stride = shape[1] + 2
    index = np.full((shape[0] + 2) * stride, -1, np.int32)
    base = (uv[:, 1] + 1) * stride + uv[:, 0] + 1
    index[base] = np.arange(n, dtype=np.int32)
    limit = np.float32(np.cos(np.radians(2.0 * angle_deg)))
    junction = norm2 == 0.0
    for offset in (1, stride - 1, stride, stride + 1):
        nb = index.take(base + offset)
        i = np.flatnonzero(nb >= 0)
        j = nb.take(i)
        bad = c2.take(i) * c2.take(j) + s2.take(i) * s2.take(j) < limit
        junction[i.compress(bad)] = True
        junction[j.compress(bad)] = True
    return junction


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b over the last axis of broadcastable (..., 3) arrays (np.cross's result, in about half
    its time)."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


def norm(a: np.ndarray) -> np.ndarray:
    """Euclidean length over the last axis of a (..., 3) array (np.linalg.norm's result, faster on
    short rows)."""
    return np.sqrt(a[..., 0] * a[..., 0] + a[..., 1] * a[..., 1] + a[..., 2] * a[..., 2])


def _gradient_normals(gx: np.ndarray, gy: np.ndarray, x_d: np.ndarray) -> np.ndarray:
    """Normal of the great circle through each ray along the edge's image tangent (-gy, gx)
    (Sobel gradient): ray x (d ray / d tangent) = -gy (ray x d ray/du) + gx (ray x d ray/dv),
    x_d (N, 2, 3) the two cross products."""
    n = np.einsum("nkj,nk->nj", x_d, np.stack([-gy, gx], axis=1))
    return n / np.maximum(norm(n), 1e-12)[:, None]
