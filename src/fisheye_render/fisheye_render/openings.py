"""What stands on the walls in SDL: doors, windows with their blinds, columns (the
seed's corridor, §5.3). Windows are bright panes, or openings onto the outside when
the scene is ``outdoor``; blinds are vertical slats (the seed's) or slats at any angle
and tilt."""
from __future__ import annotations

import math

import numpy as np

from corridor_world.elements import (
    COLUMN_DEPTH,
    COLUMN_WIDTH,
    DOOR_HEIGHT,
    DOOR_WIDTH,
    SILL_HEIGHT,
    WALL_THICKNESS,
    WINDOW_TOP,
    Blinds,
)
from corridor_world.scene import Scene

from .pov import Frame, box, placement, pov

FRAME_WIDTH, FRAME_DEPTH = 0.08, 0.04
SLAT_DEPTH = (0.135, 0.14)
"""Depth range (into the corridor) of the plane of the slats."""
SLAT_BOTTOM = SILL_HEIGHT + 0.05


def side_frame(scene: Scene, i: int, side: str) -> Frame:
    """The Frame on corridor i's ``side`` wall, along its direction, normal inward."""
    c = scene.corridors[i]
    off = scene.side_offset(i, side)
    return Frame(c.start + off * (scene.width / 2.0), c.direction, -off)


def doors(scene: Scene) -> str:
    """Door leaf, frame, panel and knob on the painted side."""
    out = []
    for i, d in enumerate(scene.decor):
        side = "left" if d.window_side == "right" else "right"
        fr = side_frame(scene, i, side)
        for a in d.doors:
            a0, a1 = a - DOOR_WIDTH / 2.0, a + DOOR_WIDTH / 2.0
            out.append(fr.box(a0, a1, -0.01, 0.025, 0.0, DOOR_HEIGHT, "T_door"))
            out.append(fr.box(a0 - FRAME_WIDTH, a0, -0.01, FRAME_DEPTH, 0.0, DOOR_HEIGHT + FRAME_WIDTH, "T_door_frame"))
            out.append(fr.box(a1, a1 + FRAME_WIDTH, -0.01, FRAME_DEPTH, 0.0, DOOR_HEIGHT + FRAME_WIDTH, "T_door_frame"))
            out.append(fr.box(a0, a1, -0.01, FRAME_DEPTH, DOOR_HEIGHT, DOOR_HEIGHT + FRAME_WIDTH, "T_door_frame"))
            out.append(fr.box(a0 + 0.06, a1 - 0.06, 0.025, 0.035, DOOR_HEIGHT - 0.7, DOOR_HEIGHT - 0.08,
                              "T_door_frame"))
            knob = fr.point(a1 - 0.09, 0.075, 1.0)
            out.append(f"sphere {{ {pov(knob)}, 0.035 texture {{ T_knob }} }}\n")
            out.append(box(fr.point(a1 - 0.09, 0.025, 0.99), fr.point(a1 - 0.08, 0.05, 1.01), "T_knob"))
    return "".join(out)


def windows(scene: Scene) -> str:
    """Large windows: pane (or opening), mullions, transom, a head rail holding the blinds."""
    out = []
    for i, d in enumerate(scene.decor):
        fr = side_frame(scene, i, d.window_side)
        for (a0, a1), blinds in zip(d.windows, d.blinds):
            if not scene.outdoor:
                out.append(fr.box(a0, a1, -0.005, 0.0, SILL_HEIGHT, WINDOW_TOP, "T_window"))
            out.append(fr.box(a0 - 0.05, a1 + 0.05, 0.0, 0.10, SILL_HEIGHT - 0.04, SILL_HEIGHT, "T_grille"))
            n_mullions = max(1, round((a1 - a0) / 1.0))
            for k in range(n_mullions + 1):
                m = a0 + k * (a1 - a0) / n_mullions
                out.append(fr.box(m - 0.03, m + 0.03, 0.0, 0.04, SILL_HEIGHT, WINDOW_TOP, "T_grille"))
            out.append(fr.box(a0, a1, 0.0, 0.04, 2.15, 2.2, "T_grille"))
            if blinds is None:
                continue
            out.append(fr.box(a0 - 0.05, a1 + 0.05, 0.10, 0.18, WINDOW_TOP, WINDOW_TOP + 0.06, "T_grille"))
            if blinds.angle_deg == 90.0 and blinds.tilt_deg == 0.0:
                out.append(_vertical_slats(fr, a0, a1, blinds))
            else:
                out.append(_slats(fr, a0, a1, blinds))
    return "".join(out)


