"""The corridor world: the one place where walls are (pure Python, no ROS).

A scene YAML file (format in the package README) lists axis-aligned corridor
segments joined by right-angle turns (the seed's scenario, §5.3) and where the
decorations stand. The free space is the union of the corridor rectangles;
the walls are the boundary of that union. quad_dynamics (range sensor,
collisions), setpoint_planner and the POV-Ray generator all read it here.
"""
from __future__ import annotations

import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from fisheye_camera.share import share_dir

_EPS = 1e-9
_SIDES = ("left", "right")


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
    are on the side opposite ``window_side``; windows (with vertical-slat
    blinds) and columns on ``window_side``.
    """

    window_side: str
    doors: tuple[float, ...] = ()
    windows: tuple[tuple[float, float], ...] = ()
    columns: tuple[float, ...] = ()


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
            object.__setattr__(self, "_walls", _union_boundary(self))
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


def _as_points(xy) -> tuple[np.ndarray, bool]:
    pts = np.asarray(xy, dtype=float)
    single = pts.ndim == 1
    return pts.reshape(-1, 2), single


def _union_boundary(scene: Scene) -> np.ndarray:
    """Boundary of the union of the corridor rectangles as merged segments.

    Each rectangle edge is split at every other rectangle's edge coordinates;
    a piece is a wall when exactly one of its two sides is free space.
    """
    rects = []
    for i, (a0, a1, b0, b1) in enumerate(scene.corridor_bounds()):
        c = scene.corridors[i]
        corners = [c.start + a * c.direction + b * c.perp for a, b in ((a0, b0), (a1, b0), (a1, b1), (a0, b1))]
        rects.append(np.array(corners))
    xs = np.unique(np.round(np.concatenate([r[:, 0] for r in rects]), 9))
    ys = np.unique(np.round(np.concatenate([r[:, 1] for r in rects]), 9))
    pieces = []
    for r in rects:
        for k in range(4):
            p, q = r[k], r[(k + 1) % 4]
            horizontal = abs(p[1] - q[1]) < _EPS
            lo, hi = sorted((p[0], q[0]) if horizontal else (p[1], q[1]))
            cuts = xs if horizontal else ys
            stops = [lo] + [v for v in cuts if lo + _EPS < v < hi - _EPS] + [hi]
            for s0, s1 in zip(stops[:-1], stops[1:]):
                if horizontal:
                    a, b = np.array([s0, p[1]]), np.array([s1, p[1]])
                else:
                    a, b = np.array([p[0], s0]), np.array([p[0], s1])
                mid = (a + b) / 2.0
                n = np.array([0.0, 1.0]) if horizontal else np.array([1.0, 0.0])
                probe = np.array([mid + 1e-6 * n, mid - 1e-6 * n])
                free = scene._inside_each(probe, tol=0.0).any(axis=0)
                if free[0] != free[1]:
                    pieces.append((a, b))
    return _merge_collinear(pieces)


def _merge_collinear(pieces: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """Merge duplicate and touching collinear axis-aligned pieces."""
    groups: dict[tuple[bool, float], list[tuple[float, float]]] = {}
    for a, b in pieces:
        horizontal = abs(a[1] - b[1]) < _EPS
        key = (horizontal, round(float(a[1] if horizontal else a[0]), 9))
        lo, hi = sorted((a[0], b[0]) if horizontal else (a[1], b[1]))
        groups.setdefault(key, []).append((lo, hi))
    out = []
    for (horizontal, c), spans in sorted(groups.items()):
        spans.sort()
        merged = [list(spans[0])]
        for lo, hi in spans[1:]:
            if lo <= merged[-1][1] + 1e-9:
                merged[-1][1] = max(merged[-1][1], hi)
            else:
                merged.append([lo, hi])
        for lo, hi in merged:
            out.append([[lo, c], [hi, c]] if horizontal else [[c, lo], [c, hi]])
    return np.array(out, dtype=float)


def _scene_dir() -> Path:
    """Installed share/corridor_world/scenes, or the package source dir when not installed."""
    return share_dir("corridor_world") / "scenes"


def scene_path(name_or_path: str) -> Path:
    """Resolve a scene name (``two_corridors``) or a path to a YAML file."""
    looks_like_path = os.sep in name_or_path or name_or_path.endswith((".yaml", ".yml"))
    return Path(name_or_path) if looks_like_path else _scene_dir() / f"{name_or_path}.yaml"


def load_scene(name_or_path: str) -> Scene:
    """Load a scene by name (``<share>/corridor_world/scenes/<name>.yaml``) or path."""
    path = scene_path(name_or_path)
    if not path.is_file():
        raise ValueError(f"scene file not found: {path}")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise ValueError(f"scene file {path} is not valid YAML: {exc}") from exc
    try:
        return _parse_scene(data, path.stem)
    except (KeyError, TypeError, IndexError) as exc:
        raise ValueError(f"scene file {path}: missing or malformed field ({exc!r})") from exc


def _parse_scene(data: dict, default_name: str) -> Scene:
    if not isinstance(data, dict):
        raise ValueError("scene file must be a YAML mapping")
    width, height = float(data["width"]), float(data["height"])
    if width <= 0 or height <= 0:
        raise ValueError("width and height must be positive")
    turn = data.get("turn")
    if turn not in (None, "left", "right"):
        raise ValueError(f"turn must be 'left', 'right' or null, not {turn!r}")
    corridors, decor = [], []
    for entry in data["corridors"]:
        direction = np.asarray(entry["direction"], dtype=float)
        if direction.shape != (2,) or sorted(np.abs(direction).tolist()) != [0.0, 1.0]:
            raise ValueError(f"corridor direction must be axis-aligned unit, got {entry['direction']}")
        corridors.append(Corridor(np.asarray(entry["start"], dtype=float), direction, float(entry["length"])))
        side = entry.get("window_side", "right")
        if side not in _SIDES:
            raise ValueError(f"window_side must be 'left' or 'right', not {side!r}")
        decor.append(
            CorridorDecor(
                window_side=side,
                doors=tuple(float(v) for v in entry.get("doors", ())),
                windows=tuple((float(a), float(b)) for a, b in entry.get("windows", ())),
                columns=tuple(float(v) for v in entry.get("columns", ())),
            )
        )
    if not corridors:
        raise ValueError("a scene needs at least one corridor")
    _check_chain(corridors, turn, width)
    scene = Scene(
        name=str(data.get("name", default_name)),
        width=width,
        height=height,
        corridors=tuple(corridors),
        turn=turn,
        decor=tuple(decor),
        lights=tuple(tuple(float(v) for v in p) for p in data.get("lights", ())),
        materials={k: tuple(float(c) for c in v) for k, v in data.get("materials", {}).items()},
        wall_colours=tuple(data.get("wall_colours", ("purple", "white", "green"))),
        panel_length=float(data.get("panel_length", 4.0)),
    )
    _check_decor(scene)
    return scene


def _check_chain(corridors: list[Corridor], turn: str | None, width: float) -> None:
    """The world frame and the turn as INTERFACES.md and the brief fix them."""
    first = corridors[0]
    if not (np.allclose(first.start, 0.0) and np.allclose(first.direction, [1.0, 0.0])):
        raise ValueError("the first corridor must start at (0, 0) and run along +x")
    if (turn is None) != (len(corridors) == 1):
        raise ValueError("turn must be null for exactly one corridor and set otherwise")
    for prev, nxt in zip(corridors[:-1], corridors[1:]):
        sign = 1.0 if turn == "left" else -1.0
        want_dir = sign * prev.perp
        want_start = prev.start + (prev.length - width / 2.0) * prev.direction
        if not (np.allclose(nxt.direction, want_dir) and np.allclose(nxt.start, want_start)):
            raise ValueError(
                f"corridor after a {turn} turn must start at {want_start.tolist()} "
                f"with direction {want_dir.tolist()}"
            )


def _check_decor(scene: Scene) -> None:
    """Every door, window end and column must stand on a wall."""
    for i, d in enumerate(scene.decor):
        painted = "left" if d.window_side == "right" else "right"
        items = [(painted, a) for a in d.doors] + [(d.window_side, a) for a in d.columns]
        items += [(d.window_side, a) for span in d.windows for a in span]
        for side, along in items:
            if not scene.on_wall(scene.wall_point(i, side, along)):
                raise ValueError(f"corridor {i}: decoration at {along} m on the {side} side is not on a wall")
