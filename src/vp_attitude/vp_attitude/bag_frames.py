"""A recorded flight's frames for the offline vision (no ROS graph; rosbags): each image with its
CameraInfo, the odometry the node would have had, and the ground truth at its stamp."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from rosbags.highlevel import AnyReader, AnyReaderError
from rosbags.rosbag2 import ReaderError
from rosbags.typesys import Stores, get_typestore

from fisheye_camera import contract
from fisheye_camera.camera import FisheyeModel
from fisheye_camera.messages import image_array, stamp_ns
from fisheye_camera.mount import R_cam_world

from .pairing import estimator_image
from .prediction import OdomAttitude
from .uncertainty import odom_attitude_covariance


@dataclass(frozen=True)
class Topics:
    """The bag's topics the tuner reads: the contract's, or a real camera driver's
    (``--image-topic /camera/fisheye1/image_raw`` ...)."""

    image: str = contract.IMAGE
    camera_info: str = contract.CAMERA_INFO
    odom: str = contract.ODOM
    ground_truth: str = contract.GROUND_TRUTH

    def all(self) -> tuple[str, ...]:
        return (self.image, self.camera_info, self.odom, self.ground_truth)


class BagError(ValueError):
    """The bag cannot be tuned on; the message names what is missing."""


@dataclass(frozen=True)
class Frame:
    """One recorded image with what the node and the scoring need at its stamp."""

    stamp_ns: int
    image: np.ndarray
    model: FisheyeModel
    odom: OdomAttitude | None      # /odom attitude composed with the mount (the node's prior input)
    R_true: np.ndarray             # ground-truth R_cam_world


def _attitude(odom) -> OdomAttitude:
    q = odom.pose.pose.orientation
    return OdomAttitude(R_cam_world([q.x, q.y, q.z, q.w]), odom_attitude_covariance(odom.pose.covariance))


def _image(msg) -> np.ndarray:
    """The estimator's input from a recorded image, as the node makes it."""
    try:
        return estimator_image(image_array(msg), msg.encoding)
    except ValueError as exc:
        raise BagError(f"image stamped {stamp_ns(msg.header.stamp)} ns: {exc}") from None


def load_frames(bag: Path, topics: Topics = Topics()) -> list[Frame]:
    """Every image of the bag that has CameraInfo and ground truth at its stamp, in order. A bag
    without odometry gives frames without a prior input (the node's fallback, INTERFACES.md)."""
    bag = Path(bag)
    if not (bag / "metadata.yaml").is_file():
        raise BagError(f"{bag}: not a bag (no metadata.yaml)")
    images, infos, odom, truth = [], {}, {}, {}
    try:
        with AnyReader([bag], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
            conns = [c for c in reader.connections if c.topic in topics.all()]
            counts = {t: sum(c.msgcount for c in conns if c.topic == t) for t in topics.all()}
            for topic, what in ((topics.image, "images"), (topics.ground_truth, "ground truth"),
                                (topics.camera_info, "camera info")):
                if not counts[topic]:
                    raise BagError(f"{bag}: no {topic} messages ({what} are needed to tune)")
            for conn, _, raw in reader.messages(connections=conns):
                msg = reader.deserialize(raw, conn.msgtype)
                t = stamp_ns(msg.header.stamp)
                if conn.topic == topics.image:
                    images.append((t, _image(msg)))
                elif conn.topic == topics.camera_info:
                    try:
                        infos[t] = FisheyeModel.from_camera_info(msg.width, msg.height, msg.k,
                                                                 msg.distortion_model, msg.d)
                    except ValueError as exc:
                        raise BagError(f"{bag}: CameraInfo stamped {t} ns: {exc}") from None
                elif conn.topic == topics.odom:
                    odom[t] = _attitude(msg)
                else:
                    truth[t] = _attitude(msg).R_cam_world
    except (AnyReaderError, ReaderError, EOFError, OSError) as e:
        raise BagError(f"{bag}: unreadable or truncated bag ({e})") from None
    odom_stamps = np.array(sorted(odom))
    frames = []
    for t, image in sorted(images, key=lambda x: x[0]):
        if t not in infos or t not in truth:
            continue
        before = odom_stamps[odom_stamps <= t]
        frames.append(Frame(t, image, infos[t], odom[before[-1]] if len(before) else None, truth[t]))
    if not frames:
        raise BagError(f"{bag}: no image has CameraInfo and {topics.ground_truth} at its stamp")
    return frames
