"""Scene geometry: walls, range, clearance, lateral deviation, inside, loading."""
import math
from pathlib import Path

import numpy as np
import pytest

from corridor_world.scene import load_scene


@pytest.fixture(scope="module")
def two() -> object:
    return load_scene("two_corridors")


def test_three_scenes_load_with_their_dimensions():
    two, straight, short = load_scene("two_corridors"), load_scene("straight_70m"), load_scene("test_turn")
    assert [c.length for c in two.corridors] == [40.0, 30.0]
    assert two.turn == "left" and (two.width, two.height) == (2.4, 3.0)
    np.testing.assert_allclose(two.corridors[1].start, [38.8, 0.0])
    np.testing.assert_allclose(two.corridors[1].direction, [0.0, 1.0])
    assert straight.turn is None and straight.corridors[0].length == 70.0
    assert [c.length for c in short.corridors] == [8.0, 6.0]


def test_wall_segments_of_the_left_turn(two):
    seg = {tuple(np.round(s, 6).ravel()) for s in two.wall_segments()}
    expected = {
        (0.0, -1.2, 40.0, -1.2),  # right wall of corridor 1
        (0.0, 1.2, 37.6, 1.2),  # left wall of corridor 1 up to the junction
        (0.0, -1.2, 0.0, 1.2),  # start wall
        (40.0, -1.2, 40.0, 30.0),  # outer wall: end of corridor 1 + right of corridor 2
        (37.6, 1.2, 37.6, 30.0),  # inner wall of corridor 2
        (37.6, 30.0, 40.0, 30.0),  # end wall of corridor 2
    }
    assert seg == expected


def test_range_to_the_end_walls(two):
    assert two.range_along([10.0, 0.0], 0.0) == pytest.approx(30.0, abs=1e-9)
    assert two.range_along([10.0, 0.3], 0.0) == pytest.approx(30.0, abs=1e-9)
    assert two.range_along([10.0, 0.0], math.pi) == pytest.approx(10.0, abs=1e-9)
    assert two.range_along([38.8, 5.0], math.pi / 2) == pytest.approx(25.0, abs=1e-9)
    assert two.range_along([10.0, 0.0], math.pi / 2) == pytest.approx(1.2, abs=1e-9)
    # in the junction, looking left: through the opening to the end of corridor 2
    assert two.range_along([38.8, 0.0], math.pi / 2) == pytest.approx(30.0, abs=1e-9)
    straight = load_scene("straight_70m")
    assert straight.range_along([65.0, 0.0], 0.0) == pytest.approx(5.0, abs=1e-9)
    assert straight.range_along([-1.0, 5.0], math.pi / 2) == math.inf


def test_inside_and_junction(two):
    pts = np.array([[1.0, 0.0], [38.8, 0.0], [38.8, 29.0], [37.0, 1.5], [41.0, 0.0], [-0.1, 0.0], [38.0, 1.2]])
    np.testing.assert_array_equal(two.inside(pts), [True, True, True, False, False, False, True])
    assert two.inside([39.9, -1.1]) is True


def test_wall_clearance(two):
    assert two.wall_clearance([10.0, 0.0]) == pytest.approx(1.2)
    assert two.wall_clearance([10.0, 1.0]) == pytest.approx(0.2)
    # inside the junction square, nearest walls are 1.2 m away; the inner corner is further
    assert two.wall_clearance([38.8, 0.0]) == pytest.approx(1.2)
    assert two.wall_clearance([38.0, 0.8]) == pytest.approx(math.hypot(0.4, 0.4))
    assert two.wall_clearance([10.0, 1.5]) == pytest.approx(-0.3)
    c = two.wall_clearance(np.array([[5.0, 0.0], [5.0, -1.5]]))
    np.testing.assert_allclose(c, [1.2, -0.3])


def test_lateral_deviation(two):
    np.testing.assert_allclose(
        two.lateral_deviation(np.array([[5.0, 0.3], [38.8, 10.0], [39.5, 10.0], [38.0, 0.5]])),
        [0.3, 0.0, 0.7, 0.5],
    )
    # outside: distance to the nearest centre-line segment
    assert two.lateral_deviation([10.0, 2.0]) == pytest.approx(2.0)


def test_right_turn_scene(tmp_path):
    path = tmp_path / "right.yaml"
    path.write_text("width: 2.0\nheight: 3.0\nturn: right\ncorridors:\n"
                    "- {start: [0, 0], direction: [1, 0], length: 10, window_side: left}\n"
                    "- {start: [9, 0], direction: [0, -1], length: 5}\n")
    s = load_scene(str(path))
    seg = {tuple(np.round(x, 6).ravel()) for x in s.wall_segments()}
    assert seg == {(0.0, -1.0, 0.0, 1.0), (0.0, -1.0, 8.0, -1.0), (0.0, 1.0, 10.0, 1.0),
                   (10.0, -5.0, 10.0, 1.0), (8.0, -5.0, 8.0, -1.0), (8.0, -5.0, 10.0, -5.0)}
    assert s.range_along([9.0, 0.0], -math.pi / 2) == pytest.approx(5.0)
    assert s.inside([9.0, -4.0]) and not s.inside([7.0, -2.0])


def test_the_benchmark_scenes_load_with_their_distractors():
    folder = Path(__file__).resolve().parents[3] / "benchmarks" / "scenes"
    scenes = {p.stem: load_scene(str(p)) for p in sorted(folder.glob("*.yaml"))}
    assert len(scenes) >= 14
    for width in ("1.8", "2.6", "3.2"):
        s = scenes[f"right_turn_w{width}"]
        assert s.turn == "right" and s.width == float(width) and len(s.corridors) == 2
    stress = [s for name, s in scenes.items() if name.startswith("stress_")]
    assert len(stress) >= 4 and all(s.outdoor or s.props for s in stress)
    slanted = {b.angle_deg for s in stress for d in s.decor for b in d.blinds if b is not None}
    assert {30.0, 45.0, 60.0} <= slanted
    yaws = {abs(e.yaw_deg) for s in stress for e in s.exterior if e.kind == "building"}
    assert any(20.0 <= y <= 35.0 for y in yaws) and sum(s.sun is not None for s in stress) >= 3


def test_the_furnished_scenes_have_what_real_buildings_have():
    folder = Path(__file__).resolve().parents[3] / "benchmarks" / "scenes"
    furnished = [load_scene(str(p)) for p in sorted(folder.glob("furnished_*.yaml"))]
    assert len(furnished) >= 8
    assert {s.turn for s in furnished} == {"left", "right"}
    assert {1.6, 3.5} <= {s.width for s in furnished}
    assert sum(s.include_sdl is not None for s in furnished) >= 4          # floor markings
    tall = [p for s in furnished for p in s.props if p.shape == "box" and p.size[2] >= 1.8]
    assert len(tall) >= 10                                                  # shelving, lockers along a wall
