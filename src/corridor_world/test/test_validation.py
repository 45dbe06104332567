"""load_scene refuses every bad scene with a one-line ValueError naming the file and the
fault; every new element (props, exterior, sun, blinds, include_sdl) is checked on load."""
import copy
import math

import pytest
import yaml

from corridor_world.scene import load_scene

BASE = {
    "width": 2.4, "height": 3.0, "turn": "left",
    "corridors": [
        {"start": [0, 0], "direction": [1, 0], "length": 10.0, "window_side": "right",
         "doors": [3.0], "windows": [[1.0, 4.0]], "columns": [5.0]},
        {"start": [8.8, 0], "direction": [0, 1], "length": 6.0},
    ],
    "lights": [[2.5, 0.0, 2.85]],
}


def _write(tmp_path, data, text=None):
    path = tmp_path / "scene.yaml"
    path.write_text(text if text is not None else yaml.safe_dump(data))
    return str(path)


def _refused(tmp_path, data=None, match="", text=None) -> str:
    with pytest.raises(ValueError) as info:
        load_scene(_write(tmp_path, data, text))
    msg = str(info.value)
    assert "\n" not in msg and msg.startswith("scene file ") and "scene.yaml" in msg
    assert match in msg, msg
    return msg


def _with(**changes):
    data = copy.deepcopy(BASE)
    for path, value in changes.items():
        node = data
        *parents, leaf = path.split("__")
        for key in parents:
            node = node[int(key)] if key.isdigit() else node[key]
        if value is _DROP:
            del node[int(leaf) if leaf.isdigit() else leaf]
        else:
            node[int(leaf) if leaf.isdigit() else leaf] = value
    return data


_DROP = object()


def test_the_base_scene_loads(tmp_path):
    s = load_scene(_write(tmp_path, BASE))
    assert len(s.wall_segments()) == 6 and s.props == () and s.sun is None and not s.outdoor
    assert s.decor[0].blinds[0].angle_deg == 90.0 and s.decor[0].blinds[0].pitch_m == pytest.approx(0.1)


def test_missing_file_and_broken_yaml(tmp_path):
    with pytest.raises(ValueError, match="scene file not found"):
        load_scene(str(tmp_path / "nope.yaml"))
    msg = _refused(tmp_path, text="width: 2.4\nheight: : 3\n", match="not valid YAML")
    assert "line 2" in msg
    _refused(tmp_path, text="- just\n- a list\n", match="the scene must be a mapping")


@pytest.mark.parametrize("changes, match", [
    ({"width": _DROP}, "missing key 'width'"),
    ({"corridors__1__length": _DROP}, "corridors[1]: missing key 'length'"),
    ({"corridors__0__length": 0}, "corridors[0].length must be a finite number in (0, inf]"),
    ({"corridors__0__length": -70}, "corridors[0].length must be a finite number in (0, inf]"),
    ({"width": float("nan")}, "width must be a finite number"),
    ({"height": "high"}, "height must be a number"),
    ({"corridors": []}, "corridors must be a non-empty list"),
    ({"corridors__0__windws": [[1, 2]]}, "corridors[0]: unknown key 'windws'"),
    ({"prop": []}, "unknown key 'prop'"),
    ({"corridors__0__direction": [1, 1]}, "axis-aligned unit vector"),
    ({"corridors__1__start": [10, 0]}, "corridors[1] after a left turn must start at [8.8, 0.0]"),
    ({"turn": "up"}, "turn must be 'left', 'right' or null"),
    ({"materials": {"floor": [1.2, 0, 0]}}, "materials.floor[0] must be a finite number in [0, 1]"),
])
def test_malformed_fields(tmp_path, changes, match):
    _refused(tmp_path, _with(**changes), match)


def test_a_corridor_too_short_for_its_turn(tmp_path):
    data = _with(corridors__0__length=2.0, corridors__0__doors=[], corridors__0__windows=[],
                 corridors__0__columns=[], corridors__1__start=[0.8, 0.0], lights=[])
    _refused(tmp_path, data, "corridors[0].length 2 m is too short for its turn (at least 2.4 m")


def test_corridors_that_cross_are_refused(tmp_path):
    w = 2.4
    lengths = [10.0, 8.0, 10.0, 9.0]
    corridors, start, d = [], [0.0, 0.0], [1.0, 0.0]
    for length in lengths:
        corridors.append({"start": list(start), "direction": list(d), "length": length})
        start = [start[0] + (length - w / 2) * d[0], start[1] + (length - w / 2) * d[1]]
        d = [-d[1], d[0]]
    _refused(tmp_path, {"width": w, "height": 3.0, "turn": "left", "corridors": corridors},
             "corridors[3] crosses corridors[0]")


