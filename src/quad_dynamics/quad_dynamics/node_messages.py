"""dynamics_node's state and sensor messages, built once and refilled (message types only, no rclpy).

/imu/data, /flow/velocity and /range/down carry each period's means (imu.PeriodSample) with
the variances of a mean of the period's samples (density^2 / period); /odom's covariances
are the navigation's own 6x6 blocks (docs/INTERFACES.md, "Odometry estimate and covariance").
"""
from __future__ import annotations

import numpy as np
from geometry_msgs.msg import PoseWithCovarianceStamped, TwistWithCovarianceStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, Range

from fisheye_camera import contract
from fisheye_camera.messages import set_stamp
from fisheye_camera.mount import BASE_FRAME

from .imu import PeriodSample
from .model import body_velocity, quaternion
from .params import InertialSensors
from .state import EULER, POSITION, RATES

FLOW_FRAME = "base_footprint"
"""REP-120's frame of the flow: base_link's yaw, level (the flow sensor's {V})."""


class SensorMessages:
    """The three sensor messages of a vehicle with these sensors, filled per period."""

    def __init__(self, spec: InertialSensors, period_s: float, range_limits: tuple[float, float, float]) -> None:
        """``range_limits``: the rangefinder's field of view (rad), minimum and maximum range (m)."""
        self.imu = Imu()
        self.imu.header.frame_id = BASE_FRAME
        self.imu.orientation_covariance[0] = -1.0  # no orientation (REP-145)
        g, a = spec.gyro_noise_density**2 / period_s, spec.accel_noise_density**2 / period_s
        for i in range(3):
            self.imu.angular_velocity_covariance[4 * i] = g
            self.imu.linear_acceleration_covariance[4 * i] = a
        self.flow = TwistWithCovarianceStamped()
        self.flow.header.frame_id = FLOW_FRAME
        f = spec.flow_noise_density**2 / period_s
        self.flow.twist.covariance[0] = self.flow.twist.covariance[7] = f
        fov, low, high = (float(v) for v in range_limits)
        self.range = Range(radiation_type=Range.INFRARED, field_of_view=fov, min_range=low, max_range=high)
        self.range.header.frame_id = BASE_FRAME

    def fill(self, s: PeriodSample) -> tuple[Imu, TwistWithCovarianceStamped, Range]:
        imu, flow, rng = self.imu, self.flow, self.range
        for msg in (imu, flow, rng):
            set_stamp(msg.header.stamp, s.t_ns)
        w, a = imu.angular_velocity, imu.linear_acceleration
        w.x, w.y, w.z = s.gyro
        a.x, a.y, a.z = s.accel
        v = flow.twist.twist.linear
        v.x, v.y = s.flow
        rng.range = float(s.slant)
        return imu, flow, rng


def fill_odometry(msg: Odometry, s, t_ns: int) -> Odometry:
    """Stamp, pose (world) and twist (base_link) of a state list (state.py)."""
    set_stamp(msg.header.stamp, t_ns)
    pose, twist = msg.pose.pose, msg.twist.twist
    pose.position.x, pose.position.y, pose.position.z = s[POSITION]
    o = pose.orientation
    o.x, o.y, o.z, o.w = quaternion(*s[EULER])
    v = body_velocity(s)
    twist.linear.x, twist.linear.y, twist.linear.z = float(v[0]), float(v[1]), float(v[2])
    twist.angular.x, twist.angular.y, twist.angular.z = s[RATES]
    return msg


def fill_covariances(odom: Odometry, pose: np.ndarray, twist: np.ndarray) -> None:
    """/odom's pose and twist covariances, 6x6 row-major."""
    odom.pose.covariance = pose.reshape(36).tolist()
    odom.twist.covariance = twist.reshape(36).tolist()


def corridor_message(t_ns: int, frame: str, pose: tuple[float, float, float, float],
                     height: tuple[float, float], width: tuple[float, float]) -> PoseWithCovarianceStamped:
    """The navigation's corridor pose, packed as /vp_attitude/corridor: ``pose`` (lateral offset,
    variance, end-wall distance, variance), the camera's height and the width (value, variance;
    NaN and -1: unseen); no opening."""
    msg = PoseWithCovarianceStamped()
    set_stamp(msg.header.stamp, t_ns)
    msg.header.frame_id = frame
    lateral, lateral_var, end, end_var = pose
    p, q = msg.pose.pose.position, msg.pose.pose.orientation
    p.x, p.y, p.z = float(end), float(lateral), float(height[0])
    q.x, q.y, q.z, q.w = float("nan"), 0.0, float(width[0]), 0.0
    cov = [0.0] * 36
    cov[contract.CORRIDOR_END], cov[contract.CORRIDOR_LATERAL] = float(end_var), float(lateral_var)
    cov[contract.CORRIDOR_HEIGHT], cov[contract.CORRIDOR_WIDTH] = float(height[1]), float(width[1])
    cov[contract.CORRIDOR_OPENING] = cov[contract.CORRIDOR_OPENING_SIDE] = -1.0
    msg.pose.covariance = cov
    return msg
