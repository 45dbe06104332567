"""Safety rules around the corridor planner (pure Python/numpy: no ROS).

`SafePlanner.advance_setpoint` runs `CorridorPlanner.advance_setpoint` (seed §4, §5.3), then:

- the wall clamp: the setpoint stays `wall_margin_m` inside the side walls (the centre line the
  planner placed and the width /vp_attitude/corridor tracks) and before the end wall (any
  sighting, even one that the turn and the stop do not count yet: END_WALL_SIGHTINGS), in the
  odometry frame;
- the end-wall hold (`turn_trigger` vision): an end wall placed closer ahead of the vehicle than
  `turn_distance_m` (first corridor) or `stop_distance_m` (last corridor) with no turn or stop
  decision: the setpoint does not advance;
- the rejected-frame hold: the seed's fallback (the last accepted corridor rotation) advances for
  `max_fallbacks` rejected frames in a row; after that the setpoint holds;
- the vision-loss failsafe (when the planner uses the vision at all): no accepted frame for
  `vision_timeout_s` of sim time (since the first vision instant if none) starts the landing, for
  good: x, y and yaw held where the vehicle is, the setpoint's z lowered at `landing_rate_mps` to
  the floor.

A hold keeps the previous setpoint along the corridor, its lateral part still on the centre line
the vision measures (held whole, one flight on the inertial estimate drifted 0.27 m off the line
in a 17 s hold); a turn or stop decision of the planner is never held.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from setpoint_planner.planner import END_WALL_SIGHTINGS, CorridorFix, CorridorPlanner, Phase, Setpoint

FLOOR_Z = 0.0
"""The floor in the odometry frame (its z is the downward rangefinder's height)."""


@dataclass(frozen=True)
class SafetyParams:
    """Safety settings (defaults in config/planner_node.yaml)."""

    wall_margin_m: float     # the setpoint's least distance from a wall the vision placed, metres
    vision_timeout_s: float  # sim seconds without an accepted frame before the failsafe landing
    landing_rate_mps: float  # descent rate of the landing setpoint, m/s
    max_fallbacks: int       # rejected frames in a row that still advance on the last corridor rotation

    def __post_init__(self) -> None:
        if self.wall_margin_m < 0.0 or self.max_fallbacks < 0:
            raise ValueError("wall_margin_m and max_fallbacks must be >= 0")
        if not (self.vision_timeout_s > 0.0 and self.landing_rate_mps > 0.0):
            raise ValueError("vision_timeout_s and landing_rate_mps must be > 0")


@dataclass
class SafetyCounters:
    """What the safety rules did (reported on /diagnostics, summed up in summary.json)."""

    setpoints_clamped: int = 0  # updates whose setpoint the wall clamp moved
    holds_end_wall: int = 0     # updates held before an end wall with no turn or stop decision
    holds_rejected: int = 0     # updates held after max_fallbacks rejected frames in a row


@dataclass
class VisionFailsafe:
    """Lands once no frame was accepted for `timeout_s` of sim time; the landing is never undone."""

    timeout_s: float
    rate_mps: float
    start_s: float | None = None          # the first vision instant
    last_accepted_s: float | None = None
    landing_s: float | None = None        # when the landing began
    landing_from: Setpoint | None = None  # x, y and yaw held; z where the descent began

    def elapsed(self, t_s: float) -> float:
        """Sim seconds at t_s since the last accepted frame (since the first instant if none)."""
        if self.start_s is None:
            self.start_s = t_s
        return t_s - (self.start_s if self.last_accepted_s is None else self.last_accepted_s)

    def accept(self, t_s: float) -> None:
        if self.landing_s is None:
            self.last_accepted_s = t_s

    def due(self, t_s: float) -> bool:
        """Whether the vehicle is to land at t_s."""
        return self.landing_s is not None or self.elapsed(t_s) >= self.timeout_s

    def begin(self, t_s: float, position: np.ndarray, yaw: float) -> None:
        self.landing_s, self.landing_from = t_s, Setpoint(np.array(position, dtype=float), yaw)

    def setpoint(self, t_s: float) -> Setpoint:
        """The held point, its z lowered at `rate_mps` since the landing began, down to the floor."""
        position = self.landing_from.position.copy()
        position[2] = max(FLOOR_Z, position[2] - self.rate_mps * (t_s - self.landing_s))
        return Setpoint(position, self.landing_from.yaw)


@dataclass
class SafePlanner:
    """The planner's setpoints under the clamp, the holds and the failsafe (module docstring)."""

    planner: CorridorPlanner
    params: SafetyParams
    counters: SafetyCounters = field(default_factory=SafetyCounters)
    failsafe: VisionFailsafe = field(init=False)
    width_m: float | None = None      # the current corridor's width, as the vision tracks it
    rejected_in_row: int = 0
    holding: str | None = None        # the hold in force ('end wall', 'rejected'), if any
    clamping: bool = False            # the last setpoint was clamped
    events: list[str] = field(default_factory=list)  # this update's log lines

    def __post_init__(self) -> None:
        self.failsafe = VisionFailsafe(self.params.vision_timeout_s, self.params.landing_rate_mps)

    @property
    def uses_vision(self) -> bool:
        """The failsafe guards a flight that depends on the vision: heading, centre line or turn."""
        p = self.planner.params
        return "vision" in (p.heading_source, p.lateral_source, p.turn_trigger)

    @property
    def phase(self) -> Phase:
        return Phase.LANDING if self.failsafe.landing_s is not None else self.planner.phase

    def advance_setpoint(self, t_s: float, position: np.ndarray, R_world_base: np.ndarray, R_base_cam: np.ndarray,
                         R_cam_world_est: np.ndarray | None, range_front: float,
                         corridor: CorridorFix | None = None) -> Setpoint:
        """One vision instant at sim time t_s (the arguments of CorridorPlanner.advance_setpoint)."""
        self.events = []
        if self.uses_vision:
            if R_cam_world_est is not None:
                self.failsafe.accept(t_s)
            if self.failsafe.due(t_s):
                return self._land(t_s, position, R_world_base)
        pl = self.planner
        before = None if pl.setpoint is None else pl.setpoint.copy()
        phase, fallbacks = pl.phase, pl.counters.fallbacks
        sp = pl.advance_setpoint(position, R_world_base, R_base_cam, R_cam_world_est, range_front, corridor)
        if pl.counters.fallbacks > fallbacks:
            self.rejected_in_row += 1
        elif R_cam_world_est is not None:
            self.rejected_in_row = 0
        self._track_width(corridor, phase)
        advancing = before is not None and pl.phase is phase and phase is not Phase.COMPLETE and pl.aligned
        if advancing and self._hold(position):
            left = pl.axes()[1]
            pl.setpoint = before + float(left @ (pl.setpoint - before)) * left
        elif not advancing:
            self.holding = None
        pl.setpoint = self._clamp(pl.setpoint)
        return Setpoint(pl.setpoint.copy(), sp.yaw)

    def _land(self, t_s: float, position: np.ndarray, R_world_base: np.ndarray) -> Setpoint:
        fs = self.failsafe
        if fs.landing_s is None:
            heading = math.atan2(R_world_base[1, 0], R_world_base[0, 0])
            fs.begin(t_s, self._clamp(np.asarray(position, dtype=float)), heading)
            self.events.append(
                f"vision lost: no accepted frame for {fs.elapsed(t_s):.1f} s (vision_timeout_s "
                f"{fs.timeout_s} s); failsafe landing from z {position[2]:.2f} m at {fs.rate_mps} m/s")
        return fs.setpoint(t_s)

    def _track_width(self, fix: CorridorFix | None, phase_before: Phase) -> None:
        """The width of the corridor the vehicle faces; a new corridor starts unknown."""
        pl = self.planner
        if pl.phase is not phase_before:
            self.width_m = None
        elif (fix is not None and fix.width_m is not None and fix.width_m > 0.0 and pl.aligned
              and np.allclose(fix.along, pl.corridor_axis())):
            self.width_m = fix.width_m

    def _hold(self, position: np.ndarray) -> bool:
        """Whether this update's advance is undone (counted; logged as a hold begins)."""
        pl, p = self.planner, self.planner.params
        kind = reason = None
        if self.rejected_in_row > self.params.max_fallbacks:
            self.counters.holds_rejected += 1
            kind, reason = "rejected", (f"{self.rejected_in_row} rejected frames in a row (max_fallbacks "
                                        f"{self.params.max_fallbacks})")
        elif p.turn_trigger == "vision" and pl.end_wall is not None:
            ahead = float(pl.axes()[0] @ (pl.end_wall - position))
            limit = p.turn_distance_m if pl.phase is Phase.FIRST_CORRIDOR else p.stop_distance_m
            if ahead < limit:
                self.counters.holds_end_wall += 1
                kind, reason = "end wall", (f"end wall {ahead:.2f} m ahead (under {limit} m), sighted "
                                            f"{pl.end_sightings} of the {END_WALL_SIGHTINGS} times a decision needs")
        if kind is not None and kind != self.holding:
            self.events.append(f"holding: {reason}")
        self.holding = kind
        return kind is not None

    def _clamp(self, setpoint: np.ndarray) -> np.ndarray:
        """`setpoint` at least wall_margin_m inside the walls the vision placed (counted if moved; logged as
        a clamp begins)."""
        pl, margin = self.planner, self.params.wall_margin_m
        if pl.R_world_corridor is None:
            return setpoint
        forward, left = pl.axes()
        out = np.array(setpoint, dtype=float)
        if pl.end_wall is not None:
            out -= max(0.0, margin - float(forward @ (pl.end_wall - out))) * forward
        if pl.centre_line is not None and self.width_m is not None:
            half = max(0.0, self.width_m / 2 - margin)
            offset = float(left @ (out - pl.centre_line))
            out -= (offset - min(max(offset, -half), half)) * left
        moved = float(np.linalg.norm(out - setpoint))
        if moved > 1e-9:
            self.counters.setpoints_clamped += 1
            if not self.clamping:
                self.events.append(f"setpoint clamped by {moved:.2f} m to wall_margin_m {margin} m inside the "
                                   "walls seen")
        self.clamping = moved > 1e-9
        return out
