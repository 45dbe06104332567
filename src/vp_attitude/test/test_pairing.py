"""The pure image / CameraInfo pairing, CameraInfo validation and the estimator's image view."""
from __future__ import annotations

import numpy as np
import pytest

from fisheye_camera.camera import FisheyeModel
from vp_attitude.pairing import Pairing, StampBuffer, camera_model, estimator_image

MODEL = FisheyeModel.default()
INFO = MODEL.camera_info_fields()


def test_image_waits_for_its_camera_info_in_either_order() -> None:
    pairing: Pairing[str] = Pairing(keep=4)
    assert pairing.camera_info(1, MODEL) == [] and pairing.image(1, "a") == [(1, "a")]
    assert pairing.image(2, "b") == [] and pairing.waiting                 # info 2 not there yet: held
    assert pairing.camera_info(2, MODEL) == [(2, "b")] and not pairing.waiting
    assert pairing.image(3, "c") == [] and pairing.image(4, "d") == [(3, "c")]  # the next image releases it
    assert pairing.release() == [(4, "d")] and pairing.release() == []     # the timer releases the last
    assert pairing.cameras.at(4) is MODEL                                 # latest info for a stamp never seen


def test_image_waits_for_its_odom_sample_once_odom_was_heard() -> None:
    pairing: Pairing[str] = Pairing(keep=8)
    pairing.camera_info(5, MODEL)
    pairing.odometry(3, b"o3")
    assert pairing.image(5, "a") == [] and pairing.waiting                 # /odom only up to 3
    assert pairing.odometry(4, b"o4") == [] and pairing.odometry(6, b"o6") == [(5, "a")]
    assert pairing.odom.at(5) == b"o6" and pairing.odom.at(4) == b"o4"


def test_stamp_buffer_keeps_the_last_stamps() -> None:
    buf: StampBuffer[int] = StampBuffer(keep=3)
    assert buf.at(0) is None
    for t in range(5):
        buf.put(t, 10 * t)
    assert [buf.has(t) for t in range(5)] == [False, False, True, True, True]
    assert buf.at(3) == 30 and buf.at(99) == 40


@pytest.mark.parametrize("change, message", [
    (dict(width=0, height=0), "image size"),
    (dict(height=-4), "image size"),
    (dict(k=[0.0] * 9), "focal lengths"),
    (dict(k=[-INFO["k"][0]] + list(INFO["k"][1:4]) + [-INFO["k"][4]] + list(INFO["k"][5:])), "focal lengths"),
    (dict(k=[float("inf")] + list(INFO["k"][1:])), "finite"),
    (dict(k=list(INFO["k"][:6])), "9 finite"),
    (dict(distortion_model="plumb_bob"), "distortion_model"),
])
def test_invalid_camera_info_is_refused(change: dict, message: str) -> None:
    fields = {**INFO, **change}
    with pytest.raises(ValueError, match=message):
        camera_model(fields["width"], fields["height"], fields["k"], fields["distortion_model"], fields["d"])


def test_valid_camera_info_gives_the_model() -> None:
    assert camera_model(INFO["width"], INFO["height"], INFO["k"], INFO["distortion_model"], INFO["d"]) == MODEL


def test_estimator_image_channels() -> None:
    rgb = np.arange(2 * 3 * 3, dtype=np.uint8).reshape(2, 3, 3)
    assert np.array_equal(estimator_image(rgb, "rgb8"), rgb)
    assert np.array_equal(estimator_image(rgb[:, :, ::-1], "bgr8"), rgb)
    assert estimator_image(rgb[:, :, :1], "mono8").shape == (2, 3)
