"""Vision-instant selection and per-frame bookkeeping for render_node (no ROS)."""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from fisheye_camera.contract import period_ns

from .camera_sim import SimulatedCamera
from .renderer import Renderer, RenderError, render_with_retry


@dataclass
class FrameResult:
    """One vision instant: the image (None on failure) and the diagnostics values."""

    stamp_ns: int
    image: np.ndarray | None
    render_wall_s: float
    trace_s: float
    error: str | None
    develop_s: float = 0.0     # the lens's remap and the sensor, within render_wall_s


class FrameRenderer:
    """Renders each vision instant once, retrying a failed render once; counts frames
    rendered, frames that failed after the retry (render_failures) and retries."""

    def __init__(self, renderer: Renderer, vision_period_s: float, camera: SimulatedCamera | None = None) -> None:
        self.renderer, self.camera = renderer, camera
        self.period = period_ns(vision_period_s)
        if self.period <= 0:
            raise ValueError(f"vision_period_s must be positive, got {vision_period_s} s")
        self.frames_rendered = 0
        self.render_failures = 0
        self.render_retries = 0
        self._last_stamp: int | None = None

    def wants(self, stamp_ns: int) -> bool:
        """A vision instant t_k = k * period (exact integer ns) not rendered yet."""
        return stamp_ns % self.period == 0 and stamp_ns != self._last_stamp

    def render(self, stamp_ns: int, position_xyz, quaternion_xyzw, body_rates=None) -> FrameResult:
        """Render base_link at the pose (world) of ``stamp_ns`` through the camera (if any), the body
        turning at ``body_rates`` (rad/s, base_link) for its motion blur."""
        self._last_stamp = stamp_ns
        R_world_base = Rotation.from_quat(quaternion_xyzw).as_matrix()
        start = time.monotonic()
        try:
            image, failed = render_with_retry(self.renderer, R_world_base, np.asarray(position_xyz, dtype=float))
        except RenderError as exc:
            self.render_retries += 1
            self.render_failures += 1
            return FrameResult(stamp_ns, None, time.monotonic() - start, float("nan"), str(exc))
        self.render_retries += failed
        self.frames_rendered += 1
        develop_s = 0.0
        if self.camera is not None:
            image = self.camera.develop(image, stamp_ns, None if body_rates is None else np.asarray(body_rates, float))
            develop_s = self.camera.last_develop_s
        return FrameResult(stamp_ns, image, time.monotonic() - start, self.renderer.last_trace_s, None, develop_s)
