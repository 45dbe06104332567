"""Lens settings: ``ideal`` (the seed's equidistant fisheye), a named profile of a real camera's
published calibration (``config/lenses/<name>.yaml``), or the path of a calibration YAML
(camera_calibration_parsers or Kalibr). No ROS."""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .camera import FisheyeModel
from .share import read_yaml, share_dir

IDEAL = "ideal"


@dataclass(frozen=True)
class Lens:
    """A camera model and the field its lens images: rays beyond ``field_deg / 2`` are black."""

    name: str
    model: FisheyeModel
    field_deg: float


def profile_names() -> list[str]:
    """The named lens profiles, sorted."""
    return sorted(p.stem for p in (share_dir("fisheye_camera") / "config" / "lenses").glob("*.yaml"))


def corner_field_deg(model: FisheyeModel) -> float:
    """Twice the largest ray angle of the image's four corners (a lens that fills the sensor)."""
    corners = np.array([[-0.5, -0.5], [model.width - 0.5, -0.5], [-0.5, model.height - 0.5],
                        [model.width - 0.5, model.height - 0.5]])
    theta = np.arccos(np.clip(model.lift(corners)[:, 2], -1.0, 1.0))
    return 2.0 * math.degrees(float(theta.max()))


def load_lens(setting: str) -> Lens:
    """The lens of a run's ``lens`` setting; ValueError of one line for an unknown name or a bad file.

    ``ideal`` has no model of its own (the renderer's size and fov make it). A calibration file's
    optional ``field_of_view_deg`` is the lens's image circle; without it the lens fills the image."""
    if setting == IDEAL:
        raise ValueError("the ideal lens is made from the run's resolution, not loaded")
    path = Path(setting)
    if path.suffix not in (".yaml", ".yml"):
        if setting not in profile_names():
            raise ValueError(f"lens {setting!r} is neither 'ideal', a profile ({', '.join(profile_names())}) "
                             f"nor a calibration .yaml path")
        path = share_dir("fisheye_camera") / "config" / "lenses" / f"{setting}.yaml"
    data = read_yaml(path, "lens calibration")
    try:
        model = FisheyeModel.from_calibration(data)
    except ValueError as exc:
        raise ValueError(f"lens calibration {path}: {exc}") from None
    corner = corner_field_deg(model)
    field = data.get("field_of_view_deg", corner) if isinstance(data, dict) else corner
    if not isinstance(field, (int, float)) or not 0.0 < float(field) <= 360.0:
        raise ValueError(f"lens calibration {path}: field_of_view_deg must be in (0, 360], got {field!r}")
    return Lens(name=path.stem if setting == str(path) else setting, model=model, field_deg=min(float(field), corner))
