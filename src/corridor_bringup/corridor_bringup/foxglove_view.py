"""The live Foxglove view (no ROS): the flight as Foxglove messages on the SDK's WebSocket.

The scene's boxes as a SceneUpdate (sent to each client when it subscribes), the frame
trees world → base_link → fisheye_optical_frame of the truth and, prefixed, of the
odometry's estimate, the setpoint and the paths, both fisheye images as JPEG, the vision
status (§4.3's accept or reject) and the two errors of the seed's evaluation (§5.3):
the vision's attitude error and the lateral deviation from the corridor's centre line.
"""
from __future__ import annotations

import json
from collections import OrderedDict
from collections.abc import Sequence

import cv2
import foxglove
import numpy as np
from foxglove.channels import (
    CompressedImageChannel,
    FrameTransformsChannel,
    LogChannel,
    PoseInFrameChannel,
    PosesInFrameChannel,
    SceneUpdateChannel,
)
from foxglove.messages import (
    Color,
    CompressedImage,
    CubePrimitive,
    FrameTransform,
    FrameTransforms,
    Log,
    LogLevel,
    Pose,
    PoseInFrame,
    PosesInFrame,
    Quaternion,
    SceneEntity,
    SceneUpdate,
    Timestamp,
    Vector3,
)
from foxglove.websocket import Capability, ServerListener
from scipy.spatial.transform import Rotation

from corridor_world.boxes import KINDS, Box, scene_boxes
from corridor_world.scene import Scene
from fisheye_camera import contract
from fisheye_camera.contract import NS_PER_S
from fisheye_camera.mount import BASE_FRAME, CAMERA_FRAME, R_BASE_CAM, T_BASE_CAM, WORLD_FRAME, R_cam_world

Vec3 = Sequence[float]
Quat = Sequence[float]
TRUTH_MEMORY = 64
"""Sampled true attitudes kept for the vision's answer (it arrives after the truth)."""
_Q_BASE_CAM = Rotation.from_matrix(R_BASE_CAM).as_quat()
_SCALAR_SCHEMA = foxglove.Schema(name="corridor.Scalar", encoding="jsonschema", data=json.dumps(
    {"type": "object", "properties": {"value": {"type": "number"}}}).encode())


def timestamp(t_ns: int) -> Timestamp:
    """Integer nanoseconds as a Foxglove Timestamp."""
    return Timestamp(sec=t_ns // NS_PER_S, nsec=t_ns % NS_PER_S)


def vector3(xyz: Vec3) -> Vector3:
    x, y, z = (float(v) for v in xyz)
    return Vector3(x=x, y=y, z=z)


def quaternion(xyzw: Quat) -> Quaternion:
    x, y, z, w = (float(v) for v in xyzw)
    return Quaternion(x=x, y=y, z=z, w=w)


def pose(position: Vec3, quaternion_xyzw: Quat) -> Pose:
    """A Foxglove Pose from a position and an (x, y, z, w) quaternion."""
    return Pose(position=vector3(position), orientation=quaternion(quaternion_xyzw))


def _cube(box: Box) -> CubePrimitive:
    r, g, b, a = box.colour
    return CubePrimitive(pose=pose(box.centre, box.quaternion), size=vector3(box.size), color=Color(r=r, g=g, b=b, a=a))


def scene_update(boxes: Sequence[Box]) -> SceneUpdate:
    """One SceneEntity per kind of box (``scene/wall``, ``scene/floor``, ...) in ``world``."""
    return SceneUpdate(entities=[
        SceneEntity(frame_id=WORLD_FRAME, id=f"scene/{kind}", cubes=[_cube(b) for b in boxes if b.kind == kind])
        for kind in KINDS])


def vehicle_transforms(t_ns: int, position: Vec3, quaternion_xyzw: Quat, prefix: str = "") -> FrameTransforms:
    """world → {prefix}base_link (the vehicle's pose) → {prefix}fisheye_optical_frame (the mount)."""
    base, cam = prefix + BASE_FRAME, prefix + CAMERA_FRAME
    return FrameTransforms(transforms=[
        FrameTransform(timestamp=timestamp(t_ns), parent_frame_id=WORLD_FRAME, child_frame_id=base,
                       translation=vector3(position), rotation=quaternion(quaternion_xyzw)),
        FrameTransform(timestamp=timestamp(t_ns), parent_frame_id=base, child_frame_id=cam,
                       translation=vector3(T_BASE_CAM), rotation=quaternion(_Q_BASE_CAM))])


def jpeg(t_ns: int, frame_id: str, rgb: np.ndarray, quality: int) -> CompressedImage:
    """An (H, W, 3) RGB or (H, W, 1) grey image as a JPEG CompressedImage."""
    pixels = cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR) if rgb.shape[2] == 3 else rgb[:, :, 0]
    ok, data = cv2.imencode(".jpg", pixels, [cv2.IMWRITE_JPEG_QUALITY, int(quality)])
    if not ok:
        raise ValueError(f"JPEG encoding failed for a {rgb.shape} image")
    return CompressedImage(timestamp=timestamp(t_ns), frame_id=frame_id, data=data.tobytes(), format="jpeg")


