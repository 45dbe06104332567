"""Which /setpoint the simulator accepts (pure): a world-frame position and a yaw-only
orientation, finite, inside the height band and near the vehicle (the planner's setpoint, seed §4)."""
from __future__ import annotations

import math

from fisheye_camera.mount import WORLD_FRAME

YAW_ONLY_TOL = 1e-3
UNIT_TOL = 1e-3


def setpoint_problem(frame_id: str, position, orientation, vehicle_position, max_distance: float,
                     z_range) -> str | None:
    """Why a setpoint (position x, y, z; quaternion x, y, z, w) is unusable; None if it is fine."""
    if frame_id != WORLD_FRAME:
        return f"frame_id '{frame_id}' is not '{WORLD_FRAME}'"
    if not all(math.isfinite(v) for v in (*position, *orientation)):
        return "non-finite value"
    qx, qy, qz, qw = orientation
    norm = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw)
    if abs(norm - 1.0) > UNIT_TOL:
        return f"orientation is not a unit quaternion (norm {norm:.4f})"
    if abs(qx) > YAW_ONLY_TOL or abs(qy) > YAW_ONLY_TOL:
        return "orientation is not yaw-only"
    if not z_range[0] <= position[2] <= z_range[1]:
        return f"z {position[2]:.2f} m outside [{z_range[0]}, {z_range[1]}] m"
    dist = math.dist(position, vehicle_position)
    if dist > max_distance:
        return f"{dist:.2f} m from the vehicle (max {max_distance} m)"
    return None


def yaw_of(orientation) -> float:
    """The yaw of a yaw-only quaternion (x, y, z, w), rad."""
    return 2.0 * math.atan2(orientation[2], orientation[3])
