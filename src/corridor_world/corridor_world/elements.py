"""The dressing of a scene beyond its structural walls (pure Python, no ROS): window
blinds, props inside the corridors, buildings and trees outside, the sun.

Each ``parse_*`` takes the YAML mapping of one element and returns its dataclass, or
raises ValueError with a one-line reason naming the element (``where``). Placement
against the walls is checked in ``validate``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .geometry import rectangle

WALL_THICKNESS = 0.2
"""Walls are solid this far outside the free space; exterior objects keep clear of it."""
DOOR_WIDTH, DOOR_HEIGHT = 0.9, 2.1
SILL_HEIGHT, WINDOW_TOP = 0.85, 2.6
COLUMN_WIDTH, COLUMN_DEPTH = 0.30, 0.12
GREY = (0.6, 0.6, 0.6)
TREE_GREEN = (0.25, 0.45, 0.2)
BUILDING_GREY = (0.7, 0.68, 0.64)
MIN_SLAT_PITCH = 0.02
"""Finer blinds than this would cost thousands of slats per window."""


@dataclass(frozen=True)
class Blinds:
    """Slats across a window: long axis at ``angle_deg`` from the horizontal in the window
    plane (90 = vertical, the seed's look, §5.3), one every ``pitch_m`` (between centre
    lines), ``slat_width_m`` wide, turned ``tilt_deg`` about the long axis (0 = flat)."""

    angle_deg: float = 90.0
    pitch_m: float = 0.1
    slat_width_m: float = 0.089
    tilt_deg: float = 0.0


@dataclass(frozen=True)
class Prop:
    """Furniture standing in a corridor: a box, or a cylinder (``axis`` vertical, or
    horizontal along ``yaw_deg``). ``size`` is the bounding box (length along yaw,
    width, height) above the base height ``z``."""

    shape: str
    centre: tuple[float, float]
    size: tuple[float, float, float]
    yaw_deg: float = 0.0
    z: float = 0.0
    colour: tuple[float, float, float] = GREY
    axis: str = "vertical"

    def footprint(self) -> np.ndarray:
        """(4, 2) corners of the floor-plan bounding rectangle."""
        return rectangle(self.centre, self.size[0], self.size[1], math.radians(self.yaw_deg))


@dataclass(frozen=True)
class ExteriorObject:
    """A building (a box of ``size`` at ``yaw_deg``) or a tree (trunk and round crown;
    ``size`` = crown diameter twice, then total height) outside the windows."""

    kind: str
    centre: tuple[float, float]
    size: tuple[float, float, float]
    yaw_deg: float = 0.0
    colour: tuple[float, float, float] = BUILDING_GREY

    def footprint(self) -> np.ndarray:
        """(4, 2) corners of the floor-plan bounding rectangle."""
        return rectangle(self.centre, self.size[0], self.size[1], math.radians(self.yaw_deg))


@dataclass(frozen=True)
class Sun:
    """A directional light (parallel rays) from ``azimuth_deg`` (ENU, from +x towards +y)
    and ``elevation_deg`` above the horizon; shadows through windows and blinds."""

    azimuth_deg: float
    elevation_deg: float
    intensity: float = 1.0

    def direction(self) -> np.ndarray:
        """Unit vector from the scene towards the sun (world ENU)."""
        az, el = math.radians(self.azimuth_deg), math.radians(self.elevation_deg)
        return np.array([math.cos(az) * math.cos(el), math.sin(az) * math.cos(el), math.sin(el)])


def keys(data, where: str, required: tuple[str, ...], optional: tuple[str, ...] = ()) -> dict:
    """``data`` as a mapping with every required key and no unknown one."""
    if not isinstance(data, dict):
        raise ValueError(f"{where} must be a mapping, not {type(data).__name__}")
    unknown = sorted(set(data) - set(required) - set(optional))
    if unknown:
        raise ValueError(f"{where}: unknown key {unknown[0]!r} (known: {', '.join(required + optional)})")
    missing = [k for k in required if k not in data]
    if missing:
        raise ValueError(f"{where}: missing key {missing[0]!r}")
    return data


def number(value, where: str, lo: float = -math.inf, hi: float = math.inf, open_lo: bool = False) -> float:
    """A finite float in [lo, hi] (or (lo, hi] with ``open_lo``)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{where} must be a number, not {value!r}")
    v = float(value)
    if not math.isfinite(v) or v < lo or v > hi or (open_lo and v == lo):
        bound = f"{'(' if open_lo else '['}{lo:g}, {hi:g}]"
        raise ValueError(f"{where} must be a finite number in {bound}, not {value!r}")
    return v


def vector(value, where: str, n: int, lo: float = -math.inf, hi: float = math.inf) -> tuple[float, ...]:
    """A list of ``n`` finite numbers in [lo, hi]."""
    if not isinstance(value, (list, tuple)) or len(value) != n:
        raise ValueError(f"{where} must be a list of {n} numbers, not {value!r}")
    return tuple(number(v, f"{where}[{k}]", lo, hi) for k, v in enumerate(value))


def colour(value, where: str) -> tuple[float, float, float]:
    """An [r, g, b] in 0..1."""
    return vector(value, where, 3, 0.0, 1.0)


def _size(d: dict, where: str) -> tuple[float, float, float]:
    """A box's [length, width, height], all positive."""
    size = vector(d["size"], f"{where}.size", 3, 0.0)
    if min(size) <= 0.0:
        raise ValueError(f"{where}.size must be positive, not {d['size']!r}")
    return size


