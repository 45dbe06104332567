"""POV-Ray SDL primitives in world ENU: POV-Ray is left-handed and y-up, so a world
point (x, y, z) is written <x, z, y>."""
from __future__ import annotations

import numpy as np


def pov(v) -> str:
    """World ENU point or vector -> POV-Ray <x, z, y>."""
    x, y, z = (float(c) for c in v)
    return f"<{x:.6f}, {z:.6f}, {y:.6f}>"


def rgb(c) -> str:
    """An (r, g, b) in 0..1 as a POV-Ray colour."""
    r, g, b = (float(v) for v in c)
    return f"rgb <{r:.4f}, {g:.4f}, {b:.4f}>"


def box(lo, hi, texture: str) -> str:
    """An axis-aligned box between two world corners, with a declared texture."""
    lo, hi = np.minimum(lo, hi), np.maximum(lo, hi)
    return f"box {{ {pov(lo)}, {pov(hi)} texture {{ {texture} }} }}\n"


def placement(ex, ey, ez, origin) -> str:
    """The POV-Ray ``matrix`` that carries local ENU axes (x, y, z) onto the world
    vectors ``ex``, ``ey``, ``ez`` and the local origin onto ``origin``: objects are then
    written in local coordinates with ``pov``. (POV-Ray's matrix rows are the images of
    its own x, y, z axes, i.e. of local x, z, y.)"""
    rows = [pov(ex), pov(ez), pov(ey), pov(origin)]
    return "matrix <" + ", ".join(r[1:-1] for r in rows) + ">"


def yawed(yaw_rad: float, origin) -> str:
    """``placement`` of a local frame turned by ``yaw_rad`` about the vertical."""
    c, s = np.cos(yaw_rad), np.sin(yaw_rad)
    return placement([c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0], origin)


class Frame:
    """Placement on one wall: along-wall unit u, inward normal n (into the corridor)."""

    def __init__(self, origin: np.ndarray, u: np.ndarray, n: np.ndarray) -> None:
        self.origin, self.u, self.n = origin, u, n

    def point(self, along: float, depth: float, z: float) -> np.ndarray:
        """World point ``along`` the wall, ``depth`` into the corridor, at height ``z``."""
        xy = self.origin + along * self.u + depth * self.n
        return np.array([xy[0], xy[1], z])

    def box(self, a0: float, a1: float, d0: float, d1: float, z0: float, z1: float, texture: str) -> str:
        """A box spanning along [a0, a1], depth [d0, d1], height [z0, z1]."""
        return box(self.point(a0, d0, z0), self.point(a1, d1, z1), texture)
