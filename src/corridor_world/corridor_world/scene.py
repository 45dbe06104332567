"""The corridor world: the one place where walls are (pure Python, no ROS).

A scene YAML file (format in the package README) lists axis-aligned corridor
segments joined by right-angle turns (the seed's scenario, §5.3), where the
decorations stand on the walls, and the dressing (``elements``): blinds, props,
buildings and trees outside, the sun, a user's own POV-Ray include. The free
space is the union of the corridor rectangles; the walls are the boundary of
that union. quad_dynamics (range sensor, collisions), setpoint_planner and the
POV-Ray generator all read it here; ``validate`` refuses a bad file on load.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from fisheye_camera.share import share_dir

from . import elements as el
from . import validate
from .elements import Blinds, ExteriorObject, Prop, Sun
from .geometry import EPS as _EPS
from .geometry import as_points as _as_points
from .geometry import union_boundary


@dataclass(frozen=True)
class Corridor:
    """One straight corridor segment in world ENU metres."""

    start: np.ndarray
    direction: np.ndarray
    length: float

    @property
    def perp(self) -> np.ndarray:
        """Unit vector to the left of ``direction`` (z up)."""
        return np.array([-self.direction[1], self.direction[0]])


@dataclass(frozen=True)
class CorridorDecor:
    """Decorations of one corridor, as along-corridor distances from its start.

    Painted walls (``wall_colours`` cycled every ``panel_length``) and doors
    are on the side opposite ``window_side``; windows (``blinds[k]`` across
    window k, None for none; by default the seed's vertical slats on every
    window) and columns on ``window_side``.
    """

    window_side: str
    doors: tuple[float, ...] = ()
    windows: tuple[tuple[float, float], ...] = ()
    columns: tuple[float, ...] = ()
    blinds: tuple[Blinds | None, ...] = ()

    def __post_init__(self) -> None:
        if not self.blinds:
            object.__setattr__(self, "blinds", (Blinds(),) * len(self.windows))
        if len(self.blinds) != len(self.windows):
            raise ValueError(f"{len(self.blinds)} blinds for {len(self.windows)} windows")


@dataclass(frozen=True)
class Scene:
    """A corridor world: geometry plus what the renderer needs to dress it."""

    name: str
    width: float
    height: float
    corridors: tuple[Corridor, ...]
    turn: str | None
    decor: tuple[CorridorDecor, ...] = ()
    lights: tuple[tuple[float, float, float], ...] = ()
    materials: dict = field(default_factory=dict)
    wall_colours: tuple[str, ...] = ("purple", "white", "green")
    panel_length: float = 4.0
    props: tuple[Prop, ...] = ()
    exterior: tuple[ExteriorObject, ...] = ()
    sun: Sun | None = None
    include_sdl: Path | None = None

    @property
    def outdoor(self) -> bool:
        """Windows open onto the outside (sky, ground, ``exterior``) when there is an
        exterior or a sun; otherwise they are bright panes (the seed's look)."""
        return bool(self.exterior) or self.sun is not None

    def corridor_rectangles(self) -> list[np.ndarray]:
        """(4, 2) world corners of each corridor rectangle, counter-clockwise."""
        out = []
        for c, (a0, a1, b0, b1) in zip(self.corridors, self.corridor_bounds()):
            out.append(np.array([c.start + a * c.direction + b * c.perp
                                 for a, b in ((a0, b0), (a1, b0), (a1, b1), (a0, b1))]))
        return out

    def corridor_bounds(self) -> np.ndarray:
        """(M, 4) [a0, a1, b0, b1] of each corridor rectangle in its own frame."""
        half = self.width / 2.0
        return np.array(
            [[0.0 if i == 0 else -half, c.length, -half, half] for i, c in enumerate(self.corridors)]
        )

    def _local(self, xy: np.ndarray, i: int) -> tuple[np.ndarray, np.ndarray]:
        """Along (a) and lateral (b) coordinates of points ``xy`` (N, 2) in corridor i."""
        c = self.corridors[i]
        d = xy - c.start
        return d @ c.direction, d @ c.perp

    def _inside_each(self, xy: np.ndarray, tol: float = _EPS) -> np.ndarray:
        """(M, N) bool: point n inside corridor rectangle m (boundary included)."""
        bounds = self.corridor_bounds()
        out = np.empty((len(self.corridors), len(xy)), dtype=bool)
        for i, (a0, a1, b0, b1) in enumerate(bounds):
            a, b = self._local(xy, i)
            out[i] = (a >= a0 - tol) & (a <= a1 + tol) & (b >= b0 - tol) & (b <= b1 + tol)
        return out

    def wall_segments(self) -> np.ndarray:
        """(N, 2, 2) wall segments: the boundary of the union of corridor rectangles."""
        if "_walls" not in self.__dict__:
            object.__setattr__(self, "_walls", union_boundary(self.corridor_rectangles(), self._inside_each))
        return self.__dict__["_walls"]

    def inside(self, xy) -> bool | np.ndarray:
        """True where ``xy`` ((2,) or (N, 2)) lies in the free space (walls included)."""
        pts, single = _as_points(xy)
        res = self._inside_each(pts).any(axis=0)
        return bool(res[0]) if single else res

    def range_along(self, xy, heading_rad: float) -> float:
        """Distance along a horizontal ray from ``xy`` at ``heading_rad`` (from +x, CCW)
        to the nearest wall; ``inf`` if the ray meets none."""
        p = np.asarray(xy, dtype=float)
        u = np.array([math.cos(heading_rad), math.sin(heading_rad)])
        seg = self.wall_segments()
        a, e = seg[:, 0], seg[:, 1] - seg[:, 0]
        denom = u[0] * e[:, 1] - u[1] * e[:, 0]
        ok = np.abs(denom) > _EPS
        w = a - p
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (w[:, 0] * e[:, 1] - w[:, 1] * e[:, 0]) / denom
            s = (w[:, 0] * u[1] - w[:, 1] * u[0]) / denom
        hit = ok & (t > _EPS) & (s >= -_EPS) & (s <= 1.0 + _EPS)
        return float(t[hit].min()) if hit.any() else math.inf

    def wall_clearance(self, xy) -> float | np.ndarray:
        """Distance from ``xy`` ((2,) or (N, 2)) to the nearest wall segment;
        negative outside the free space."""
        pts, single = _as_points(xy)
        seg = self.wall_segments()
        a, e = seg[:, 0], seg[:, 1] - seg[:, 0]
        w = pts[:, None, :] - a[None]
        s = np.clip((w * e[None]).sum(-1) / (e * e).sum(-1)[None], 0.0, 1.0)
        dist = np.linalg.norm(w - s[..., None] * e[None], axis=-1).min(axis=1)
        res = np.where(self._inside_each(pts).any(axis=0), dist, -dist)
        return float(res[0]) if single else res

    def lateral_deviation(self, xy) -> float | np.ndarray:
        """Distance from the centre line of the corridor containing ``xy`` (min over
        containing corridors); outside the free space, the distance to the nearest
        centre-line segment. Accepts (2,) or (N, 2)."""
        pts, single = _as_points(xy)
        bounds = self.corridor_bounds()
        inside = self._inside_each(pts)
        lat = np.empty((len(self.corridors), len(pts)))
        line = np.empty_like(lat)
        for i, (a0, a1, _, _) in enumerate(bounds):
            a, b = self._local(pts, i)
            lat[i] = np.abs(b)
            line[i] = np.hypot(b, np.clip(a, a0, a1) - a)
        res = np.where(inside.any(axis=0), np.where(inside, lat, np.inf).min(axis=0), line.min(axis=0))
        return float(res[0]) if single else res

    def side_offset(self, i: int, side: str) -> np.ndarray:
        """Unit vector from corridor i's centre line to its ``side`` ('left'/'right') wall."""
        return self.corridors[i].perp * (1.0 if side == "left" else -1.0)

    def wall_point(self, i: int, side: str, along: float) -> np.ndarray:
        """The xy point on corridor i's ``side`` wall at ``along`` metres from its start."""
        c = self.corridors[i]
        return c.start + along * c.direction + self.side_offset(i, side) * (self.width / 2.0)

    def on_wall(self, xy: np.ndarray, tol: float = 1e-6) -> bool:
        """True if ``xy`` lies on a wall segment."""
        seg = self.wall_segments()
        a, e = seg[:, 0], seg[:, 1] - seg[:, 0]
        w = np.asarray(xy, dtype=float) - a
        s = np.clip((w * e).sum(-1) / (e * e).sum(-1), 0.0, 1.0)
        return bool(np.linalg.norm(w - s[:, None] * e, axis=-1).min() <= tol)


def _scene_dir() -> Path:
    """Installed share/corridor_world/scenes, or the package source dir when not installed."""
    return share_dir("corridor_world") / "scenes"


def scene_path(name_or_path: str) -> Path:
    """Resolve a scene name (``two_corridors``) or a path to a YAML file."""
    looks_like_path = os.sep in name_or_path or name_or_path.endswith((".yaml", ".yml"))
    return Path(name_or_path) if looks_like_path else _scene_dir() / f"{name_or_path}.yaml"


def load_scene(name_or_path: str) -> Scene:
    """Load a scene by name (``<share>/corridor_world/scenes/<name>.yaml``) or path.

    Every fault of the file is a ValueError whose message is one line naming the file."""
    path = scene_path(name_or_path)
    if not path.is_file():
        raise ValueError(f"scene file not found: {path}")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        raise ValueError(f"scene file {path}: not valid YAML: {getattr(exc, 'problem', None) or exc}{where}"
                         .replace("\n", " ")) from None
    try:
        return _parse_scene(data, path)
    except ValueError as exc:
        raise ValueError(f"scene file {path}: {exc}".replace("\n", " ")) from None


_TOP_REQUIRED = ("width", "height", "corridors")
_TOP_OPTIONAL = ("name", "description", "turn", "wall_colours", "panel_length", "lights", "materials",
                 "blinds", "props", "exterior", "sun", "include_sdl")
_CORRIDOR_KEYS = ("window_side", "doors", "windows", "columns", "blinds")


def _parse_scene(data, path: Path) -> Scene:
    """The Scene of a YAML mapping, every field checked, then its placement (``validate``)."""
    d = el.keys(data, "the scene", _TOP_REQUIRED, _TOP_OPTIONAL)
    width = el.number(d["width"], "width", 0.0, open_lo=True)
    height = el.number(d["height"], "height", 0.0, open_lo=True)
    turn = d.get("turn")
    if turn not in (None, "left", "right"):
        raise ValueError(f"turn must be 'left', 'right' or null, not {turn!r}")
    blinds = el.parse_blinds(d.get("blinds", {}), "blinds")
    entries = d["corridors"]
    if not isinstance(entries, list) or not entries:
        raise ValueError("corridors must be a non-empty list")
    parsed = [_parse_corridor(e, f"corridors[{i}]", blinds) for i, e in enumerate(entries)]
    include = d.get("include_sdl")
    scene = Scene(
        name=str(d.get("name", path.stem)),
        width=width,
        height=height,
        corridors=tuple(c for c, _ in parsed),
        turn=turn,
        decor=tuple(dec for _, dec in parsed),
        lights=tuple(el.vector(p, f"lights[{k}]", 3) for k, p in enumerate(el.items(d, "lights"))),
        materials={str(k): el.colour(v, f"materials.{k}") for k, v in el.mapping(d, "materials").items()},
        wall_colours=tuple(str(v) for v in el.items(d, "wall_colours", ["purple", "white", "green"])),
        panel_length=el.number(d.get("panel_length", 4.0), "panel_length", 0.0, open_lo=True),
        props=tuple(el.parse_prop(p, f"props[{k}]") for k, p in enumerate(el.items(d, "props"))),
        exterior=tuple(el.parse_exterior(p, f"exterior[{k}]") for k, p in enumerate(el.items(d, "exterior"))),
        sun=None if d.get("sun") is None else el.parse_sun(d["sun"]),
        include_sdl=None if include is None else (path.parent / str(include)).resolve(),
    )
    validate.check_scene(scene)
    return scene


def _parse_corridor(entry, where: str, blinds: Blinds | None) -> tuple[Corridor, CorridorDecor]:
    """One ``corridors`` entry; ``blinds`` are the scene's, for windows that name none."""
    e = el.keys(entry, where, ("start", "direction", "length"), _CORRIDOR_KEYS)
    direction = np.array(el.vector(e["direction"], f"{where}.direction", 2))
    if sorted(np.abs(direction).tolist()) != [0.0, 1.0]:
        raise ValueError(f"{where}.direction must be an axis-aligned unit vector, not {e['direction']!r}")
    length = el.number(e["length"], f"{where}.length", 0.0, open_lo=True)
    side = e.get("window_side", "right")
    if side not in ("left", "right"):
        raise ValueError(f"{where}.window_side must be 'left' or 'right', not {side!r}")
    if "blinds" in e:
        blinds = el.parse_blinds(e["blinds"], f"{where}.blinds")
    spans, window_blinds = [], []
    for k, w in enumerate(el.items(e, "windows")):
        span, b = el.parse_window(w, f"{where}.windows[{k}]", blinds)
        spans.append(span)
        window_blinds.append(b)
    decor = CorridorDecor(
        window_side=side,
        doors=tuple(el.number(v, f"{where}.doors[{k}]") for k, v in enumerate(el.items(e, "doors"))),
        windows=tuple(spans),
        columns=tuple(el.number(v, f"{where}.columns[{k}]") for k, v in enumerate(el.items(e, "columns"))),
        blinds=tuple(window_blinds),
    )
    return Corridor(np.array(el.vector(e["start"], f"{where}.start", 2)), direction, length), decor
