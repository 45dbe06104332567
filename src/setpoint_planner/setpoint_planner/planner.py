"""Corridor setpoints from the vanishing-point attitude (seed §4, eqs. 4.1 and 4.2).

Pure Python/numpy: no ROS. The planner keeps a cumulative position setpoint and, at
every vision instant, advances it by one step along the current corridor axis. The
heading comes from the vision (eq. 4.1) or from the odometry frame's own axes; the lateral
setpoint is pulled to the centre line the vision's corridor pose places in the odometry
frame (or left to drift, as in the seed); the turn and the stop (§5.3) come from the
vision's end-wall distance or from the front range sensor. Between corridor poses the
end wall stays where the last one put it in the odometry frame, and the centre line moves
on at the drift the last two showed (dead reckoning).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .records import CorridorFix, Phase, PlannerCounters, PlannerParams, Setpoint

__all__ = ["CorridorFix", "CorridorPlanner", "Phase", "PlannerParams", "Setpoint", "advance_step",
           "corridor_rotation"]


def corridor_rotation(R_world_base: np.ndarray, R_base_cam: np.ndarray, R_cam_world_est: np.ndarray) -> np.ndarray:
    """R_world_corridor = R_world_base · R_base_cam · R_cam_world (eq. 4.1)."""
    return R_world_base @ R_base_cam @ R_cam_world_est


def advance_step(R_world_corridor: np.ndarray, axis: np.ndarray, step_m: float) -> np.ndarray:
    """Δ = R_world_corridor · (s · axis) with z* frozen at 0 (eq. 4.2 and the seed's remark on z*)."""
    delta = R_world_corridor @ (step_m * axis)
    delta[2] = 0.0
    return delta


FIRST_AXIS = np.array([1.0, 0.0, 0.0])
"""The first corridor's axis in the corridor frame (C's x)."""

END_WALL_SIGHTINGS = 2
"""Corridor poses with an end wall (in this corridor) nearer than `end_wall_range_m` before the
turn or the stop may come from it; the latest pose places it. A real end wall is seen again as the
vehicle nears it (at 320x240, at least twice in the 6 m before the stop); a table or bench across
the corridor, picked once far ahead, is not, and would otherwise take the turn where it stood."""

OUTLIERS_TO_REANCHOR = 3
"""Consecutive centre-line outliers after which the corridor poses are believed again (the
centre line they jumped from was the wrong one)."""


@dataclass
class CorridorPlanner:
    """Cumulative corridor setpoints, the turn and the stop."""

    params: PlannerParams
    setpoint: np.ndarray | None = None
    yaw: float = 0.0                   # the heading to face (after the turn decision: the new corridor's)
    yaw_held: float | None = None      # the heading commanded instead until the vehicle stops at the turn point
    phase: Phase | None = None
    R_world_corridor: np.ndarray | None = None
    aligned: bool = True
    counters: PlannerCounters = field(default_factory=PlannerCounters)
    turn_position: np.ndarray | None = None
    centre_line: np.ndarray | None = None  # a point (x, y, z) of the current corridor's centre line, odometry frame
    end_wall: np.ndarray | None = None     # a point of its end wall, odometry frame
    end_sightings: int = 0             # corridor poses that placed the end wall (this corridor)
    centre_measured: bool = False      # the centre line came from a corridor pose (not the turn's setpoint)
    centre_drift: float = 0.0          # its motion along the left axis per vision update (the odometry's drift), m
    centre_update: int = 0             # counters.updates when it was last measured
    outliers_in_row: int = 0
    centred: bool = False              # the vehicle reached this corridor's centre line (its first advance is made)
    centre_holds: int = 0              # vision updates this corridor waited for it
    centre_holds_measured: int = 0     # of them, those with its centre line measured

    def __post_init__(self) -> None:
        if self.phase is None:
            self.phase = Phase.FIRST_CORRIDOR if self.params.turn else Phase.LAST_CORRIDOR

    def corridor_axis(self) -> np.ndarray:
        """The advance axis in the corridor frame: x first, then ±y after the turn."""
        if self.phase is Phase.FIRST_CORRIDOR or self.params.turn is None:
            return FIRST_AXIS.copy()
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
        corridor: CorridorFix | None = None,
    ) -> Setpoint:
        """One vision update: the new setpoint (eqs. 4.1, 4.2).

        `R_cam_world_est` is None for a rejected frame: the last accepted corridor rotation is
        reused (the seed's fallback); before any accepted frame the vehicle holds. `corridor`:
        this frame's corridor pose, if any.
        """
        c = self.counters
        c.updates += 1
        heading = float(np.arctan2(R_world_base[1, 0], R_world_base[0, 0]))
        if self.setpoint is None:
            self.setpoint = np.array([position[0], position[1], self.params.altitude_m])
            self.yaw = heading
        self._update_heading(R_world_base, R_base_cam, R_cam_world_est)
        if self.phase is Phase.COMPLETE:
            return self._current()
        if self.R_world_corridor is None:
            c.held_without_vision += 1
            return self._current()
        self.aligned = self.aligned or abs(np.angle(np.exp(1j * (heading - self.yaw)))) <= np.radians(
            self.params.align_deg)
        self._place_corridor(position, corridor)
        ahead = self._distance_ahead(position, range_front)

        if self.phase is Phase.FIRST_CORRIDOR and ahead < self.params.turn_distance_m:
            self._take_turn(position, ahead)
            return self._current()
        if not self.aligned:
            self._centre()  # the hold at the turn follows the new corridor's centre line once seen
            self._yaw_at_turn_point(position)
            return self._current()
        if self._waits_on_centre_line(position):
            return self._current()
        if self.phase is Phase.LAST_CORRIDOR and ahead < self.params.stop_distance_m:
            self.phase = Phase.COMPLETE
            self.setpoint = np.array([position[0], position[1], self.params.altitude_m])
            self._centre()
            return self._current()

        axis_world = self.R_world_corridor @ self.corridor_axis()
        self.yaw = float(np.arctan2(axis_world[1], axis_world[0]))
        self.setpoint = self.setpoint + advance_step(self.R_world_corridor, self.corridor_axis(), self.params.step_m)
        self.setpoint[2] = self.params.altitude_m
        self._centre()
        return self._current()

    def _centre(self) -> None:
        """With lateral_source 'vision': the setpoint onto the centre line (its lateral part). A measured
        line is carried along the drift its last two poses showed (the odometry's drift moves it in the
        odometry frame), drift_lead vision updates past its pose: the setpoint holds for a whole update
        while the odometry keeps drifting, but the drift's lag-1 correlation is only 0.2-0.6 (mems) and
        each pose's error enters the drift twice. Missed poses carry it no further. The fused
        navigation's centre line does not drift in its frame: its map moves with its estimate, and the
        flight computer carries the setpoint along (params.from_map)."""
        if self.params.lateral_source == "vision" and self.centre_line is not None:
            lateral = self.axes()[1]
            centre = self.centre_line + self.centre_drift * self.params.drift_lead * lateral
            self.setpoint -= float(lateral @ (self.setpoint - centre)) * lateral

    def _waits_on_centre_line(self, position: np.ndarray) -> bool:
        """With lateral_source 'vision': True while a corridor's first advance (at the start; after
        the turn, once facing the new corridor) waits, the setpoint on its centre line, for the
        vehicle to come within centre_first_m of it as a corridor pose placed it: for
        centre_first_holds vision updates at most once the line is measured (the first after the
        turn often comes two updates after the vehicle faces the corridor), as many if it never is.
        In the junction the vehicle is on the first corridor's centre line whatever its offset from
        the new one: moving off along the new one from there cuts the corner by that offset. At the
        start it waits for the vision's first centre line instead of accelerating away on the
        inertial estimate alone."""
        if self.centred or self.params.lateral_source != "vision":
            return False
        self._centre()
        offset = abs(float(self.axes()[1] @ (position - self.centre_line))) if self.centre_measured else math.inf
        self.centre_holds += 1
        self.centre_holds_measured += self.centre_measured
        waited = self.centre_holds_measured if self.centre_measured else self.centre_holds
        if offset <= self.params.centre_first_m or waited > self.params.centre_first_holds:
            self.centred = True
            return False
        self.counters.holds_centring += 1
        return True

    def _update_heading(self, R_world_base, R_base_cam, R_cam_world_est) -> None:
        """R_world_corridor: eq. 4.1 from an accepted frame (kept through rejected ones), or the
        odometry frame's own axes with heading_source 'odometry'."""
        if self.params.heading_source == "odometry":
            self.counters.accepted += R_cam_world_est is not None
            self.R_world_corridor = np.eye(3)
        elif R_cam_world_est is not None:
            self.counters.accepted += 1
            self.R_world_corridor = corridor_rotation(R_world_base, R_base_cam, R_cam_world_est)
        elif self.R_world_corridor is not None:
            self.counters.fallbacks += 1

    def axes(self, axis: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Forward and left axes in the odometry frame, horizontal, unit, of the corridor along `axis`
        (corridor frame; default the current corridor's)."""
        forward = advance_step(self.R_world_corridor, self.corridor_axis() if axis is None else axis, 1.0)
        forward /= np.linalg.norm(forward)
        return forward, np.array([-forward[1], forward[0], 0.0])

    def _place_corridor(self, position: np.ndarray, fix: CorridorFix | None) -> None:
        """Centre line and end wall in the odometry frame from a corridor pose measured along the
        current corridor axis; otherwise they stay where the last one put them. The end wall only
        once the vehicle faces the corridor: in mid-turn, lines across the new corridor seen
        obliquely (a doorway, a column's foot) can pass for it."""
        if fix is not None and not self.aligned and np.allclose(fix.along, FIRST_AXIS):
            self._place_turn(position, fix)
            return
        usable = fix is not None and np.allclose(fix.along, self.corridor_axis()) and (
            fix.lateral_m is not None or fix.end_m is not None)
        if not usable:
            self.counters.corridor_dead_reckoned += self.centre_line is not None or self.end_wall is not None
            return
        self.counters.corridor_fixes += 1
        forward, left = self.axes()
        camera = position + fix.camera_offset
        if fix.lateral_m is not None:
            centre = camera - fix.lateral_m * left
            jump = self.centre_measured and abs(float(left @ (centre - self.centre_line))) > self.params.centre_jump_m
            self.outliers_in_row = self.outliers_in_row + 1 if jump else 0
            if jump and self.outliers_in_row < OUTLIERS_TO_REANCHOR:
                self.counters.corridor_outliers += 1
            else:
                if self.centre_measured and not jump and not self.params.from_map:
                    moved = float(left @ (centre - self.centre_line))
                    self.centre_drift = moved / (self.counters.updates - self.centre_update)
                self.centre_line, self.centre_measured, self.outliers_in_row = centre, True, 0
                self.centre_update = self.counters.updates
        if fix.end_m is not None and self.aligned:
            self.end_wall = camera + fix.end_m * forward
            self.end_sightings += fix.end_m <= self.params.end_wall_range_m
        elif fix.end_m is None and self.params.from_map:
            self.end_wall, self.end_sightings = None, 0  # the map dropped it

    def _place_turn(self, position: np.ndarray, fix: CorridorFix) -> None:
        """While the vehicle yaws at the turn and still faces the first corridor: its corridor pose
        re-places the held turn point, on the first corridor's centre line and turn_offset_m before
        its end wall (seed §5.3), against the odometry's drift during the yaw. Until the new
        corridor's own pose is seen, its centre line passes through that point."""
        if fix.lateral_m is None and fix.end_m is None:
            self.counters.corridor_dead_reckoned += 1
            return
        self.counters.corridor_fixes += 1
        forward, left = self.axes(FIRST_AXIS)
        camera = position + fix.camera_offset
        if fix.lateral_m is not None:
            self.setpoint -= float(left @ (self.setpoint - camera) + fix.lateral_m) * left
        if fix.end_m is not None:
            self.setpoint += float(forward @ (camera - self.setpoint) + fix.end_m - self.params.turn_offset_m) * forward
        if not self.centre_measured:
            self.centre_line = self.setpoint.copy()

    def _yaw_at_turn_point(self, position: np.ndarray) -> None:
        """The yaw to the new corridor is commanded once the vehicle is within turn_yaw_within_m of
        the turn point: braking while it yaws tilts the braking thrust across the corridor (the tilt
        demands lag the turning frame {V}, eq. C.6), which slid the vehicle 5 cm sideways."""
        if self.yaw_held is not None and np.hypot(*(position - self.setpoint)[:2]) <= self.params.turn_yaw_within_m:
            self.yaw_held = None

    def _distance_ahead(self, position: np.ndarray, range_front: float) -> float:
        """To the end wall: the front range, or the vision's end wall (inf before END_WALL_SIGHTINGS)."""
        if self.params.turn_trigger == "range":
            return range_front
        if self.end_wall is None or self.end_sightings < END_WALL_SIGHTINGS:
            return math.inf
        return float(self.axes()[0] @ (self.end_wall - position))

    def _take_turn(self, position: np.ndarray, ahead: float) -> None:
        """Put the setpoint on the next corridor's centre line, turn the yaw by 90 deg once the vehicle
        holds there and switch axis (seed §5.3). The advance along the new axis waits until the
        vehicle faces it: the corner is not cut, and the front range looks down the new corridor
        before it can end the mission."""
        forward = self.axes()[0]
        along = float(forward @ (position - self.setpoint)) + ahead - self.params.turn_offset_m
        self.setpoint = self.setpoint + along * forward
        turned = self.R_world_corridor @ self.corridor_axis_after_turn()
        self.yaw_held = self.yaw
        self.yaw = float(np.arctan2(turned[1], turned[0]))
        self.turn_position = np.asarray(position, dtype=float).copy()
        self.phase = Phase.LAST_CORRIDOR
        self.aligned = False
        self.end_wall, self.end_sightings = None, 0
        self.centre_line = self.setpoint.copy()
        self.centre_measured, self.centre_drift = False, 0.0
        self.centred, self.centre_holds, self.centre_holds_measured = False, 0, 0
        self._yaw_at_turn_point(position)

    def _current(self) -> Setpoint:
        return Setpoint(self.setpoint.copy(), self.yaw if self.yaw_held is None else self.yaw_held)
