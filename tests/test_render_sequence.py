"""The long-lived renderer returns the frame of the pose it was asked for, not an earlier one."""
import numpy as np
from scipy.spatial.transform import Rotation

from corridor_world.scene import load_scene
from fisheye_camera.camera import FisheyeModel
from fisheye_render.renderer import Renderer


def test_each_render_shows_its_own_pose():
    scene, model = load_scene("test_turn"), FisheyeModel.default(320, 240)
    poses = [(yaw, np.array([6.8, 1.0, 1.5])) for yaw in (0.0, 45.0, 90.0)]
    with Renderer(scene, model) as fresh:
        expected = []
        for yaw, p in poses:
            with Renderer(scene, model) as one:
                expected.append(one.render(Rotation.from_euler("z", yaw, degrees=True).as_matrix(), p))
        for (yaw, p), want in zip(poses * 2, expected * 2):
            got = fresh.render(Rotation.from_euler("z", yaw, degrees=True).as_matrix(), p)
            assert np.abs(got.astype(int) - want.astype(int)).mean() < 0.5, f"yaw {yaw}: not this pose's frame"
