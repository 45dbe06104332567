"""The planner core's records (no ROS): its phase, settings, a frame's corridor pose, the setpoint
and the counters it reports on /diagnostics."""
from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

import numpy as np


class Phase(Enum):
    """Where the mission stands."""

    FIRST_CORRIDOR = "first_corridor"
    LAST_CORRIDOR = "last_corridor"
    COMPLETE = "complete"
    LANDING = "landing"  # the vision-loss failsafe (safety.py): the planner core never enters it


@dataclass(frozen=True)
class PlannerParams:
    """Planner settings (defaults in config/planner_node.yaml)."""

    step_m: float            # s of eq. 4.2: advance per vision update, metres
    altitude_m: float        # held altitude z*, metres
    turn_distance_m: float   # front range below which the turn is taken, metres
    stop_distance_m: float   # front range below which the mission ends (last corridor), metres
    turn: str | None         # 'left' | 'right' | None, from the scene file
    turn_offset_m: float     # distance from the end wall to the next corridor's centre line (half the width)
    turn_yaw_within_m: float  # the yaw at the turn is commanded once the vehicle is this near the turn point
    align_deg: float         # after the turn, advance (and trust the front range) once the yaw is this close
    heading_source: str      # 'vision' (eq. 4.1) | 'odometry' (the odometry frame's own axes)
    lateral_source: str      # 'vision' (centre line from the corridor pose) | 'odometry' (no lateral correction)
    turn_trigger: str        # 'vision' (end-wall distance of the corridor pose) | 'range' (front range sensor)
    centre_jump_m: float     # a corridor pose moving the known centre line by more than this is an outlier
    drift_lead: float        # vision updates ahead the measured centre line is carried along its drift
    end_wall_range_m: float  # an end wall sighted farther than this places it but counts no sighting
    centre_first_m: float    # a corridor's first advance waits until the vehicle is this near its centre line
    centre_first_holds: int  # for at most this many vision updates
    from_map: bool = False   # the corridor poses are the fused navigation's own, from its map: the centre line
    # moves with its estimate (no drift in the odometry frame), and an end wall the map lacks is none


@dataclass(frozen=True)
class CorridorFix:
    """One frame's corridor pose (vp_attitude): metres, None where unseen."""

    along: np.ndarray        # C's x, the corridor axis it was measured along, in the building's frame
    lateral_m: float | None  # camera's offset from the centre line, + to the left of `along`
    end_m: float | None      # distance ahead to the end wall
    camera_offset: np.ndarray  # camera minus base_link position, odometry frame (the pose is the camera's)
    width_m: float | None = None  # the corridor's width the vision tracks


@dataclass(frozen=True)
class Setpoint:
    """Position target in world and yaw target, radians."""

    position: np.ndarray
    yaw: float


@dataclass
class PlannerCounters:
    """What happened so far (reported on /diagnostics)."""

    updates: int = 0
    accepted: int = 0
    fallbacks: int = 0
    held_without_vision: int = 0
    corridor_fixes: int = 0        # frames whose corridor pose placed the centre line or the end wall
    corridor_dead_reckoned: int = 0  # frames that reused the last corridor pose (none usable)
    corridor_outliers: int = 0     # corridor poses whose centre line jumped by more than centre_jump_m
    holds_centring: int = 0       # updates a corridor's first advance waited for the vehicle on its centre line
