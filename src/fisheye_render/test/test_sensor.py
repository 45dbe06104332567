"""The sensor's statistics match its settings: shot noise against intensity (the photon transfer
curve), read noise, vignetting, auto-exposure, seeding; the clean camera is the render itself."""
import math

import numpy as np
import pytest

from fisheye_render.camera_sim import CameraSettings, SimulatedCamera
from fisheye_render.sensor import PROFILES, SensorModel, frame_rng, load_sensor

REALISTIC = SensorModel(**PROFILES["realistic"])


def test_shot_and_read_noise_follow_the_photon_transfer_curve():
    rng = np.random.default_rng(0)
    levels = np.array([0.02, 0.1, 0.3, 0.7])
    gain = 255.0 / REALISTIC.full_well_e                    # DN per electron
    for level in levels:
        electrons = np.full(400_000, level * REALISTIC.full_well_e, np.float32)
        dn = REALISTIC.read_out(electrons, rng).astype(float)
        assert dn.mean() == pytest.approx(255.0 * level, rel=2e-3)
        expected_var = gain * 255.0 * level + REALISTIC.read_noise_dn**2
        assert dn.var() == pytest.approx(expected_var, rel=0.02)
    dark = REALISTIC.read_out(np.zeros(400_000, np.float32), rng)
    assert dark.std() == pytest.approx(REALISTIC.read_noise_dn, rel=0.02) and abs(dark.mean()) < 0.01


def test_vignetting_is_one_on_axis_and_a_quarter_at_90_degrees():
    v = REALISTIC.vignetting(np.radians([0.0, 45.0, 90.0]))
    np.testing.assert_allclose(v, [1.0, math.cos(math.radians(22.5)) ** 4, 0.25], atol=1e-12)


def test_auto_exposure_follows_the_scene_brightness():
    vignette = np.ones((200, 200), np.float32)
    inside = np.ones((200, 200), bool)
    scene = np.random.default_rng(1).integers(40, 200, (200, 200)).astype(np.uint8)
    darker = (scene * 0.5).astype(np.uint8)
    bright = REALISTIC.expose(scene, vignette, inside, frame_rng(0, 1)).mean()
    dim = REALISTIC.expose(darker, vignette, inside, frame_rng(0, 1)).mean()
    assert dim == pytest.approx(bright, rel=0.03)        # the exposure made up the factor of 2
    target = 255.0 * REALISTIC.ae_target ** (1.0 / 2.2)   # mid-grey, encoded
    assert 0.8 * target < bright < 1.3 * target


def test_noise_is_seeded_by_seed_and_stamp():
    vignette = np.ones((64, 64), np.float32)
    inside = np.ones((64, 64), bool)
    image = np.full((64, 64), 120, np.uint8)
    a = REALISTIC.expose(image, vignette, inside, frame_rng(3, 10**9))
    b = REALISTIC.expose(image, vignette, inside, frame_rng(3, 10**9))
    c = REALISTIC.expose(image, vignette, inside, frame_rng(3, 2 * 10**9))
    assert np.array_equal(a, b) and not np.array_equal(a, c)


def test_clean_ideal_rgb_camera_is_the_render_itself():
    camera = SimulatedCamera(CameraSettings(width=64, height=48))
    render = np.random.default_rng(2).integers(0, 255, (48, 64, 3)).astype(np.uint8)
    assert camera.develop(render, 0, np.array([0.0, 0.0, 3.0])) is render
    assert camera.warp is None and camera.source == camera.model


def test_motion_blur_only_when_the_image_moves():
    assert REALISTIC.blur_rotations(np.array([0.0, 0.0, 0.01]), 280.0) is None
    rotvecs = REALISTIC.blur_rotations(np.array([0.0, 0.0, 2.0]), 280.0)
    assert rotvecs.shape == (REALISTIC.blur_samples, 3) and not rotvecs[:, :2].any()
    assert rotvecs[-1, 2] - rotvecs[0, 2] == pytest.approx(2.0 * 0.01 * 0.8, rel=1e-9)
    assert rotvecs.sum() == pytest.approx(0.0, abs=1e-15)   # centred on mid-exposure


def test_sensor_settings_from_a_file_and_refusals(tmp_path):
    assert load_sensor("clean") is None and load_sensor("realistic") == REALISTIC
    path = tmp_path / "mine.yaml"
    path.write_text("full_well_e: 8000\nread_noise_dn: 2.0\n")
    mine = load_sensor(str(path))
    assert (mine.full_well_e, mine.read_noise_dn, mine.ae_target) == (8000.0, 2.0, REALISTIC.ae_target)
    path.write_text("full_wel_e: 8000\n")
    with pytest.raises(ValueError, match="unknown fields"):
        load_sensor(str(path))
    path.write_text("full_well_e: -1\n")
    with pytest.raises(ValueError, match="must be positive"):
        load_sensor(str(path))
    with pytest.raises(ValueError, match="neither"):
        load_sensor("noisy")
