"""The scene as boxes: a wall box per wall segment outside the free space, floors under the
corridors, doors and windows on their walls, facing along their corridor."""
import math
from collections import Counter

import numpy as np
import pytest

from corridor_world.boxes import DOOR_DEPTH, WALL_THICKNESS, WINDOW_DEPTH, scene_boxes
from corridor_world.scene import load_scene


@pytest.mark.parametrize("name", ["test_turn", "two_corridors", "straight_70m"])
def test_counts_follow_the_scene_file(name):
    scene = load_scene(name)
    kinds = Counter(b.kind for b in scene_boxes(scene))
    assert kinds == {"wall": len(scene.wall_segments()), "floor": len(scene.corridors),
                     "door": sum(len(d.doors) for d in scene.decor),
                     "window": sum(len(d.windows) for d in scene.decor)}


def test_boxes_of_test_turn_stand_where_the_scene_says():
    scene = load_scene("test_turn")
    boxes = scene_boxes(scene)
    walls = [b for b in boxes if b.kind == "wall"]
    assert sum(b.size[0] for b in walls) == pytest.approx(2.4 + 2.4 + 4.8 + 5.6 + 7.2 + 8.0)
    for b in walls:  # half a thickness behind the wall, full height, standing on the floor
        assert scene.wall_clearance(b.centre[:2]) == pytest.approx(-WALL_THICKNESS / 2, abs=1e-9)
        assert b.size[2] == b.centre[2] * 2 == scene.height
    doors = [b for b in boxes if b.kind == "door"]
    windows = [b for b in boxes if b.kind == "window"]
    for b in doors:
        assert scene.wall_clearance(b.centre[:2]) == pytest.approx(DOOR_DEPTH / 2, abs=1e-9)
    for b in windows:
        assert scene.wall_clearance(b.centre[:2]) == pytest.approx(WINDOW_DEPTH / 2, abs=1e-9)
    # first corridor along +x: door at 3 m on the painted (left, +y) side, windows on the right
    assert doors[0].centre[:2] == pytest.approx((3.0, 1.2 - DOOR_DEPTH / 2)) and doors[0].yaw == 0.0
    assert [w.centre[0] for w in windows[:2]] == [2.0, 6.0] and all(w.centre[1] < 0 for w in windows[:2])
    # second corridor along +y after the left turn: yaw 90 degrees
    assert doors[1].yaw == pytest.approx(math.pi / 2) and windows[2].yaw == pytest.approx(math.pi / 2)
    floors = [b for b in boxes if b.kind == "floor"]
    assert sum(f.size[0] * f.size[1] for f in floors) == pytest.approx(2.4 * (8.0 + 7.2))
    for b in boxes:
        x, y, z, w = b.quaternion
        assert (x, y) == (0.0, 0.0) and np.hypot(z, w) == pytest.approx(1.0)
