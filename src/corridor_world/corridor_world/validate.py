"""Placement checks of a parsed scene (pure Python, no ROS): the corridors form one
connected chain of right-angle turns (§5.3) that never crosses itself; every door,
window and column stands on a wall; lights and props are inside the free space;
exterior objects clear of the walls; the user's POV-Ray include exists.

Each check raises ValueError with a one-line reason (``load_scene`` adds the file).
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .elements import COLUMN_WIDTH, DOOR_HEIGHT, DOOR_WIDTH, WALL_THICKNESS, WINDOW_TOP
from .geometry import convex_overlap, grown

if TYPE_CHECKING:
    from .scene import Scene


def check_scene(scene: Scene) -> None:
    """Every check of the module docstring, in the order a reader fixes them."""
    _check_chain(scene)
    _check_no_crossing(scene)
    _check_decor(scene)
    _check_lights(scene)
    _check_props(scene)
    _check_exterior(scene)
    if scene.include_sdl is not None and not scene.include_sdl.is_file():
        raise ValueError(f"include_sdl file not found: {scene.include_sdl}")


def _check_chain(scene: Scene) -> None:
    """The world frame and the turns as INTERFACES.md fixes them; each corridor starts in
    the end square of the previous one, so the free space is connected."""
    corridors, turn, width = scene.corridors, scene.turn, scene.width
    first = corridors[0]
    if not (np.allclose(first.start, 0.0) and np.allclose(first.direction, [1.0, 0.0])):
        raise ValueError("the first corridor must start at (0, 0) and run along +x")
    if (turn is None) != (len(corridors) == 1):
        raise ValueError("turn must be null for exactly one corridor and set otherwise")
    for i, (prev, nxt) in enumerate(zip(corridors[:-1], corridors[1:])):
        shortest = width if i == 0 else width / 2.0
        if prev.length < shortest:
            raise ValueError(f"corridors[{i}].length {prev.length:g} m is too short for its turn "
                             f"(at least {shortest:g} m at width {width:g} m)")
        sign = 1.0 if turn == "left" else -1.0
        want_dir = sign * prev.perp
        want_start = prev.start + (prev.length - width / 2.0) * prev.direction
        if not (np.allclose(nxt.direction, want_dir) and np.allclose(nxt.start, want_start)):
            raise ValueError(
                f"corridors[{i + 1}] after a {turn} turn must start at {want_start.tolist()} "
                f"with direction {want_dir.tolist()}"
            )


def _check_no_crossing(scene: Scene) -> None:
    """Corridors that are not consecutive must not overlap (the walls would be wrong)."""
    rects = scene.corridor_rectangles()
    for i in range(len(rects)):
        for j in range(i + 2, len(rects)):
            if convex_overlap(rects[i], rects[j], tol=0.0):
                raise ValueError(f"corridors[{j}] crosses corridors[{i}]: the corridors must not overlap")


def _check_decor(scene: Scene) -> None:
    """Both edges of every door and column, and both ends of every window, on a wall;
    doors and windows under the ceiling."""
    for i, d in enumerate(scene.decor):
        painted = "left" if d.window_side == "right" else "right"
        items = [("door", painted, a, DOOR_WIDTH / 2.0) for a in d.doors]
        items += [("column", d.window_side, a, COLUMN_WIDTH / 2.0) for a in d.columns]
        items += [("window end", d.window_side, a, 0.0) for span in d.windows for a in span]
        for what, side, along, half in items:
            for a in (along - half, along + half):
                if not scene.on_wall(scene.wall_point(i, side, a)):
                    raise ValueError(f"corridors[{i}]: the {what} at {along:g} m on the {side} side "
                                     f"is not on a wall (at {a:g} m)")
        if d.windows and scene.height < WINDOW_TOP:
            raise ValueError(f"height {scene.height:g} m is below the windows' top ({WINDOW_TOP:g} m)")
        if d.doors and scene.height < DOOR_HEIGHT + 0.1:
            raise ValueError(f"height {scene.height:g} m is below the doors' top ({DOOR_HEIGHT + 0.1:g} m)")


def _check_lights(scene: Scene) -> None:
    for k, (x, y, z) in enumerate(scene.lights):
        if not scene.inside([x, y]) or not 0.0 < z < scene.height:
            raise ValueError(f"lights[{k}] at {[x, y, z]} is not inside the corridors (0 < z < {scene.height:g})")


def _check_props(scene: Scene) -> None:
    """Each prop's floor plan inside the free space (touching a wall is fine), its top
    under the ceiling."""
    walls = scene.wall_segments()
    for k, p in enumerate(scene.props):
        poly = p.footprint()
        outside = not bool(np.all(scene.inside(poly))) or any(convex_overlap(w, poly) for w in walls)
        if outside:
            raise ValueError(f"props[{k}] ({p.shape} at {list(p.centre)}) is not inside the corridors")
        if p.z + p.size[2] > scene.height:
            raise ValueError(f"props[{k}] ({p.shape} at {list(p.centre)}) reaches above the ceiling "
                             f"({p.z + p.size[2]:g} > {scene.height:g} m)")


def _check_exterior(scene: Scene) -> None:
    """Each exterior object's floor plan clear of every corridor and its walls."""
    rects = [grown(r, WALL_THICKNESS) for r in scene.corridor_rectangles()]
    for k, e in enumerate(scene.exterior):
        poly = e.footprint()
        if any(convex_overlap(poly, r) for r in rects):
            raise ValueError(f"exterior[{k}] ({e.kind} at {list(e.centre)}) is inside the corridors or their walls "
                             f"(keep {WALL_THICKNESS:g} m outside the free space)")
