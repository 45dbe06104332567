"""VpParams: every threshold of the estimator, one field per ROS parameter.

The defaults live only in config/vp_attitude_node.yaml (installed to the package's
share directory); this module reads them, it does not repeat them.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path

import yaml

from fisheye_camera.share import share_dir

NODE_NAME = "vp_attitude_node"
PACKAGE = "vp_attitude"
MOUNT_PARAMETER = "mount_rpy_deg"
"""The node's one parameter outside VpParams: the camera mount (R_base_cam), not a threshold."""
METHODS: tuple[str, ...] = ("triads", "sequential")
"""Vanishing-direction search: orthogonal triads (default) or the seed's sequential scheme (§3.2)."""

REFERENCE_F = 240.0 / math.radians(92.5)
"""The focal length (px/rad) the YAML's thresholds are set for: the contract's 640x480 camera
with its 185 deg image circle (INTERFACES.md "The camera")."""
PIXEL_COUNTS = ("min_component_pixels", "min_plane_pixels")
"""Thresholds counted in pixels along an edge (scale with f)."""
PIXEL_ANGLES = ("plane_inlier_deg", "max_fit_rms_deg", "refine_threshold")
"""Tolerances of a few pixels' angle (scale with 1 / f)."""


def default_params_path() -> Path:
    """config/vp_attitude_node.yaml in the package's share dir (its source tree if not installed)."""
    return share_dir(PACKAGE) / "config" / f"{NODE_NAME}.yaml"


def load_parameter_dict(path: str | Path | None = None) -> dict:
    """The `ros__parameters` mapping of vp_attitude_node in a params YAML (the mount included)."""
    path = Path(path) if path is not None else default_params_path()
    with open(path, encoding="utf-8") as fh:
        data = yaml.safe_load(fh)
    try:
        return dict(data[NODE_NAME]["ros__parameters"])
    except (KeyError, TypeError) as exc:
        raise ValueError(f"{path}: no '{NODE_NAME}: ros__parameters:' mapping") from exc


@dataclass(frozen=True)
class VpParams:
    """Estimator thresholds (meaning and defaults: config/vp_attitude_node.yaml)."""

    blur_kernel: int
    canny_low: float
    canny_high: float
    canny_reference_level: float
    rim_margin_px: float
    junction_angle_deg: float
    min_component_pixels: int
    plane_hypotheses: int
    plane_score_points: int
    plane_inlier_deg: float
    gradient_tolerance_deg: float
    min_pair_separation_deg: float
    max_planes_per_component: int
    min_plane_pixels: int
    min_plane_length_deg: float
    method: str
    vp_threshold: float
    vp_confidence: float
    vp_inlier_ratio: float
    vp_max_iterations: int
    min_normal_separation_deg: float
    triad_candidates: int
    refine_threshold: float
    min_planes_per_direction: int
    max_orthogonality_error_deg: float
    max_fit_rms_deg: float
    attitude_sigma_floor_px: float
    gate_chi2: float
    default_prior_sigma_deg: float
    reinit_after_rejections: int
    min_image_level: int
    seed: int

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, not {self.method!r}")

    @classmethod
    def from_dict(cls, values: dict) -> VpParams:
        """Build from a mapping holding every field (extra keys are an error)."""
        names = {f.name: f.type for f in dataclasses.fields(cls)}
        unknown = set(values) - set(names)
        missing = set(names) - set(values)
        if unknown or missing:
            raise ValueError(f"VpParams: unknown {sorted(unknown)}, missing {sorted(missing)}")
        cast = {"int": int, "float": float, "str": str}
        return cls(**{k: cast[names[k]](v) for k, v in values.items()})

    @classmethod
    def load(cls, path: str | Path | None = None) -> VpParams:
        """The defaults (installed YAML) or the node's section of another params file."""
        values = load_parameter_dict(path)
        values.pop(MOUNT_PARAMETER, None)
        return cls.from_dict(values)

    def at_focal(self, f: float) -> VpParams:
        """The thresholds for an image of focal length `f` (px/rad): the YAML's hold for the
        reference camera (REFERENCE_F); a coarser image scales the pixel counts and margins down
        and the angular tolerances up by f / REFERENCE_F, so that they stay the same in pixels.
        A finer image keeps the reference thresholds (the renders' noise does not shrink)."""
        k = min(1.0, f / REFERENCE_F)
        if k == 1.0:
            return self
        return dataclasses.replace(self, **{n: max(1, round(getattr(self, n) * k)) for n in PIXEL_COUNTS},
                                   rim_margin_px=self.rim_margin_px * k,
                                   **{n: getattr(self, n) / k for n in PIXEL_ANGLES})

    def replace(self, **changes) -> VpParams:
        """A copy with some fields changed (types cast like from_dict)."""
        return VpParams.from_dict({**dataclasses.asdict(self), **changes})
