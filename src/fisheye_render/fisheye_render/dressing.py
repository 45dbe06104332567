"""The scene's dressing in SDL: props in the corridors, and for an ``outdoor`` scene the
sky, the ground, buildings and trees outside the windows and the sun; then the user's
own include. These are the distractors of a real building: line families that are not
the corridor's (vanishing points, §4)."""
from __future__ import annotations

import math

import numpy as np

from corridor_world.elements import ExteriorObject, Prop
from corridor_world.scene import Scene

from .pov import pov, rgb, yawed

INCLUDE_DIR = "include"
"""The renderer copies ``include_sdl`` into this folder of its private directory
(POV-Ray's default I/O restrictions only read below the working directory and /tmp)."""
SUN_DISTANCE = 1.0e4
FACADE_BAY, FACADE_STOREY = 2.5, 3.0
"""A building's window grid: one window per bay and storey."""


def _texture(colour) -> str:
    return f"texture {{ pigment {{ {rgb(colour)} }} finish {{ F_matte }} }}"


def _prop(p: Prop) -> str:
    length, width, height = p.size
    place = yawed(math.radians(p.yaw_deg), [p.centre[0], p.centre[1], p.z])
    if p.shape == "box":
        shape = f"box {{ {pov([-length / 2, -width / 2, 0.0])}, {pov([length / 2, width / 2, height])}"
    elif p.axis == "vertical":
        shape = f"cylinder {{ {pov([0.0, 0.0, 0.0])}, {pov([0.0, 0.0, height])}, {width / 2:.6f}"
    else:
        r = width / 2
        shape = f"cylinder {{ {pov([-length / 2, 0.0, r])}, {pov([length / 2, 0.0, r])}, {r:.6f}"
    return f"{shape} {_texture(p.colour)} {place} }}\n"


def props(scene: Scene) -> str:
    """Boxes and cylinders standing in the corridors, at their yaw."""
    return "".join(_prop(p) for p in scene.props)


def _facade(colour) -> str:
    """Wall colour with dark windows, FACADE_BAY x FACADE_STOREY, in the building's frame."""
    win = (f"select(mod(abs(x + z) + 1000, {FACADE_BAY}) - 1.3, 0, "
           f"select(mod(y, {FACADE_STOREY}) - 1.0, 0, select(mod(y, {FACADE_STOREY}) - 2.4, 1, 0)))")
    dark = tuple(0.25 * c for c in colour)
    return (f"texture {{ pigment {{ function {{ {win} }} colour_map {{ [0 {rgb(colour)}] [1 {rgb(dark)}] }} }} "
            "finish { F_matte } }")


def _exterior(e: ExteriorObject) -> str:
    length, width, height = e.size
    x, y = e.centre
    if e.kind == "building":
        place = yawed(math.radians(e.yaw_deg), [x, y, 0.0])
        return (f"box {{ {pov([-length / 2, -width / 2, -0.1])}, {pov([length / 2, width / 2, height])} "
                f"{_facade(e.colour)} {place} }}\n")
    r = length / 2
    trunk = f"cylinder {{ {pov([x, y, -0.1])}, {pov([x, y, height - r])}, {0.08 * r + 0.05:.6f} " \
            f"{_texture((0.35, 0.25, 0.15))} }}\n"
    return trunk + f"sphere {{ {pov([x, y, height - r])}, {r:.6f} {_texture(e.colour)} }}\n"


def outside(scene: Scene) -> str:
    """Sky, ground, exterior objects and the sun of an outdoor scene; empty otherwise."""
    if not scene.outdoor:
        return ""
    m = scene.materials
    sky, horizon = m.get("sky", (0.45, 0.62, 0.9)), m.get("horizon", (0.85, 0.88, 0.92))
    parts = [
        f"sky_sphere {{ pigment {{ gradient y colour_map {{ [0 {rgb(horizon)}] [0.5 {rgb(sky)}] }} }} }}\n",
        f"plane {{ y, -0.01 {_texture(m.get('ground', (0.4, 0.45, 0.3)))} }}\n",
        *(_exterior(e) for e in scene.exterior),
    ]
    if scene.sun is not None:
        seg = scene.wall_segments().reshape(-1, 2)
        centre = np.array([*(seg.min(axis=0) + seg.max(axis=0)) / 2.0, 0.0])
        src = centre + SUN_DISTANCE * scene.sun.direction()
        parts.append(f"light_source {{ {pov(src)} colour rgb {scene.sun.intensity:.4f} parallel "
                     f"point_at {pov(centre)} }}\n")
    return "".join(parts)


def include(scene: Scene) -> str:
    """The user's own SDL (``include_sdl``), after the scene's textures and geometry."""
    if scene.include_sdl is None:
        return ""
    return f'#include "{INCLUDE_DIR}/{scene.include_sdl.name}"\n'
