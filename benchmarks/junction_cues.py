"""How often each cue that tells a wall's floor junction from a marking fires, per kind of line.

eval_corridor's scripted track is run through the vision core; in every accepted frame each long
floor line along the corridor near the camera (junctions.side_lines) is classed by the scene's
truth: the wall's junction (within 6 cm), a line inside the corridor (a marking, a rug's edge, a
furniture's foot) or one beyond the wall (a skirting's or a dado's top edge placed on the floor).
For each class, the share of its frame-lines on which a cue fires:

- `continued`: floor joints seen inside the line continue beyond it on their great circles
  (junctions.verdict's marking cue, the one the corridor pose uses, told over frames);
- `texture beyond`: edge pixels off the along and vertical lines beyond the line, at least
  MIN_TEXTURE and a fifth of those inside it (the cue it replaced: a wall with sun stripes,
  blinds' shadows or furniture's edges on it fires it too);
- `floor inside`: floor texture inside the line (junctions.verdict's 'junction').

    source scripts/env.sh
    python benchmarks/junction_cues.py --scenes benchmarks/scenes/furnished_*.yaml two_corridors
"""
from __future__ import annotations

import math
import sys
from collections import defaultdict
from pathlib import Path

import cv2
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import eval_corridor as ec  # noqa: E402

from corridor_world.scene import load_scene  # noqa: E402
from fisheye_camera.mount import R_BASE_CAM, p_world_cam  # noqa: E402
from fisheye_render.camera_sim import SimulatedCamera  # noqa: E402
from vp_attitude import corridor, junctions  # noqa: E402
from vp_attitude.estimator import estimate_attitude, frame_rng  # noqa: E402
from vp_attitude.params import VpParams  # noqa: E402
from vp_attitude.uncertainty import isotropic  # noqa: E402

CUES = ("continued", "texture beyond", "floor inside")
CLASSES = ("wall", "inside", "beyond")
WALL_M = 0.06


def line_cues(line: junctions.Candidate, texture: junctions.FloorTexture, n_C: np.ndarray, pixel: float) -> dict:
    """Whether each cue fires on one line."""
    v = junctions.verdict(line, texture, n_C, junctions.MIN_TEXTURE, pixel, -math.inf)
    side, a = (1.0 if line.position > 0.0 else -1.0), abs(line.position)
    inner = junctions.band_count(texture, side, a - junctions.BAND_M[1], a - junctions.BAND_M[0])
    outer = junctions.band_count(texture, side, a + junctions.BAND_M[0], a + junctions.BAND_M[1])
    return {"continued": v.kind == "marking",
            "texture beyond": outer >= junctions.MIN_TEXTURE and outer >= 0.2 * inner,
            "floor inside": inner >= junctions.MIN_TEXTURE}


def scene_cues(name: str, camera: SimulatedCamera, vp: VpParams, cp: corridor.CorridorParams,
               cache: Path) -> dict:
    """{class: {cue: fired count, 'n': lines}} over the scene's track."""
    scene = load_scene(name)
    poses = ec.track(scene, 1.0, np.random.default_rng([0, 7]))
    counts: dict = defaultdict(lambda: defaultdict(int))
    for k, ((R_wb, p_wb, i), image) in enumerate(zip(poses, ec.rendered(scene, name, poses, camera, cache))):
        R_cw = (R_wb @ R_BASE_CAM).T
        gray = cv2.cvtColor(image, cv2.COLOR_BGR2GRAY) if image.ndim == 3 else image
        r = estimate_attitude(gray, camera.model, R_cw, vp, frame_rng(vp.seed, k * 1_000_000_000), isotropic(0.5))
        if not r.accepted:
            continue
        R_C_cam, axis, sign = corridor.corridor_frame(r.R_cam_world)
        if not np.allclose(np.eye(2)[axis] * sign, scene.corridors[i].direction):
            continue
        lateral, _, h = ec.truth(scene, i, p_world_cam(R_wb, p_wb))
        n_C, rays_C = r.plane_normals @ R_C_cam.T, camera.model.lift(r.edge_pixels) @ R_C_cam.T
        cands = junctions.candidates(n_C, junctions.rays_by_plane(rays_C, r.edge_plane),
                                     np.flatnonzero(r.plane_labels == axis), 0, True, h, cp)
        texture = junctions.floor_texture(rays_C, r.edge_plane, r.plane_labels, axis, h,
                                          math.sin(math.radians(cp.min_depression_deg)))
        for side in (1.0, -1.0):
            wall = side * 0.5 * scene.width - lateral
            for line in junctions.side_lines(cands, side, cp):
                d = side * (line.position - wall)
                kind = "wall" if abs(d) < WALL_M else ("inside" if d < 0.0 else "beyond")
                counts[kind]["n"] += 1
                for cue, fired in line_cues(line, texture, n_C, math.radians(r.pixel_deg)).items():
                    counts[kind][cue] += fired
    return counts


def main() -> None:
    args = ec.frames_parser(__doc__).parse_args()
    camera = ec.simulated_camera(args.resolution)
    vp, cp = VpParams.load(), corridor.CorridorParams(**ec.corridor_defaults())
    print("share of frame-lines on which the cue fires, % (lines) ·", ", ".join(f"{c}: {k}" for k, c in
                                                                           zip("CTF", CUES)))
    print(f"{'scene':28s} " + " ".join(f"{c:>22s}" for c in CLASSES))
    total: dict = defaultdict(lambda: defaultdict(int))
    for name in args.scenes:
        counts = scene_cues(name, camera, vp, cp, args.cache)
        cells = []
        for kind in CLASSES:
            c = counts[kind]
            for key, value in c.items():
                total[kind][key] += value
            cells.append(_cell(c))
        print(f"{load_scene(name).name[:28]:28s} " + " ".join(f"{cell:>22s}" for cell in cells))
    print(f"{'all':28s} " + " ".join(f"{_cell(total[kind]):>22s}" for kind in CLASSES))


def _cell(c: dict) -> str:
    """'C 12 T 30 F 90 (n)' for one class."""
    n = c.get("n", 0)
    if not n:
        return "-"
    return " ".join(f"{k} {100 * c[cue] / n:3.0f}" for k, cue in zip("CTF", CUES)) + f" ({n})"


if __name__ == "__main__":
    main()
