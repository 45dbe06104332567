"""POV-Ray 3.7 SDL generated from a Scene (the seed's corridor look, §5.3).

World ENU (x, y, z) maps to POV-Ray's left-handed y-up <x, z, y> (``pov``). The
geometry is written once per scene (``scene_sdl``); the camera and the lights near
it are written per frame (``camera_sdl``), so POV-Ray can parse the geometry of the
next frame before its pose is known.
"""
from __future__ import annotations

import math

import numpy as np

from corridor_world.elements import WALL_THICKNESS
from corridor_world.scene import Scene
from fisheye_camera.camera import FisheyeModel
from fisheye_camera.mount import R_world_cam, p_world_cam

from . import dressing, openings
from .pov import Frame, box, pov

FLOOR_TILE = 0.5
LIGHT_RADIUS = 14.0
"""Lights further than this from the camera are left out of a frame (they barely reach it)."""
__all__ = ["camera_sdl", "lights_sdl", "pov", "scene_sdl"]


def _wall_owner(scene: Scene, seg: np.ndarray) -> tuple[int, str] | None:
    """(corridor, side) whose side line holds the wall segment, or None for an end wall."""
    half = scene.width / 2.0
    bounds = scene.corridor_bounds()
    for i, c in enumerate(scene.corridors):
        d = seg - c.start
        a, b = d @ c.direction, d @ c.perp
        if abs(b[0] - b[1]) < 1e-9 and abs(abs(b[0]) - half) < 1e-9:
            if min(a) >= bounds[i, 0] - 1e-9 and max(a) <= bounds[i, 1] + 1e-9:
                return i, ("left" if b[0] > 0 else "right")
    return None


def _inward_normal(scene: Scene, seg: np.ndarray) -> np.ndarray:
    p, q = seg
    t = (q - p) / np.linalg.norm(q - p)
    n = np.array([-t[1], t[0]])
    mid = (p + q) / 2.0
    return n if scene.inside(mid + 1e-3 * n) else -n


def _walls(scene: Scene) -> str:
    """Wall slabs: painted panels, window-side white, end walls; skirting and dado rail."""
    out = []
    h = scene.height
    for seg in scene.wall_segments():
        n = _inward_normal(scene, seg)
        owner = _wall_owner(scene, seg)
        if owner is None:
            p, q = seg
            u = (q - p) / np.linalg.norm(q - p)
            fr = Frame(p, u, n)
            length = float(np.linalg.norm(q - p))
            out.append(fr.box(-WALL_THICKNESS, length + WALL_THICKNESS, -WALL_THICKNESS, 0.0, -0.1, h + 0.1,
                              "T_end_wall"))
            out.append(fr.box(0.0, length, 0.0, 0.015, 0.0, 0.10, "T_skirting"))
            continue
        i, side = owner
        c = scene.corridors[i]
        fr = Frame(c.start + scene.side_offset(i, side) * (scene.width / 2.0), c.direction, n)
        a = sorted(float((pt - c.start) @ c.direction) for pt in seg)
        painted = side != scene.decor[i].window_side
        if painted:
            cuts = [a[0]] + [k * scene.panel_length for k in range(math.floor(a[0] / scene.panel_length) + 1,
                                                                      math.ceil(a[1] / scene.panel_length))] + [a[1]]
            for k, (s0, s1) in enumerate(zip(cuts[:-1], cuts[1:])):
                colour = scene.wall_colours[math.floor((s0 + 1e-6) / scene.panel_length) % len(scene.wall_colours)]
                e0 = s0 - (WALL_THICKNESS if k == 0 else 0.0)
                e1 = s1 + (WALL_THICKNESS if k == len(cuts) - 2 else 0.0)
                out.append(fr.box(e0, e1, -WALL_THICKNESS, 0.0, -0.1, h + 0.1, f"T_{colour}"))
            out.append(fr.box(a[0], a[1], 0.0, 0.02, 0.95, 1.0, "T_door_frame"))
        else:
            slab = fr.box(a[0] - WALL_THICKNESS, a[1] + WALL_THICKNESS, -WALL_THICKNESS, 0.0, -0.1, h + 0.1, "T_white")
            holes = openings.window_holes(scene, i, fr, a[0], a[1]) if scene.outdoor else []
            out.append(f"difference {{\n{slab}{''.join(holes)}}}\n" if holes else slab)
        out.append(fr.box(a[0], a[1], 0.0, 0.015, 0.0, 0.10, "T_skirting"))
    return "".join(out)


