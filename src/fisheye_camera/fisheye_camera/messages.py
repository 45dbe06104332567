"""Message fields as numbers (no rclpy): stamps as integer nanoseconds and images as arrays,
for rclpy messages and rosbags' decoded ones alike."""
from __future__ import annotations

import numpy as np

from .contract import from_ns, to_ns

CHANNELS = {"rgb8": 3, "bgr8": 3, "mono8": 1}


def stamp_ns(stamp) -> int:
    """builtin_interfaces/Time as integer nanoseconds."""
    return to_ns(stamp.sec, stamp.nanosec)


def set_stamp(stamp, t_ns: int) -> None:
    """Write integer nanoseconds into a builtin_interfaces/Time."""
    stamp.sec, stamp.nanosec = from_ns(t_ns)


def image_array(msg) -> np.ndarray:
    """sensor_msgs/Image (rgb8, bgr8 or mono8) as an (H, W, C) uint8 view, row padding removed.

    Raises ValueError on an unknown encoding or a buffer that does not match the header."""
    channels = CHANNELS.get(msg.encoding)
    if channels is None:
        raise ValueError(f"unsupported encoding {msg.encoding!r}")
    if msg.width <= 0 or msg.height <= 0 or msg.step < msg.width * channels:
        raise ValueError(f"bad image size {msg.width}x{msg.height}, step {msg.step}")
    if len(msg.data) < msg.step * msg.height:
        raise ValueError(f"image buffer of {len(msg.data)} bytes for step {msg.step} x {msg.height} rows")
    rows = np.frombuffer(bytes(msg.data) if isinstance(msg.data, list) else msg.data, np.uint8,
                         count=msg.step * msg.height).reshape(msg.height, msg.step)
    return rows[:, : msg.width * channels].reshape(msg.height, msg.width, channels)
