"""The wire contract's names, in one place (pure Python, no ROS): topics, the QoS
depth, diagnostic status names, and stamp arithmetic. docs/INTERFACES.md is their
description; this module is their value."""
from __future__ import annotations

import struct

CLOCK = "/clock"
ODOM = "/odom"
GROUND_TRUTH = "/ground_truth/odom"
RANGE_FRONT = "/range/front"
IMU = "/imu/data"
FLOW = "/flow/velocity"
RANGE_DOWN = "/range/down"
IMAGE = "/fisheye/image_raw"
CAMERA_INFO = "/fisheye/camera_info"
VP_POSE = "/vp_attitude/pose"
VP_POSE_COV = "/vp_attitude/pose_cov"
VP_STATUS = "/vp_attitude/status"
VP_DEBUG_IMAGE = "/vp_attitude/debug_image"
VP_CORRIDOR = "/vp_attitude/corridor"
NAV_CORRIDOR = "/navigation/corridor"
"""The fused navigation's own corridor pose, packed as VP_CORRIDOR (docs/INTERFACES.md)."""
SETPOINT = "/setpoint"
DIAGNOSTICS = "/diagnostics"
SCENE_MARKERS = "/scene/markers"
"""visualization_msgs/MarkerArray of the scene in bags: the one transient-local topic."""

# Channels of the live Foxglove view (a WebSocket, not ROS topics; docs/INTERFACES.md,
# "Scene markers in bags and the live view").
FOXGLOVE_SCENE = "/scene"
FOXGLOVE_TF = "/tf"
FOXGLOVE_IMAGES = {IMAGE: IMAGE + "/compressed", VP_DEBUG_IMAGE: VP_DEBUG_IMAGE + "/compressed"}
FOXGLOVE_SETPOINT_PATH = "/setpoint/path"
FOXGLOVE_TRUTH_PATH = "/ground_truth/path"
FOXGLOVE_ODOM_PATH = "/odom/path"
FOXGLOVE_ATTITUDE_ERROR = "/errors/attitude"
FOXGLOVE_LATERAL_DEVIATION = "/errors/lateral"
ODOM_TREE_PREFIX = "odom_"

QOS_DEPTH = 100
"""Every contract topic: reliable, volatile, keep last QOS_DEPTH (a vision period of
100 Hz odometry fits in one queue)."""

SIMULATOR_STATUS = "dynamics_node: simulator"
RENDER_STATUS = "render_node: frame"
PLANNER_STATUS = "planner_node: mission"
VISION_FRAME_STATUS = "vp_attitude_node: frame"
VISION_COUNTERS_STATUS = "vp_attitude_node: counters"
VISION_CORRIDOR_STATUS = "vp_attitude_node: corridor"

CORRIDOR_FRAMES = {"corridor_+x": (0, 1.0), "corridor_-x": (0, -1.0), "corridor_+y": (1, 1.0), "corridor_-y": (1, -1.0)}
"""/vp_attitude/corridor's header.frame_id: the world axis (0 x, 1 y) and sign of the corridor
frame's x (docs/INTERFACES.md, "Corridor pose")."""
CORRIDOR_END, CORRIDOR_LATERAL, CORRIDOR_HEIGHT = 0, 7, 14
CORRIDOR_OPENING, CORRIDOR_OPENING_SIDE, CORRIDOR_WIDTH = 21, 28, 35
"""/vp_attitude/corridor: the covariance index holding each quantity's variance (-1: unseen)."""

NS_PER_S = 1_000_000_000


def to_ns(sec: int, nanosec: int) -> int:
    """builtin_interfaces/Time fields as integer nanoseconds."""
    return sec * NS_PER_S + nanosec


def from_ns(t_ns: int) -> tuple[int, int]:
    """Integer nanoseconds as builtin_interfaces/Time (sec, nanosec)."""
    return t_ns // NS_PER_S, t_ns % NS_PER_S


def period_ns(period_s: float) -> int:
    """A period in seconds as integer nanoseconds (vision instants are t_k = k * period_ns)."""
    return round(period_s * 1e9)


def cdr_stamp_ns(data: bytes | memoryview) -> int:
    """The leading builtin_interfaces/Time of a little-endian CDR message, in ns.

    Every contract message starts with one: std_msgs/Header.stamp, or Clock.clock.
    """
    sec, nanosec = struct.unpack_from("<iI", data, 4)
    return to_ns(sec, nanosec)
