"""The dressing renders where the scene puts it: props at their yaw, the user's include,
the sun through open windows, slanted blinds; the SDL placement matrix is exact."""
import math
import re

import numpy as np
import pytest
import yaml

from corridor_world.scene import load_scene
from fisheye_camera.camera import FisheyeModel
from fisheye_camera.mount import R_world_cam, p_world_cam
from fisheye_render.pov import placement, pov
from fisheye_render.renderer import Renderer
from fisheye_render.sdl import scene_sdl

BASE = {
    "width": 2.4, "height": 3.0, "turn": None,
    "corridors": [{"start": [0, 0], "direction": [1, 0], "length": 10.0, "window_side": "right",
                   "windows": [[1.0, 4.0], [5.0, 9.0]]}],
    "lights": [[2.5, 0.0, 2.85], [7.5, 0.0, 2.85]],
    "materials": {"floor": [0.5, 0.5, 0.5]},
}
CAMERA = np.array([3.0, 0.0, 1.5])


def _scene(tmp_path, **extra):
    path = tmp_path / "scene.yaml"
    path.write_text(yaml.safe_dump({**BASE, **extra}))
    return load_scene(str(path))


def _render(scene, size=(160, 120)):
    model = FisheyeModel.default(*size)
    with Renderer(scene, model, timeout_s=60.0) as r:
        return r.render(np.eye(3), CAMERA), model


def _pixel(model, world_point):
    R = R_world_cam(np.eye(3))
    cam = R.T @ (np.asarray(world_point, float) - p_world_cam(np.eye(3), CAMERA))
    return np.round(model.project(cam[None])[0]).astype(int)


def test_placement_matrix_carries_local_axes_onto_the_world():
    ex, ey, ez = np.array([0.6, 0.8, 0.0]), np.array([-0.8, 0.6, 0.0]), np.array([0.0, 0.0, 1.0])
    origin = np.array([1.0, 2.0, 0.5])
    rows = np.array([float(v) for v in re.findall(r"-?\d+\.\d+", placement(ex, ey, ez, origin))]).reshape(4, 3)
    local = np.array([0.3, -1.2, 2.0])
    p = np.array([float(v) for v in re.findall(r"-?\d+\.\d+", pov(local))])
    world_pov = p @ rows[:3] + rows[3]  # POV-Ray: P' = P M (row vectors)
    expected = local[0] * ex + local[1] * ey + local[2] * ez + origin
    np.testing.assert_allclose(world_pov, [expected[0], expected[2], expected[1]], atol=1e-6)


def test_a_yawed_prop_renders_where_it_stands(tmp_path):
    prop = {"shape": "box", "centre": [3.6, 0.4], "size": [0.8, 0.3, 0.5], "yaw_deg": 40.0, "colour": [0.0, 0.0, 1.0]}
    image, model = _render(_scene(tmp_path, props=[prop]))
    c, s = math.cos(math.radians(40)), math.sin(math.radians(40))
    on_top = [3.6, 0.4, 0.5]
    beside = [3.6 - 0.3 * s * 2, 0.4 + 0.3 * c * 2, 0.0]  # 0.3 m off the box's long side, on the floor
    u, v = _pixel(model, on_top)
    top = image[v - 1:v + 2, u - 1:u + 2].reshape(-1, 3).mean(axis=0)
    assert top[2] > 60 and top[2] > 2 * top[0] and top[2] > 2 * top[1], f"top of the blue box {top}"
    u, v = _pixel(model, beside)
    floor = image[v - 1:v + 2, u - 1:u + 2].reshape(-1, 3).mean(axis=0)
    assert abs(floor[0] - floor[2]) < 15, f"grey floor beside the box {floor}"


def test_include_sdl_adds_the_users_objects(tmp_path):
    (tmp_path / "mine.inc").write_text(f"sphere {{ {pov([3.0, 0.0, 0.3])}, 0.3 texture {{ pigment {{ rgb <1, 0, 0> }} "
                                       "finish { F_matte } } }\n")
    image, model = _render(_scene(tmp_path, include_sdl="mine.inc"))
    r, g, b = image[model.height // 2 - 1:model.height // 2 + 2, model.width // 2 - 1:model.width // 2 + 2] \
        .reshape(-1, 3).mean(axis=0)
    assert r > 80 and r > 3 * g and r > 3 * b, f"the red sphere below the camera {(r, g, b)}"


def test_the_sun_shines_through_open_windows_and_blinds(tmp_path):
    sun = {"azimuth_deg": -90.0, "elevation_deg": 40.0, "intensity": 1.5}
    blinds = {"angle_deg": 45.0, "pitch_m": 0.2, "slat_width_m": 0.1}
    plain, model = _render(_scene(tmp_path), (320, 240))
    lit, _ = _render(_scene(tmp_path, sun=sun, blinds=None), (320, 240))
    striped, _ = _render(_scene(tmp_path, sun=sun, blinds=blinds), (320, 240))
    # the sun through the window [1, 4] at 40 deg lands on the floor 1.0-3.1 m inside the wall: y in [-0.2, 1.2]
    pts = [_pixel(model, [x, y, 0.0]) for x in np.linspace(1.5, 3.5, 9) for y in np.linspace(0.1, 0.9, 5)]
    grey = lambda img: np.array([img[v, u].astype(float).mean() for u, v in pts])  # noqa: E731
    sunlit = grey(lit) > grey(plain) + 30  # a few points fall in the shadow of a mullion or the transom
    assert sunlit.mean() > 0.6
    ratio = (grey(striped) - grey(plain))[sunlit] / (grey(lit) - grey(plain))[sunlit]
    assert (ratio < 0.2).mean() > 0.25 and (ratio > 0.8).mean() > 0.25, f"stripes of sun and slat shadow {ratio}"


def test_slanted_blinds_cross_the_window_at_their_angle(tmp_path):
    sdl_vertical = scene_sdl(_scene(tmp_path))
    sdl_slanted = scene_sdl(_scene(tmp_path, blinds={"angle_deg": 30.0, "pitch_m": 0.1, "slat_width_m": 0.07}))
    assert sdl_vertical.count("intersection") == 0 and sdl_slanted.count("intersection") == 2
    # window [1, 4]: 3.0 m x 1.7 m; slats every 0.1 m across 30 deg cover its projected half-reach
    reach = 1.5 * math.sin(math.radians(30)) + 0.85 * math.cos(math.radians(30))
    first = sdl_slanted[sdl_slanted.index("intersection"):]
    first = first[:first.index("matrix")]
    assert first.count("box {") == 2 * int(reach // 0.1) + 1


@pytest.mark.parametrize("outdoor", [False, True])
def test_windows_are_panes_indoors_and_openings_outdoors(tmp_path, outdoor):
    extra = {"sun": {"azimuth_deg": 90.0, "elevation_deg": 30.0}} if outdoor else {}
    sdl = scene_sdl(_scene(tmp_path, blinds=None, **extra))
    assert sdl.count("T_window }") == (0 if outdoor else 2)
    assert sdl.count("difference") == (1 if outdoor else 0) and ("sky_sphere" in sdl) == outdoor