def _floor_and_ceiling(scene: Scene) -> str:
    """Floor and ceiling slabs: one over the bounding box of the walls; an outdoor scene
    gets one per corridor instead, so that the open air outside is not roofed."""
    h = scene.height
    if scene.outdoor:
        rects = [(r.min(axis=0) - WALL_THICKNESS, r.max(axis=0) + WALL_THICKNESS) for r in scene.corridor_rectangles()]
    else:
        seg = scene.wall_segments().reshape(-1, 2)
        rects = [(seg.min(axis=0) - 1.0, seg.max(axis=0) + 1.0)]
    out = []
    for lo, hi in rects:
        out.append(box([lo[0], lo[1], -0.2], [hi[0], hi[1], 0.0], "T_floor"))
        out.append(box([lo[0], lo[1], h], [hi[0], hi[1], h + 0.2], "T_ceiling"))
    return "".join(out)


def _light_fixtures(scene: Scene) -> str:
    out = []
    h = scene.height
    for x, y, _ in scene.lights:
        out.append(box([x - 0.6, y - 0.15, h - 0.04], [x + 0.6, y + 0.15, h + 0.01], "T_fixture"))
    return "".join(out)


def _textures(scene: Scene) -> str:
    m = scene.materials

    def rgb(name: str, default=(0.8, 0.8, 0.8)) -> str:
        r, g, b = m.get(name, default)
        return f"rgb <{r:.4f}, {g:.4f}, {b:.4f}>"

    lines = [
        "#declare F_matte = finish { ambient 0.22 diffuse 0.75 }\n",
        "#declare F_glossy = finish { ambient 0.22 diffuse 0.7 specular 0.3 roughness 0.02 }\n",
    ]
    for name in sorted(set(scene.wall_colours) | {"white", "end_wall", "ceiling", "column", "door_frame", "skirting",
                                                 "grille", "blind"}):
        lines.append(f"#declare T_{name} = texture {{ pigment {{ {rgb(name)} }} finish {{ F_matte }} }}\n")
    lines += [
        f"#declare T_door = texture {{ pigment {{ {rgb('door')} }} finish {{ F_glossy }} }}\n",
        f"#declare T_knob = texture {{ pigment {{ {rgb('knob')} }} finish {{ ambient 0.2 diffuse 0.5 "
        "specular 0.8 roughness 0.01 metallic } }\n",
        f"#declare T_window = texture {{ pigment {{ {rgb('window')} }} "
        "finish { ambient 0 diffuse 0 emission 1 } }\n",
        "#declare T_fixture = texture { pigment { rgb 1 } finish { ambient 0 diffuse 0 emission 1 } }\n",
        "#declare T_floor = texture { pigment { checker "
        f"{rgb('floor')}, {rgb('floor')} * 0.8 translate <0.01, 0.01, 0.01> scale {FLOOR_TILE} }} "
        "finish { ambient 0.22 diffuse 0.7 specular 0.15 roughness 0.05 } }\n",
    ]
    return "".join(lines)


def scene_sdl(scene: Scene) -> str:
    """The static part of a frame: settings, textures, geometry, the light table."""
    lights = ", ".join(pov(p) for p in scene.lights) if scene.lights else ""
    parts = [
        "#version 3.7;\n",
        "global_settings { assumed_gamma 1.0 max_trace_level 5 }\n",
        "background { rgb 0 }\n",
        _textures(scene),
        _floor_and_ceiling(scene),
        _walls(scene),
        openings.doors(scene),
        openings.windows(scene),
        openings.columns(scene),
        _light_fixtures(scene),
        dressing.props(scene),
        dressing.outside(scene),
        dressing.include(scene),
        f"#declare N_lights = {len(scene.lights)};\n",
    ]
    if scene.lights:
        parts.append(f"#declare Lights = array[{len(scene.lights)}] {{ {lights} }}\n")
    return "".join(parts)


def lights_sdl() -> str:
    """Point lights (with shadows) within LIGHT_RADIUS of CamLoc; declared after the camera."""
    return (
        "#declare I_light = 0;\n"
        "#while (I_light < N_lights)\n"
        f"  #if (vlength(Lights[I_light] - CamLoc) < {LIGHT_RADIUS})\n"
        "    light_source { Lights[I_light] - <0, 0.08, 0> colour rgb 0.5 fade_distance 2.5 fade_power 2 }\n"
        "  #end\n"
        "  #declare I_light = I_light + 1;\n"
        "#end\n"
    )


def camera_sdl(model: FisheyeModel, R_world_base: np.ndarray, p_world_base: np.ndarray) -> str:
    """The fisheye camera at the base_link pose: right = x_cam * W/H (exactly equidistant),
    up = -y_cam, direction = z_cam; POV-Ray's unit radius is H/2, so angle = H / f."""
    R = R_world_cam(R_world_base)
    loc = p_world_cam(R_world_base, p_world_base)
    fov_deg = math.degrees(model.height / model.f)
    aspect = model.width / model.height
    return (
        f"#declare CamLoc = {pov(loc)};\n"
        f"camera {{ fisheye angle {fov_deg:.9f} location CamLoc right {pov(R[:, 0] * aspect)} "
        f"up {pov(-R[:, 1])} direction {pov(R[:, 2])} }}\n"
    )
