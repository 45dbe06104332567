"""The vision's messages as the fused navigation's measurements, and the sensors' messages as
its period samples (no ROS).

Each function takes any object with the message's fields, an rclpy message or a rosbags one,
so dynamics_node online and the replay tool on a bag build the very same floats.
"""
from __future__ import annotations

import math

import numpy as np

from fisheye_camera import contract
from fisheye_camera.messages import stamp_ns
from fisheye_camera.mount import R_BASE_CAM

from .imu import PeriodSample
from .measurements import VisionAttitude, VisionCorridor
from .navigation import rotation_of


def stamp_of(msg) -> int:
    """A message's header stamp as integer nanoseconds."""
    return stamp_ns(msg.header.stamp)


def vision_attitude(msg, R_base_cam: np.ndarray = R_BASE_CAM) -> VisionAttitude:
    """/vp_attitude/pose_cov: R_cam_world and its covariance about the camera's axes (rows and
    columns 3-5) -> R_world_base = R_cam_world^T R_cam_base, the covariance about the world's."""
    q = msg.pose.pose.orientation
    R_cam_world = np.array(rotation_of((q.w, q.x, q.y, q.z))).reshape(3, 3)
    R_world_cam = R_cam_world.T
    cov = np.asarray(msg.pose.covariance, dtype=float).reshape(6, 6)[3:, 3:]
    return VisionAttitude(stamp_of(msg), R_world_cam @ R_base_cam.T, R_world_cam @ cov @ R_world_cam.T)


def vision_corridor(msg) -> VisionCorridor | None:
    """/vp_attitude/corridor: the lateral offset and the end-wall distance with their variances
    (NaN where unseen); None for a frame id that names no corridor."""
    frame = contract.CORRIDOR_FRAMES.get(msg.header.frame_id)
    if frame is None:
        return None
    axis, sign = frame
    direction = (sign, 0.0) if axis == 0 else (0.0, sign)
    p, cov = msg.pose.pose.position, msg.pose.covariance
    lat_var, end_var = float(cov[contract.CORRIDOR_LATERAL]), float(cov[contract.CORRIDOR_END])
    return VisionCorridor(stamp_of(msg), msg.header.frame_id, direction,
                          float(p.y) if lat_var >= 0.0 else math.nan, lat_var,
                          float(p.x) if end_var >= 0.0 else math.nan, end_var)


def period_sample(imu, flow, rng) -> PeriodSample:
    """/imu/data, /flow/velocity and /range/down of one period -> its PeriodSample."""
    w, a, v = imu.angular_velocity, imu.linear_acceleration, flow.twist.twist.linear
    return PeriodSample(stamp_of(imu), (w.x, w.y, w.z), (a.x, a.y, a.z), (v.x, v.y), rng.range)