def window_holes(scene: Scene, i: int, fr: Frame, a_lo: float, a_hi: float) -> list[str]:
    """Boxes to cut out of corridor i's window-side wall slab between ``a_lo`` and ``a_hi``."""
    return [fr.box(a0, a1, -WALL_THICKNESS - 0.01, 0.01, SILL_HEIGHT, WINDOW_TOP, "T_white")
            for a0, a1 in scene.decor[i].windows if a_lo - 1e-9 <= a0 and a1 <= a_hi + 1e-9]


def _vertical_slats(fr: Frame, a0: float, a1: float, b: Blinds) -> str:
    """The seed's blinds: vertical slats, each with its bottom clip, centred in the window."""
    n_slats = int((a1 - a0) // b.pitch_m)
    start = a0 + ((a1 - a0) - n_slats * b.pitch_m) / 2.0
    d0, d1 = SLAT_DEPTH
    slats = []
    for k in range(n_slats):
        s = start + k * b.pitch_m + (b.pitch_m - b.slat_width_m) / 2.0
        slats.append(fr.box(s, s + b.slat_width_m, d0, d1, SLAT_BOTTOM, WINDOW_TOP, "T_blind"))
        slats.append(fr.box(s + 0.03, s + b.slat_width_m - 0.03, d0 - 0.005, d1 + 0.005, SILL_HEIGHT + 0.02,
                            SLAT_BOTTOM, "T_grille"))
    return "union {\n" + "".join(slats) + "}\n"


def _slats(fr: Frame, a0: float, a1: float, b: Blinds) -> str:
    """Slats whose long axis makes ``angle_deg`` with the horizontal in the window plane,
    turned ``tilt_deg`` about it, clipped to the window."""
    alpha = math.radians(b.angle_deg)
    u3, n3 = np.array([*fr.u, 0.0]), np.array([*fr.n, 0.0])
    z3 = np.array([0.0, 0.0, 1.0])
    along = math.cos(alpha) * u3 + math.sin(alpha) * z3
    across = -math.sin(alpha) * u3 + math.cos(alpha) * z3
    width, height = a1 - a0, WINDOW_TOP - SLAT_BOTTOM
    half_long = math.hypot(width, height) / 2.0
    reach = abs(width / 2.0 * math.sin(alpha)) + abs(height / 2.0 * math.cos(alpha))
    n = int(reach // b.pitch_m)
    t = SLAT_DEPTH[1] - SLAT_DEPTH[0]
    slats = "".join(
        f"box {{ {pov([-half_long, -b.slat_width_m / 2, -t / 2])}, {pov([half_long, b.slat_width_m / 2, t / 2])} "
        f"rotate {pov([-b.tilt_deg, 0.0, 0.0])} translate {pov([0.0, k * b.pitch_m, 0.0])} }}\n"
        for k in range(-n, n + 1)
    )
    centre = fr.point((a0 + a1) / 2.0, sum(SLAT_DEPTH) / 2.0, SLAT_BOTTOM + height / 2.0)
    clip = box(fr.point(a0, 0.09, SLAT_BOTTOM), fr.point(a1, 0.19, WINDOW_TOP), "T_blind")
    return (f"intersection {{\n union {{\n{slats} {placement(along, across, n3, centre)} }}\n"
            f" {clip} texture {{ T_blind }} }}\n")


def columns(scene: Scene) -> str:
    """Pilasters on the window side, floor to ceiling."""
    out = []
    for i, d in enumerate(scene.decor):
        fr = side_frame(scene, i, d.window_side)
        for a in d.columns:
            w = COLUMN_WIDTH / 2.0
            out.append(fr.box(a - w, a + w, -0.01, COLUMN_DEPTH, 0.0, scene.height + 0.05, "T_column"))
    return "".join(out)