@pytest.mark.parametrize("changes, match", [
    ({"corridors__0__doors": [9.8]}, "the door at 9.8 m on the left side is not on a wall"),
    ({"corridors__0__doors": [0.2]}, "the door at 0.2 m on the left side is not on a wall (at -0.25 m)"),
    ({"corridors__0__windows": [[8.0, 11.0]]}, "the window end at 11 m on the right side is not on a wall"),
    ({"corridors__0__windows": [[4.0, 1.0]]}, "from < to"),
    ({"corridors__0__columns": [10.0]}, "the column at 10 m"),
    ({"height": 2.4}, "height 2.4 m is below the windows' top (2.6 m)"),
    ({"lights": [[2.5, 2.0, 2.85]]}, "lights[0] at [2.5, 2.0, 2.85] is not inside the corridors"),
    ({"lights": [[2.5, 0.0, 3.2]]}, "lights[0]"),
])
def test_every_decoration_stands_on_a_wall_or_in_the_corridor(tmp_path, changes, match):
    _refused(tmp_path, _with(**changes), match)


def _prop(**kw):
    return {"shape": "box", "centre": [5.0, 0.0], "size": [1.6, 0.4, 0.45], **kw}


def test_props_inside_the_free_space_at_any_yaw(tmp_path):
    props = [_prop(yaw_deg=35.0), _prop(centre=[5.0, -1.0], yaw_deg=0.0),
             {"shape": "cylinder", "centre": [8.8, 4.0], "radius": 0.3, "length": 1.0},
             {"shape": "cylinder", "centre": [3.0, 0.5], "radius": 0.05, "length": 1.5, "axis": "horizontal",
              "yaw_deg": -60, "z": 0.2, "colour": [0.9, 0.1, 0.1]}]
    s = load_scene(_write(tmp_path, _with(props=props)))
    assert [p.shape for p in s.props] == ["box", "box", "cylinder", "cylinder"]
    assert s.props[2].size == (0.6, 0.6, 1.0) and s.props[3].size == (1.5, 0.1, 0.1)
    assert s.props[3].colour == (0.9, 0.1, 0.1) and s.props[3].z == 0.2


@pytest.mark.parametrize("prop, match", [
    (_prop(centre=[5.0, -1.1]), "props[0] (box at [5.0, -1.1]) is not inside the corridors"),
    (_prop(yaw_deg=90.0, centre=[5.0, 0.5]), "is not inside the corridors"),
    (_prop(centre=[9.5, 1.5], yaw_deg=45.0), "is not inside the corridors"),
    (_prop(size=[1.0, 1.0, 3.5]), "reaches above the ceiling (3.5 > 3 m)"),
    (_prop(size=[1.0, 0.0, 1.0]), "props[0].size must be positive"),
    (_prop(shape="sphere"), "props[0].shape must be 'box' or 'cylinder'"),
    ({"shape": "cylinder", "centre": [5, 0], "radius": 0.2, "length": 1, "axis": "diagonal"}, "axis must be"),
    (_prop(colour=[1, 1]), "props[0].colour must be a list of 3 numbers"),
    (_prop(z=-0.1), "props[0].z must be a finite number in [0, inf]"),
])
def test_bad_props(tmp_path, prop, match):
    _refused(tmp_path, _with(props=[prop]), match)


def _building(**kw):
    return {"kind": "building", "centre": [5.0, -10.0], "size": [12.0, 6.0, 9.0], "yaw_deg": 25.0, **kw}


def test_exterior_and_sun_make_an_outdoor_scene(tmp_path):
    data = _with(exterior=[_building(), {"kind": "tree", "centre": [2.0, -4.0], "height": 5.0, "crown_radius": 1.5}],
                 sun={"azimuth_deg": -100.0, "elevation_deg": 30.0})
    s = load_scene(_write(tmp_path, data))
    assert s.outdoor and [e.kind for e in s.exterior] == ["building", "tree"]
    assert s.exterior[1].size == (3.0, 3.0, 5.0) and s.sun.intensity == 1.0
    d = s.sun.direction()
    assert d[2] == pytest.approx(0.5) and math.degrees(math.atan2(d[1], d[0])) == pytest.approx(-100.0)


