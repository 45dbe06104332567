"""The vision's measurements as the fused navigation takes them (fusion.py): plain values, no ROS."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class VisionAttitude:
    """R_world_base seen by the vision at its image's stamp, and its covariance about the world's axes."""

    t_ns: int
    R_world_base: np.ndarray
    cov_world: np.ndarray


@dataclass(frozen=True)
class VisionCorridor:
    """The corridor pose at its image's stamp: the corridor's frame id, its direction (world,
    horizontal unit vector), lateral offset and end-wall distance with variances (NaN: unseen)."""

    t_ns: int
    corridor: str
    direction: tuple[float, float]
    lateral: float
    lateral_var: float
    end: float
    end_var: float