def attitude_error_deg(q_cam_world_est: Quat, q_world_base_true: Quat) -> float:
    """Angle of R_est · R_true^T, R_true = the true R_cam_world (INTERFACES.md, "Ground truth for vision")."""
    R_est = Rotation.from_quat(q_cam_world_est).as_matrix()
    return float(np.degrees(Rotation.from_matrix(R_est @ R_cam_world(q_world_base_true).T).magnitude()))


class PathSampler:
    """A path as a PosesInFrame in ``world``, one pose every ``spacing_m`` of travel."""

    def __init__(self, spacing_m: float) -> None:
        self.spacing_m = spacing_m
        self.poses: list[Pose] = []
        self._last: np.ndarray | None = None

    def add(self, position: Vec3, quaternion_xyzw: Quat) -> bool:
        """Append the pose if it is ``spacing_m`` from the last one (the first always); True if appended."""
        p = np.asarray(position, dtype=float)
        if self._last is not None and np.linalg.norm(p - self._last) < self.spacing_m:
            return False
        self.poses.append(pose(p, quaternion_xyzw))
        self._last = p
        return True

    def message(self, t_ns: int) -> PosesInFrame:
        return PosesInFrame(timestamp=timestamp(t_ns), frame_id=WORLD_FRAME, poses=list(self.poses))


