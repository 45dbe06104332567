"""The simulated camera (no ROS): its lens and sensor after POV-Ray's render, and its output
encoding. ``ideal`` + ``clean`` + ``rgb8`` is the seed's camera, the render as it is."""
from __future__ import annotations

import time
from dataclasses import dataclass

import cv2
import numpy as np

from fisheye_camera.camera import FisheyeModel
from fisheye_camera.lenses import IDEAL, Lens, load_lens
from fisheye_camera.mount import R_BASE_CAM

from .lens_warp import LensWarp, source_model
from .sensor import CLEAN, frame_rng, load_sensor

ENCODINGS = ("rgb8", "mono8")
REFERENCE_PIXELS = 640 * 480
"""The render the run's timeouts are set for (render_node's render_timeout_s, dynamics_node's
lockstep_timeout_s): the contract's default 640x480."""


def render_cost(source: FisheyeModel) -> float:
    """A render of ``source`` against the reference one, by pixels (never below 1): the factor the
    run's timeouts are stretched by for a larger render."""
    return max(1.0, source.width * source.height / REFERENCE_PIXELS)


@dataclass(frozen=True)
class CameraSettings:
    """A run's camera: lens (``ideal``, a profile or a calibration path), sensor (``clean``,
    ``realistic`` or a YAML path), the output encoding, and the ideal lens's size and field."""

    lens: str = IDEAL
    sensor: str = CLEAN
    encoding: str = "rgb8"
    width: int = 640
    height: int = 480
    fov_deg: float = 185.0
    seed: int = 0


def camera_lens(settings: CameraSettings) -> Lens:
    """The run's lens: the ideal one of its size and field, or a profile's / calibration's."""
    if settings.lens == IDEAL:
        return Lens(IDEAL, FisheyeModel.default(settings.width, settings.height, settings.fov_deg), settings.fov_deg)
    return load_lens(settings.lens)


def render_source(lens: Lens) -> FisheyeModel:
    """The ideal fisheye POV-Ray renders for ``lens``: the lens itself when ideal."""
    return lens.model if lens.name == IDEAL else source_model(lens)


class SimulatedCamera:
    """Takes POV-Ray's render of ``source`` (the ideal fisheye to render) to the camera's image
    of ``model`` (the one its CameraInfo carries)."""

    def __init__(self, settings: CameraSettings) -> None:
        if settings.encoding not in ENCODINGS:
            raise ValueError(f"encoding must be one of {', '.join(ENCODINGS)}, not {settings.encoding!r}")
        self.settings = settings
        self.sensor = load_sensor(settings.sensor)
        self.lens = camera_lens(settings)
        self.model = self.lens.model
        self.source = render_source(self.lens)
        needs_warp = self.lens.name != IDEAL or self.sensor is not None
        self.warp = LensWarp(self.lens, self.source) if needs_warp else None
        self.vignette = None if self.sensor is None else self.sensor.vignetting(self.warp.theta).astype(np.float32)
        self.last_develop_s = 0.0

    @property
    def channels(self) -> int:
        return 1 if self.settings.encoding == "mono8" else 3

    def develop(self, render: np.ndarray, stamp_ns: int, omega_base: np.ndarray | None = None) -> np.ndarray:
        """The camera's image of one (H, W, 3) RGB source render at ``stamp_ns`` (seeds the noise),
        the body turning at ``omega_base`` (rad/s, base_link) during the exposure."""
        start = time.perf_counter()
        image = cv2.cvtColor(render, cv2.COLOR_RGB2GRAY) if self.channels == 1 else render
        rotations = None
        if self.sensor is not None and omega_base is not None and self.sensor.exposure_s > 0.0:
            rotations = self.sensor.blur_rotations(R_BASE_CAM.T @ np.asarray(omega_base, float), self.model.f)
        if rotations is not None:
            image = self.warp.apply_rotated(image, rotations)
        elif self.settings.lens != IDEAL:
            image = self.warp.apply(image)
        if self.sensor is not None:
            rng = frame_rng(self.settings.seed, stamp_ns)
            image = self.sensor.expose(image, self.vignette, self.warp.inside, rng)
        self.last_develop_s = time.perf_counter() - start
        return image
