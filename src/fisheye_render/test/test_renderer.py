"""Renderer: the corridor looks like the scene; faults (missing, timeout, corrupt, wrong size)."""
import math
import os
import time

import numpy as np
import pytest
from fake_povray import fake_povray

from corridor_world.scene import load_scene
from fisheye_camera.camera import FisheyeModel
from fisheye_render.frames import FrameRenderer
from fisheye_render.renderer import PovrayMissing, Renderer, RenderError, render_with_retry


def _mean_rgb(image: np.ndarray, model: FisheyeModel, ray: np.ndarray, half: int = 3) -> np.ndarray:
    u, v = np.round(model.project(ray[None])[0]).astype(int)
    return image[v - half:v + half + 1, u - half:u + half + 1].reshape(-1, 3).mean(axis=0)


def test_render_looks_like_the_scene():
    scene = load_scene("test_turn")
    model = FisheyeModel.default(320, 240)
    with Renderer(scene, model) as r:
        image = r.render(np.eye(3), [2.0, 0.0, 1.2])
        assert r.last_trace_s > 0.0
        image2 = r.render(np.eye(3), [2.3, 0.0, 1.2])
    assert image.shape == (240, 320, 3) and image.dtype == np.uint8
    assert np.abs(image.astype(int) - image2).mean() > 1.0, "a new pose gives a new image"
    # outside the image circle: black
    v, u = np.mgrid[0:240, 0:320]
    outside = np.hypot(u - model.cx, v - model.cy) > 121.5
    assert image[outside].max() == 0
    inside = np.hypot(u - model.cx, v - model.cy) < 118
    assert (image[inside].sum(axis=1) > 0).mean() > 0.99
    # straight below: the reddish floor
    r_, g_, b_ = _mean_rgb(image, model, np.array([0.0, 0.0, 1.0]))
    assert r_ > g_ + 40 and r_ > b_ + 40
    # camera x = vehicle right = window side (white walls, pale blinds); camera -x = painted (purple) wall
    to_right = np.array([math.sin(math.radians(75)), 0.0, math.cos(math.radians(75))])
    to_left = np.array([-math.sin(math.radians(75)), 0.0, math.cos(math.radians(75))])
    right, left = _mean_rgb(image, model, to_right), _mean_rgb(image, model, to_left)
    assert right.min() > 80 and right.max() - right.min() < 25, f"window side {right}"
    assert left[2] > left[1] + 30 and left[0] > left[1] + 20, f"purple wall {left}"
    # blinds: many vertical slat edges along the window side, far more than on the painted side
    band_r = image[100:140, 250:285].astype(float).mean(axis=2)
    band_l = image[100:140, 35:70].astype(float).mean(axis=2)
    assert np.abs(np.diff(band_r, axis=0)).mean() > 2 * np.abs(np.diff(band_l, axis=0)).mean()


def test_missing_povray_names_the_package():
    with pytest.raises(PovrayMissing, match="Debian package 'povray'"):
        Renderer(load_scene("test_turn"), FisheyeModel.default(64, 48), povray="no-such-povray-here")


def test_timeout_is_retried_once_then_reported(tmp_path, monkeypatch):
    exe = fake_povray(tmp_path, "hang", monkeypatch)
    with Renderer(load_scene("test_turn"), FisheyeModel.default(64, 48), timeout_s=0.5, povray=exe) as r:
        frames = FrameRenderer(r, 1.0)
        result = frames.render(1_000_000_000, [2.0, 0.0, 1.2], [0.0, 0.0, 0.0, 1.0])
    assert result.image is None and "timed out" in result.error
    assert (frames.render_failures, frames.render_retries, frames.frames_rendered) == (1, 1, 0)
    assert 0.9 < result.render_wall_s < 3.0


@pytest.mark.parametrize("mode, reason",
                         [("corrupt", "unreadable output image"), ("wrong_size", "12x10, expected 64x48")])
def test_bad_output_is_never_returned(tmp_path, monkeypatch, mode, reason):
    exe = fake_povray(tmp_path, mode, monkeypatch)
    with Renderer(load_scene("test_turn"), FisheyeModel.default(64, 48), timeout_s=5.0, povray=exe) as r:
        with pytest.raises(RenderError, match=reason):
            render_with_retry(r, np.eye(3), [2.0, 0.0, 1.2])
        assert r._proc is None, "the failed process is stopped (restarted on the next render)"


class BrokenSdlRenderer(Renderer):
    def _frame_sdl(self) -> str:
        return "#version 3.7;\nbogus_object { }\n"


def test_povray_error_is_reported_with_its_message():
    with BrokenSdlRenderer(load_scene("test_turn"), FisheyeModel.default(64, 48), timeout_s=10.0) as r:
        with pytest.raises(RenderError, match="exited with code .*Parse Error"):
            r.render(np.eye(3), [2.0, 0.0, 1.2])


def _cpu_s(pid: int) -> float:
    fields = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def test_idle_povray_does_not_busy_wait():
    with Renderer(load_scene("test_turn"), FisheyeModel.default(64, 48)) as r:
        r.render(np.eye(3), [2.0, 0.0, 1.2])
        time.sleep(0.5)
        before = _cpu_s(r._proc.pid)
        time.sleep(2.0)
        idle = _cpu_s(r._proc.pid) - before
        image = r.render(np.eye(3), [2.5, 0.0, 1.2])
    assert idle < 0.1, f"POV-Ray used {idle:.2f} CPU-s in 2 s while waiting for a pose"
    assert image.shape == (48, 64, 3)
