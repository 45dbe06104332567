"""Corridor setpoints from the vanishing-point attitude (seed §4, eqs. 4.1 and 4.2).

Pure Python/numpy: no ROS. The planner keeps a cumulative position setpoint and, at
every vision instant, advances it by one step along the current corridor axis.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

import numpy as np


class Phase(Enum):
    """Where the mission stands."""

    FIRST_CORRIDOR = "first_corridor"
    LAST_CORRIDOR = "last_corridor"
    COMPLETE = "complete"


@dataclass(frozen=True)
class PlannerParams:
    """Planner settings (defaults in config/planner_node.yaml)."""

    step_m: float            # s of eq. 4.2: advance per vision update, metres
    altitude_m: float        # held altitude z*, metres
    turn_distance_m: float   # front range below which the turn is taken, metres
    stop_distance_m: float   # front range below which the mission ends (last corridor), metres
    turn: str | None         # 'left' | 'right' | None, from the scene file
    turn_offset_m: float     # distance from the end wall to the next corridor's centre line (half the width)
    align_deg: float         # after the turn, advance (and trust the front range) once the yaw is this close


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


def corridor_rotation(R_world_base: np.ndarray, R_base_cam: np.ndarray, R_cam_world_est: np.ndarray) -> np.ndarray:
    """R_world_corridor = R_world_base · R_base_cam · R_cam_world (eq. 4.1)."""
    return R_world_base @ R_base_cam @ R_cam_world_est


def advance_step(R_world_corridor: np.ndarray, axis: np.ndarray, step_m: float) -> np.ndarray:
    """Δ = R_world_corridor · (s · axis) with z* frozen at 0 (eq. 4.2 and the seed's remark on z*)."""
    delta = R_world_corridor @ (step_m * axis)
    delta[2] = 0.0
    return delta


@dataclass
class CorridorPlanner:
    """Cumulative corridor setpoints; the turn and the stop come from the front range sensor."""

    params: PlannerParams
    setpoint: np.ndarray | None = None
    yaw: float = 0.0
    phase: Phase | None = None
    R_world_corridor: np.ndarray | None = None
    aligned: bool = True
    counters: PlannerCounters = field(default_factory=PlannerCounters)
    turn_position: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.phase is None:
            self.phase = Phase.FIRST_CORRIDOR if self.params.turn else Phase.LAST_CORRIDOR

    def corridor_axis(self) -> np.ndarray:
        """The advance axis in the corridor frame: x first, then ±y after the turn."""
        if self.phase is Phase.FIRST_CORRIDOR or self.params.turn is None:
            return np.array([1.0, 0.0, 0.0])
        return self.corridor_axis_after_turn()

    def corridor_axis_after_turn(self) -> np.ndarray:
        """+y for a left turn, -y for a right one (corridor frame)."""
        return np.array([0.0, 1.0 if self.params.turn == "left" else -1.0, 0.0])

    def advance_setpoint(
        self,
        position: np.ndarray,
        R_world_base: np.ndarray,
        R_base_cam: np.ndarray,
        R_cam_world_est: np.ndarray | None,
        range_front: float,
    ) -> Setpoint:
        """One vision update: the new setpoint (eqs. 4.1, 4.2).

        `R_cam_world_est` is None for a rejected frame: the last accepted corridor rotation is
        reused (the seed's fallback); before any accepted frame the vehicle holds.
        """
        c = self.counters
        c.updates += 1
        heading = float(np.arctan2(R_world_base[1, 0], R_world_base[0, 0]))
        if self.setpoint is None:
            self.setpoint = np.array([position[0], position[1], self.params.altitude_m])
            self.yaw = heading
        if R_cam_world_est is not None:
            c.accepted += 1
            self.R_world_corridor = corridor_rotation(R_world_base, R_base_cam, R_cam_world_est)
        elif self.R_world_corridor is not None:
            c.fallbacks += 1
        if self.phase is Phase.COMPLETE:
            return self._current()
        if self.R_world_corridor is None:
            c.held_without_vision += 1
            return self._current()

        if self.phase is Phase.FIRST_CORRIDOR and range_front < self.params.turn_distance_m:
            self._take_turn(position, range_front)
            return self._current()
        if not self.aligned:
            if abs(np.angle(np.exp(1j * (heading - self.yaw)))) > np.radians(self.params.align_deg):
                return self._current()
            self.aligned = True
        if self.phase is Phase.LAST_CORRIDOR and range_front < self.params.stop_distance_m:
            self.phase = Phase.COMPLETE
            self.setpoint = np.array([position[0], position[1], self.params.altitude_m])
            return self._current()

        axis_world = self.R_world_corridor @ self.corridor_axis()
        self.yaw = float(np.arctan2(axis_world[1], axis_world[0]))
        self.setpoint = self.setpoint + advance_step(self.R_world_corridor, self.corridor_axis(), self.params.step_m)
        self.setpoint[2] = self.params.altitude_m
        return self._current()

    def _take_turn(self, position: np.ndarray, range_front: float) -> None:
        """Put the setpoint on the next corridor's centre line, turn the yaw by 90 deg and switch axis
        (seed §5.3). The advance along the new axis waits until the vehicle faces it: the corner is
        not cut, and the front range looks down the new corridor before it can end the mission."""
        forward = advance_step(self.R_world_corridor, np.array([1.0, 0.0, 0.0]), 1.0)
        forward /= np.linalg.norm(forward)
        along = float(forward @ (position - self.setpoint)) + range_front - self.params.turn_offset_m
        self.setpoint = self.setpoint + along * forward
        turned = self.R_world_corridor @ self.corridor_axis_after_turn()
        self.yaw = float(np.arctan2(turned[1], turned[0]))
        self.turn_position = np.asarray(position, dtype=float).copy()
        self.phase = Phase.LAST_CORRIDOR
        self.aligned = False

    def _current(self) -> Setpoint:
        return Setpoint(self.setpoint.copy(), self.yaw)
