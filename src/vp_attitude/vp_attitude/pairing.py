"""Image / CameraInfo / odometry pairing by stamp, and CameraInfo validation (no ROS).

The image, its CameraInfo and /odom (100 Hz) come on three topics in any order. The node
hands every message to `Pairing` and estimates whatever it returns: an image whose
CameraInfo has arrived and whose /odom sample is in (once /odom has been heard, a sample
stamped at or after the image), or one that waited and is released (by the missing
message, by the next image, or by the node's timer). Each buffer keeps the last `keep` stamps.
"""
from __future__ import annotations

import math
from collections import OrderedDict
from collections.abc import Sequence

import numpy as np

from fisheye_camera.camera import FisheyeModel


def camera_model(
    width: int, height: int, K: Sequence[float], distortion_model: str, D: Sequence[float]
) -> FisheyeModel:
    """The fisheye model of a CameraInfo; ValueError unless the size is positive, K holds 9
    finite values with positive focal lengths, and the distortion model is the known one."""
    if width <= 0 or height <= 0:
        raise ValueError(f"image size {width}x{height}")
    if len(K) != 9 or not all(math.isfinite(float(k)) for k in K):
        raise ValueError(f"K must be 9 finite values, got {list(K)}")
    if not (float(K[0]) > 0.0 and float(K[4]) > 0.0):
        raise ValueError(f"focal lengths fx {K[0]}, fy {K[4]} must be positive")
    return FisheyeModel.from_camera_info(width, height, K, distortion_model, D)


def estimator_image(array: np.ndarray, encoding: str) -> np.ndarray:
    """The estimator's input from `fisheye_camera.messages.image_array`'s (H, W, C) view: (H, W) grey
    for mono8, (H, W, 3) RGB otherwise (bgr8 channels reversed)."""
    if array.shape[2] == 1:
        return array[:, :, 0]
    return array[:, :, ::-1] if encoding == "bgr8" else array


class StampBuffer[T]:
    """The last `keep` values by integer-nanosecond stamp."""

    def __init__(self, keep: int) -> None:
        self.keep = keep
        self._items: OrderedDict[int, T] = OrderedDict()

    def put(self, t_ns: int, value: T) -> None:
        self._items[t_ns] = value
        while len(self._items) > self.keep:
            self._items.popitem(last=False)

    def has(self, t_ns: int) -> bool:
        return t_ns in self._items

    def reaches(self, t_ns: int) -> bool:
        """Empty, or holding a stamp at or after t_ns (nothing earlier is still to come)."""
        return not self._items or next(reversed(self._items)) >= t_ns

    def at(self, t_ns: int) -> T | None:
        """The value stamped t_ns, else the latest one (None if empty)."""
        if t_ns in self._items:
            return self._items[t_ns]
        return next(reversed(self._items.values())) if self._items else None


class Pairing[Img]:
    """Pairs images with the CameraInfo (a model, or the reason it is invalid) of their stamp."""

    def __init__(self, keep: int = 64) -> None:
        self.cameras: StampBuffer[FisheyeModel | str] = StampBuffer(keep)
        self.odom: StampBuffer[bytes] = StampBuffer(keep)
        self._pending: tuple[int, Img] | None = None

    @property
    def waiting(self) -> bool:
        """An image is held for its CameraInfo."""
        return self._pending is not None

    def _ready(self, t_ns: int) -> bool:
        return self.cameras.has(t_ns) and self.odom.reaches(t_ns)

    def camera_info(self, t_ns: int, model: FisheyeModel | str) -> list[tuple[int, Img]]:
        """Record a CameraInfo; release the held image if it is now complete."""
        self.cameras.put(t_ns, model)
        return self._release_if_ready()

    def odometry(self, t_ns: int, raw: bytes) -> list[tuple[int, Img]]:
        """Record an /odom sample (serialised); release the held image if it is now complete."""
        self.odom.put(t_ns, raw)
        return self._release_if_ready()

    def image(self, t_ns: int, image: Img) -> list[tuple[int, Img]]:
        """Record an image: the held one is released first; this one is released at once if its
        CameraInfo and /odom sample are in, else held."""
        out = self.release()
        if self._ready(t_ns):
            return out + [(t_ns, image)]
        self._pending = (t_ns, image)
        return out

    def _release_if_ready(self) -> list[tuple[int, Img]]:
        return self.release() if self._pending is not None and self._ready(self._pending[0]) else []

    def release(self) -> list[tuple[int, Img]]:
        """The held image, if any (it takes the latest CameraInfo when its own never came)."""
        out, self._pending = ([self._pending] if self._pending is not None else []), None
        return out