class FoxgloveView(ServerListener):
    """The WebSocket server and its channels; the node feeds it decoded ROS messages.

    Poses are sampled at the sim-time instants k * ``sample_period_ns`` (the node decodes
    only those), log times are sim time, and the server broadcasts sim time."""

    def __init__(self, scene: Scene, host: str, port: int, sample_period_ns: int, path_spacing_m: float,
                 jpeg_quality: int) -> None:
        self.scene = scene
        self.sample_period_ns = sample_period_ns
        self.jpeg_quality = jpeg_quality
        self.scene_message = scene_update(scene_boxes(scene))
        self.context = foxglove.Context()
        ctx = self.context
        self.scene_channel = SceneUpdateChannel(contract.FOXGLOVE_SCENE, context=ctx)
        self.tf = FrameTransformsChannel(contract.FOXGLOVE_TF, context=ctx)
        self.images = {ros: CompressedImageChannel(fox, context=ctx) for ros, fox in contract.FOXGLOVE_IMAGES.items()}
        self.setpoint_channel = PoseInFrameChannel(contract.SETPOINT, context=ctx)
        self.paths = {name: (PathSampler(path_spacing_m), PosesInFrameChannel(name, context=ctx)) for name in
                      (contract.FOXGLOVE_SETPOINT_PATH, contract.FOXGLOVE_TRUTH_PATH, contract.FOXGLOVE_ODOM_PATH)}
        self.status = LogChannel(contract.VP_STATUS, context=ctx)
        self.errors = {name: foxglove.Channel(name, schema=_SCALAR_SCHEMA, message_encoding="json", context=ctx)
                       for name in (contract.FOXGLOVE_ATTITUDE_ERROR, contract.FOXGLOVE_LATERAL_DEVIATION)}
        self.truth_at: OrderedDict[int, tuple[float, ...]] = OrderedDict()
        self.server = foxglove.start_server(name="corridor fisheye", host=host, port=port, context=ctx,
                                            capabilities=[Capability.Time], server_listener=self)

    def on_subscribe(self, client, channel) -> None:
        """The scene to a client that subscribes to it (others get the same entities again)."""
        if channel.topic == contract.FOXGLOVE_SCENE:
            self.scene_channel.log(self.scene_message)

    def wants_pose(self, t_ns: int) -> bool:
        """A pose stamped ``t_ns`` is one of the sampled instants."""
        return t_ns % self.sample_period_ns == 0

    def wants_image(self, ros_topic: str) -> bool:
        """Some client subscribes to that image."""
        return self.images[ros_topic].has_sinks()

    def _path(self, name: str, t_ns: int, position: Vec3, quaternion_xyzw: Quat) -> None:
        sampler, channel = self.paths[name]
        if sampler.add(position, quaternion_xyzw) and channel.has_sinks():
            channel.log(sampler.message(t_ns), log_time=t_ns)

    def truth(self, t_ns: int, position: Vec3, quaternion_xyzw: Quat) -> None:
        """The true pose: frames, flown path, lateral deviation, server time."""
        self.server.broadcast_time(t_ns)
        self.truth_at[t_ns] = tuple(quaternion_xyzw)
        while len(self.truth_at) > TRUTH_MEMORY:
            self.truth_at.popitem(last=False)
        if self.tf.has_sinks():
            self.tf.log(vehicle_transforms(t_ns, position, quaternion_xyzw), log_time=t_ns)
        self._path(contract.FOXGLOVE_TRUTH_PATH, t_ns, position, quaternion_xyzw)
        lateral = self.errors[contract.FOXGLOVE_LATERAL_DEVIATION]
        if lateral.has_sinks():
            deviation = float(self.scene.lateral_deviation(np.asarray(position[:2], dtype=float)))
            lateral.log({"value": deviation}, log_time=t_ns)

    def estimate(self, t_ns: int, position: Vec3, quaternion_xyzw: Quat) -> None:
        """The odometry's estimate: the prefixed frame tree and its path."""
        if self.tf.has_sinks():
            self.tf.log(vehicle_transforms(t_ns, position, quaternion_xyzw, contract.ODOM_TREE_PREFIX), log_time=t_ns)
        self._path(contract.FOXGLOVE_ODOM_PATH, t_ns, position, quaternion_xyzw)

    def setpoint(self, t_ns: int, position: Vec3, quaternion_xyzw: Quat) -> None:
        self.setpoint_channel.log(PoseInFrame(timestamp=timestamp(t_ns), frame_id=WORLD_FRAME,
                                              pose=pose(position, quaternion_xyzw)), log_time=t_ns)
        self._path(contract.FOXGLOVE_SETPOINT_PATH, t_ns, position, quaternion_xyzw)

    def image(self, ros_topic: str, t_ns: int, frame_id: str, pixels: np.ndarray) -> None:
        self.images[ros_topic].log(jpeg(t_ns, frame_id, pixels, self.jpeg_quality), log_time=t_ns)

    def vision_status(self, t_ns: int, accepted: bool, message: str) -> None:
        self.status.log(Log(timestamp=timestamp(t_ns), level=LogLevel.Info if accepted else LogLevel.Warning,
                            message=message, name="vp_attitude"), log_time=t_ns)

    def vision_pose(self, t_ns: int, q_cam_world: Quat) -> None:
        """The attitude error of an accepted estimate, if the truth at its stamp was sampled."""
        truth = self.truth_at.get(t_ns)
        if truth is not None:
            self.errors[contract.FOXGLOVE_ATTITUDE_ERROR].log({"value": attitude_error_deg(q_cam_world, truth)},
                                                              log_time=t_ns)

    def close(self) -> None:
        self.server.stop()