def _placement(d: dict, where: str, default_colour) -> dict:
    """The centre, yaw_deg and colour of a prop or an exterior object."""
    return {
        "centre": vector(d["centre"], f"{where}.centre", 2),
        "yaw_deg": number(d.get("yaw_deg", 0.0), f"{where}.yaw_deg", -360.0, 360.0),
        "colour": colour(d.get("colour", default_colour), f"{where}.colour"),
    }


def parse_blinds(data, where: str) -> Blinds | None:
    """``null`` (no blinds) or {angle_deg, pitch_m, slat_width_m, tilt_deg}, defaults as Blinds."""
    if data is None:
        return None
    d = keys(data, where, (), ("angle_deg", "pitch_m", "slat_width_m", "tilt_deg"))
    base = Blinds()
    return Blinds(
        angle_deg=number(d.get("angle_deg", base.angle_deg), f"{where}.angle_deg", 0.0, 180.0),
        pitch_m=number(d.get("pitch_m", base.pitch_m), f"{where}.pitch_m", MIN_SLAT_PITCH, 1.0),
        slat_width_m=number(d.get("slat_width_m", base.slat_width_m), f"{where}.slat_width_m", 0.0, 1.0, True),
        tilt_deg=number(d.get("tilt_deg", base.tilt_deg), f"{where}.tilt_deg", -90.0, 90.0),
    )


def parse_prop(data, where: str) -> Prop:
    """A box {shape, centre, size, yaw_deg, z, colour} or a cylinder {shape, centre,
    radius, length, axis, yaw_deg, z, colour}."""
    shape = data.get("shape") if isinstance(data, dict) else None
    common = ("yaw_deg", "z", "colour")
    if shape == "box":
        d = keys(data, where, ("shape", "centre", "size"), common)
        size, axis = _size(d, where), "vertical"
    elif shape == "cylinder":
        d = keys(data, where, ("shape", "centre", "radius", "length"), common + ("axis",))
        r = number(d["radius"], f"{where}.radius", 0.0, open_lo=True)
        length = number(d["length"], f"{where}.length", 0.0, open_lo=True)
        axis = d.get("axis", "vertical")
        if axis not in ("vertical", "horizontal"):
            raise ValueError(f"{where}.axis must be 'vertical' or 'horizontal', not {axis!r}")
        size = (2 * r, 2 * r, length) if axis == "vertical" else (length, 2 * r, 2 * r)
    else:
        raise ValueError(f"{where}.shape must be 'box' or 'cylinder', not {shape!r}")
    z = number(d.get("z", 0.0), f"{where}.z", 0.0)
    return Prop(shape=shape, size=size, z=z, axis=axis, **_placement(d, where, GREY))


def parse_exterior(data, where: str) -> ExteriorObject:
    """A building {kind, centre, size, yaw_deg, colour} or a tree {kind, centre, height,
    crown_radius, colour}."""
    kind = data.get("kind") if isinstance(data, dict) else None
    if kind == "building":
        d = keys(data, where, ("kind", "centre", "size"), ("yaw_deg", "colour"))
        size, default = _size(d, where), BUILDING_GREY
    elif kind == "tree":
        d = keys(data, where, ("kind", "centre", "height", "crown_radius"), ("colour",))
        h = number(d["height"], f"{where}.height", 0.0, open_lo=True)
        r = number(d["crown_radius"], f"{where}.crown_radius", 0.0, h / 2.0, open_lo=True)
        size, default = (2 * r, 2 * r, h), TREE_GREEN
    else:
        raise ValueError(f"{where}.kind must be 'building' or 'tree', not {kind!r}")
    return ExteriorObject(kind=kind, size=size, **_placement(d, where, default))


def parse_sun(data, where: str = "sun") -> Sun:
    """{azimuth_deg, elevation_deg (0..90, exclusive), intensity > 0}."""
    d = keys(data, where, ("azimuth_deg", "elevation_deg"), ("intensity",))
    elevation = number(d["elevation_deg"], f"{where}.elevation_deg", 0.0, 89.9, open_lo=True)
    return Sun(
        azimuth_deg=number(d["azimuth_deg"], f"{where}.azimuth_deg", -360.0, 360.0),
        elevation_deg=elevation,
        intensity=number(d.get("intensity", 1.0), f"{where}.intensity", 0.0, 10.0, open_lo=True),
    )


def items(d: dict, key: str, default=()) -> list:
    """``d[key]`` as a list (absent or null: ``default``)."""
    value = d.get(key, default)
    if value is None:
        return []
    if not isinstance(value, (list, tuple)):
        raise ValueError(f"{key} must be a list, not {value!r}")
    return list(value)


def mapping(d: dict, key: str) -> dict:
    """``d[key]`` as a mapping (absent or null: empty)."""
    value = d.get(key) or {}
    if not isinstance(value, dict):
        raise ValueError(f"{key} must be a mapping, not {value!r}")
    return value


def parse_window(w, where: str, blinds: Blinds | None) -> tuple[tuple[float, float], Blinds | None]:
    """[from, to] with the corridor's ``blinds``, or {span: [from, to], blinds: ...} for
    this window's own."""
    if isinstance(w, dict):
        d = keys(w, where, ("span",), ("blinds",))
        if "blinds" in d:
            blinds = parse_blinds(d["blinds"], f"{where}.blinds")
        w, where = d["span"], f"{where}.span"
    a0, a1 = vector(w, where, 2)
    if a1 <= a0:
        raise ValueError(f"{where}: a window must span [from, to] with from < to, not {[a0, a1]}")
    return (a0, a1), blinds
