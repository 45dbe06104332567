"""A campaign spec's grid: the cross product of scenes, axes and seeds, and what is refused."""
from pathlib import Path

import pytest

from corridor_bringup.campaign_spec import (
    DEFAULT_TIMEOUT_S,
    load_spec,
    parse_seeds,
    parse_spec,
)

EXAMPLE_SPEC = {"scenes": ["test_turn", "two_corridors"], "seeds": [0, 1, 2], "resolution": "320x240",
              "params": {"vp_attitude_node:vp_threshold": [0.05, 0.1]}}


def test_the_grid_crosses_scenes_axes_and_seeds():
    spec = parse_spec(EXAMPLE_SPEC, "example", Path("."))
    flights = spec.flights()
    assert spec.name == "example" and spec.timeout_s == DEFAULT_TIMEOUT_S
    assert len(flights) == 2 * 2 * 3
    assert len({f.name for f in flights}) == 12
    assert [f.cell for f in flights[:6:3]] == ["test_turn_vp_threshold=0.05", "test_turn_vp_threshold=0.1"]
    first = flights[0]
    assert first.name == "test_turn_vp_threshold=0.05_seed0"
    assert first.mission_args() == ["--scene", "test_turn", "--seed", "0", "--resolution", "320x240",
                                    "--param", "vp_attitude_node:vp_threshold:=0.05"]
    assert first.grid() == {"cell": "test_turn_vp_threshold=0.05", "grid.scene": "test_turn", "grid.seed": 0,
                            "grid.resolution": "320x240", "grid.vp_attitude_node:vp_threshold": "0.05"}
    assert flights[-1].name == "two_corridors_vp_threshold=0.1_seed2"


def test_option_lists_and_param_lists_are_axes():
    spec = parse_spec({"scenes": "test_turn", "seeds": {"from": 3, "to": 4}, "duration": [5, 10],
                       "vision_period": 0.5, "params": {"planner_node:step_m": 0.5,
                                                        "render_node:quality": [9, 5]}},
                      "x", Path("."))
    flights = spec.flights()
    assert len(flights) == 2 * 2 * 2
    assert flights[0].cell == "test_turn_duration=5_quality=9"
    assert {f.seed for f in flights} == {3, 4}
    assert "--vision-period" in flights[0].mission_args() and "0.5" in flights[0].mission_args()


def test_a_scene_path_is_relative_to_the_spec_file(tmp_path):
    (tmp_path / "mine.yaml").write_text("name: mine\nwidth: 2.0\nheight: 3.0\ncorridors:\n"
                                        "- {start: [0.0, 0.0], direction: [1, 0], length: 10.0}\n")
    spec_file = tmp_path / "study.yaml"
    spec_file.write_text("scenes: [mine.yaml, test_turn]\nseeds: [0]\ntimeout_s: 120\n")
    spec = load_spec(spec_file)
    assert spec.name == "study" and spec.timeout_s == 120.0
    assert spec.scenes == (str(tmp_path / "mine.yaml"), "test_turn")
    assert [f.cell for f in spec.flights()] == ["mine", "test_turn"]


@pytest.mark.parametrize("change, message", [
    ({"scenes": ["no_such_scene"]}, "scene file not found"),
    ({"scenes": ["test_turn", "test_turn"]}, "distinct scene names"),
    ({"seeds": [-1]}, "seeds"),
    ({"seeds": {"from": 3, "to": 1}}, "seeds"),
    ({"seeds": [1, 1]}, "seeds"),
    ({"resolution": "abc"}, "resolution 'abc'"),
    ({"resolution": "0x240"}, "resolution '0x240'"),
    ({"duration": -5}, "--duration -5.0: must be a positive"),
    ({"vision_period": [0.5, 0]}, "--vision-period 0.0: must be a positive"),
    ({"duration": 1, "vision_period": 5}, "--vision-period 5.0 is longer than --duration 1.0"),
    ({"vision_period": [1, 0.005]}, "multiples of the odometry period"),
    ({"params": {"vp_attitude_node:method": ["triads", "bogus"]}}, "method must be one of"),
    ({"params": {"planner_node:step_m": ["far"]}}, "expected a float"),
    ({"params": {"vp_attitude_node:no_such": [1]}}, "has no parameter 'no_such'"),
    ({"params": {"no_node:vp_threshold": [1]}}, "NODE one of"),
    ({"params": {"vp_threshold": [1]}}, "expected NODE:NAME"),
    ({"params": {"vp_attitude_node:vp_threshold": []}}, "distinct values"),
    ({"params": {"vp_attitude_node:vp_threshold": [{"a": 1}]}}, "expected a number"),
    ({"timeout_s": 0}, "timeout_s"),
    ({"name": "a b"}, "letters, digits"),
    ({"sedes": [0]}, "unknown spec keys"),
])
def test_a_bad_spec_is_refused_with_what_is_wrong(change, message):
    with pytest.raises(ValueError, match=message):
        parse_spec({**EXAMPLE_SPEC, **change}, "x", Path("."))


@pytest.mark.parametrize("resolution, message", [("0x0", "'0x0'"), ("[320x240, 0x10]", "'0x10'"),
                                                 ("0x100", "'0x100'")])
def test_resolutions_are_read_as_written(tmp_path, resolution, message):
    (tmp_path / "s.yaml").write_text(f"scenes: [test_turn]\nseeds: [0, 1]\nresolution: {resolution}\n")
    with pytest.raises(ValueError, match=f"--resolution {message}"):
        load_spec(tmp_path / "s.yaml")


def test_a_spec_without_scenes_or_an_unreadable_one_is_refused(tmp_path):
    with pytest.raises(ValueError, match="no 'scenes'"):
        parse_spec({"seeds": [0]}, "x", Path("."))
    (tmp_path / "bad.yaml").write_text("scenes: [test_turn\n")
    with pytest.raises(ValueError, match="not valid YAML"):
        load_spec(tmp_path / "bad.yaml")
    with pytest.raises(ValueError, match="cannot read the spec"):
        load_spec(tmp_path / "missing.yaml")


def test_seed_ranges_include_both_ends():
    assert parse_seeds({"from": 0, "to": 9}) == tuple(range(10))
    assert parse_seeds(7) == (7,)