@pytest.mark.parametrize("changes, match", [
    ({"exterior": [_building(centre=[5.0, -4.0])]}, "exterior[0] (building at [5.0, -4.0]) is inside the corridors"),
    ({"exterior": [_building(centre=[5.0, -4.3], yaw_deg=0.0)]}, "keep 0.2 m outside"),
    ({"exterior": [{"kind": "tree", "centre": [2.0, -1.5], "height": 5.0, "crown_radius": 0.5}]}, "exterior[0] (tree"),
    ({"exterior": [{"kind": "tree", "centre": [2.0, -9], "height": 2.0, "crown_radius": 1.5}]}, "crown_radius"),
    ({"exterior": [_building(kind="house")]}, "exterior[0].kind must be 'building' or 'tree'"),
    ({"sun": {"azimuth_deg": 0.0, "elevation_deg": 0.0}}, "sun.elevation_deg must be a finite number in (0, 89.9]"),
    ({"sun": {"azimuth_deg": 0.0, "elevation_deg": 95.0}}, "sun.elevation_deg"),
    ({"sun": {"azimuth_deg": 0.0}}, "sun: missing key 'elevation_deg'"),
    ({"sun": {"azimuth_deg": 0.0, "elevation_deg": 30.0, "intensity": 0}}, "sun.intensity"),
])
def test_bad_exterior_and_sun(tmp_path, changes, match):
    _refused(tmp_path, _with(**changes), match)


def test_blinds_per_scene_corridor_and_window(tmp_path):
    data = _with(blinds={"angle_deg": 45.0, "pitch_m": 0.12, "slat_width_m": 0.06})
    data["corridors"][0]["windows"] = [[1.0, 4.0], {"span": [5.0, 7.0], "blinds": None},
                                       {"span": [7.5, 9.5], "blinds": {"angle_deg": 30.0, "tilt_deg": 40.0}}]
    data["corridors"][1].update(window_side="right", windows=[[2.0, 4.0]], blinds={"angle_deg": 0.0})
    s = load_scene(_write(tmp_path, data))
    b0, b1, b2 = s.decor[0].blinds
    assert (b0.angle_deg, b0.pitch_m, b0.slat_width_m) == (45.0, 0.12, 0.06)
    assert b1 is None and (b2.angle_deg, b2.tilt_deg, b2.pitch_m) == (30.0, 40.0, 0.1)
    assert s.decor[1].blinds[0].angle_deg == 0.0 and s.decor[0].windows[1] == (5.0, 7.0)


@pytest.mark.parametrize("blinds, match", [
    ({"pitch_m": 0.0}, "blinds.pitch_m must be a finite number in [0.02, 1]"),
    ({"angle_deg": 200.0}, "blinds.angle_deg must be a finite number in [0, 180]"),
    ({"tilt_deg": 100.0}, "blinds.tilt_deg"),
    ({"slat_width_m": 0.0}, "blinds.slat_width_m must be a finite number in (0, 1]"),
    ({"angel_deg": 30.0}, "blinds: unknown key 'angel_deg'"),
])
def test_bad_blinds(tmp_path, blinds, match):
    _refused(tmp_path, _with(blinds=blinds), match)
    data = _with()
    data["corridors"][0]["windows"] = [{"span": [1.0, 4.0], "blinds": blinds}]
    _refused(tmp_path, data, "corridors[0].windows[0].")


def test_include_sdl_is_resolved_beside_the_scene_and_must_exist(tmp_path):
    _refused(tmp_path, _with(include_sdl="my_building.inc"),
             f"include_sdl file not found: {tmp_path / 'my_building.inc'}")
    (tmp_path / "my_building.inc").write_text("sphere { <5, 1, 0>, 0.2 texture { T_white } }\n")
    scene = load_scene(_write(tmp_path, _with(include_sdl="my_building.inc")))
    assert scene.include_sdl == tmp_path / "my_building.inc"


def test_corridor_decor_gives_every_window_the_seeds_blinds_by_default():
    from corridor_world.elements import Blinds
    from corridor_world.scene import CorridorDecor
    assert CorridorDecor("right", windows=((1.0, 2.0), (3.0, 4.0))).blinds == (Blinds(), Blinds())
    with pytest.raises(ValueError, match="1 blinds for 2 windows"):
        CorridorDecor("right", windows=((1.0, 2.0), (3.0, 4.0)), blinds=(None,))
