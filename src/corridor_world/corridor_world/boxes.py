"""The scene as simple boxes for 3-D views (pure Python, no ROS): walls, floor, doors
and windows of the corridor world (§5.3), each a centre, a size, a yaw and a colour.

The live Foxglove view (SceneUpdate) and the run bag (visualization_msgs/MarkerArray)
both draw these boxes, so the two show the same corridor.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .scene import Scene

WALL_THICKNESS = 0.10
FLOOR_THICKNESS = 0.02
DOOR_WIDTH, DOOR_HEIGHT, DOOR_DEPTH = 0.9, 2.1, 0.04
SILL_HEIGHT, WINDOW_TOP, WINDOW_DEPTH = 0.85, 2.6, 0.02
WINDOW_ALPHA = 0.6
KINDS = ("wall", "floor", "door", "window")
_GREY = (0.8, 0.8, 0.8)


@dataclass(frozen=True)
class Box:
    """One box in world ENU metres: ``size`` is (along, across, height) in its own axes,
    which are the world axes turned by ``yaw`` about z."""

    kind: str
    centre: tuple[float, float, float]
    size: tuple[float, float, float]
    yaw: float
    colour: tuple[float, float, float, float]

    @property
    def quaternion(self) -> tuple[float, float, float, float]:
        """(x, y, z, w) of the box's orientation: ``yaw`` about z."""
        return (0.0, 0.0, math.sin(self.yaw / 2.0), math.cos(self.yaw / 2.0))


def _colour(scene: Scene, name: str, alpha: float = 1.0) -> tuple[float, float, float, float]:
    r, g, b = scene.materials.get(name, _GREY)
    return (r, g, b, alpha)


def wall_boxes(scene: Scene) -> list[Box]:
    """One box per wall segment of ``Scene.wall_segments``, outside the free space."""
    out = []
    for a, b in scene.wall_segments():
        along = b - a
        normal = np.array([-along[1], along[0]]) / np.linalg.norm(along)
        mid = (a + b) / 2.0
        if scene.inside(mid + 1e-3 * normal):
            normal = -normal
        cx, cy = mid + normal * WALL_THICKNESS / 2.0
        out.append(Box("wall", (float(cx), float(cy), scene.height / 2.0),
                       (float(np.linalg.norm(along)), WALL_THICKNESS, scene.height),
                       math.atan2(along[1], along[0]), _colour(scene, "white")))
    return out


def floor_boxes(scene: Scene) -> list[Box]:
    """One floor slab per corridor rectangle, its top at z = 0."""
    out = []
    for c, (a0, a1, _, _) in zip(scene.corridors, scene.corridor_bounds()):
        cx, cy = c.start + c.direction * (a0 + a1) / 2.0
        out.append(Box("floor", (float(cx), float(cy), -FLOOR_THICKNESS / 2.0),
                       (float(a1 - a0), scene.width, FLOOR_THICKNESS),
                       math.atan2(c.direction[1], c.direction[0]), _colour(scene, "floor")))
    return out


def _on_wall(scene: Scene, i: int, side: str, along: float, depth: float) -> tuple[float, float]:
    """xy of a point ``depth / 2`` in front of corridor i's ``side`` wall, ``along`` from its start."""
    x, y = scene.wall_point(i, side, along) - scene.side_offset(i, side) * depth / 2.0
    return float(x), float(y)


def decor_boxes(scene: Scene) -> list[Box]:
    """Doors (on the painted side) and windows (on ``window_side``) of every corridor."""
    out = []
    for i, (c, d) in enumerate(zip(scene.corridors, scene.decor)):
        yaw = math.atan2(c.direction[1], c.direction[0])
        painted = "left" if d.window_side == "right" else "right"
        for a in d.doors:
            out.append(Box("door", (*_on_wall(scene, i, painted, a, DOOR_DEPTH), DOOR_HEIGHT / 2.0),
                           (DOOR_WIDTH, DOOR_DEPTH, DOOR_HEIGHT), yaw, _colour(scene, "door")))
        for a0, a1 in d.windows:
            z = (SILL_HEIGHT + WINDOW_TOP) / 2.0
            out.append(Box("window", (*_on_wall(scene, i, d.window_side, (a0 + a1) / 2.0, WINDOW_DEPTH), z),
                           (a1 - a0, WINDOW_DEPTH, WINDOW_TOP - SILL_HEIGHT), yaw,
                           _colour(scene, "window", WINDOW_ALPHA)))
    return out


def scene_boxes(scene: Scene) -> list[Box]:
    """Every box of the scene: walls, then floor, doors and windows (``KINDS`` order)."""
    return wall_boxes(scene) + floor_boxes(scene) + decor_boxes(scene)
