"""The simulator's schedule against the vision loop (seed §4: the image at t_k, its setpoint,
then the flight to t_{k+1}), pure and with an injected wall clock, so it is testable without ROS.

- Start-up gate: before t_0, wait for a /setpoint publisher (or ``startup_timeout_s``), then
  ``startup_settle_s`` for discovery.
- Lockstep: at every vision instant t_k = k * vision period, hold until an *accepted* setpoint
  stamped t_k arrives; a rejected one is counted and the hold goes on, until a valid answer or
  ``timeout_s`` (counted; the simulator goes on with the last setpoint).
- Free running (``lockstep`` false): sim time paced at ``real_time_factor`` x the wall clock.
- A defined end: after the planner's "mission complete" stamped t_k, step on to t_{k+1} and stop
  there for good; ``max_sim_ns`` > 0 also stops, and so do a crash and a landing.
"""
from __future__ import annotations

import enum
from collections.abc import Callable
from dataclasses import dataclass

STOP_MAX_SIM_TIME = "max_sim_time_s reached"
STOP_MISSION_COMPLETE = "mission complete"
STOP_CRASH = "crash"
STOP_LANDED = "landed"


class Phase(enum.Enum):
    STARTING = "starting"
    STEPPING = "stepping"
    HOLDING = "holding"
    STOPPED = "stopped"


class Event(enum.Enum):
    """What reaching a sim instant means for the caller."""

    NONE = "none"
    VISION_INSTANT = "vision instant"  # publish the status; in lockstep the hold has begun
    STOP = "stop"  # publish the status once more; no more stepping


@dataclass(frozen=True)
class Schedule:
    vision_ns: int
    lockstep: bool
    timeout_s: float
    startup_timeout_s: float
    startup_settle_s: float
    real_time_factor: float
    max_sim_ns: int  # 0: no limit


class Lockstep:
    """Decides when the simulator may step; ``clock()`` is wall time in seconds (monotonic)."""

    def __init__(self, schedule: Schedule, clock: Callable[[], float]):
        self.schedule = schedule
        self.clock = clock
        self.phase = Phase.STARTING
        self.hold_ns: int | None = None
        self.stop_ns: int | None = None  # the vision instant after mission complete
        self.stopped_at_ns: int | None = None
        self.stop_reason = ""
        self.startup_timed_out = False
        self.counters = {"lockstep_waits": 0, "lockstep_timeouts": 0, "setpoints_accepted": 0,
                         "setpoints_rejected": 0}
        self._created = clock()
        self._publisher_seen: float | None = None
        self._wall0 = 0.0
        self._hold_since = 0.0
        self._setpoint_in = self._vision_in = False

    def try_start(self, publisher_present: bool) -> bool:
        """The start-up gate; True once t_0 may be published (then call ``reached(0)``)."""
        if self.phase is not Phase.STARTING:
            return False
        now, s = self.clock(), self.schedule
        if self._publisher_seen is None:
            if publisher_present:
                self._publisher_seen = now
            elif now - self._created > s.startup_timeout_s:
                self.startup_timed_out = True
                self._publisher_seen = now - s.startup_settle_s
            else:
                return False
        if now - self._publisher_seen < s.startup_settle_s:
            return False
        self.phase, self._wall0 = Phase.STEPPING, now
        return True

    def may_step(self, t_ns: int) -> bool:
        """Whether the simulator may advance from sim time t_ns now."""
        if self.phase is not Phase.STEPPING:
            return False
        s = self.schedule
        return s.lockstep or t_ns < (self.clock() - self._wall0) * s.real_time_factor * 1e9

    def reached(self, t_ns: int) -> Event:
        """The simulator has published its state at t_ns."""
        s = self.schedule
        if s.max_sim_ns > 0 and t_ns >= s.max_sim_ns:
            self._stop(t_ns, STOP_MAX_SIM_TIME)
            return Event.STOP
        if t_ns % s.vision_ns:
            return Event.NONE
        if self.stop_ns is not None and t_ns >= self.stop_ns:
            self._stop(t_ns, STOP_MISSION_COMPLETE)
            return Event.STOP
        if s.lockstep:
            self.phase, self.hold_ns, self._hold_since = Phase.HOLDING, t_ns, self.clock()
            self._setpoint_in, self._vision_in = False, True
            self.counters["lockstep_waits"] += 1
        return Event.VISION_INSTANT

    def on_setpoint(self, t_ns: int, accepted: bool) -> bool:
        """Count a /setpoint stamped t_ns; True if it released the hold (accepted, stamped t_k)."""
        self.counters["setpoints_accepted" if accepted else "setpoints_rejected"] += 1
        if accepted and self.phase is Phase.HOLDING and t_ns == self.hold_ns:
            self._setpoint_in = True
            return self._release_when_all_in()
        return False

    def expect_vision(self) -> None:
        """The hold at t_k also waits for the vision's messages of t_k (``on_vision``): the
        fused navigation fuses them before it steps on."""
        if self.phase is Phase.HOLDING:
            self._vision_in = False

    def on_vision(self, t_ns: int) -> bool:
        """The vision's messages stamped t_ns have all come; True if that released the hold."""
        if self.phase is Phase.HOLDING and t_ns == self.hold_ns:
            self._vision_in = True
            return self._release_when_all_in()
        return False

    def _release_when_all_in(self) -> bool:
        if self._setpoint_in and self._vision_in:
            self._release()
            return True
        return False

    def check_timeout(self) -> bool:
        """True (and counted, and released) if the hold has lasted ``timeout_s`` of wall time."""
        if self.phase is not Phase.HOLDING or self.clock() - self._hold_since < self.schedule.timeout_s:
            return False
        self.counters["lockstep_timeouts"] += 1
        self._release()
        return True

    def on_mission_complete(self, t_ns: int) -> bool:
        """The planner completed at its vision instant t_ns: stop at the next one. True if that
        instant is the one being held (stopped now)."""
        v = self.schedule.vision_ns
        if self.stop_ns is None:
            self.stop_ns = (t_ns // v + 1) * v
        if self.phase is Phase.HOLDING and self.hold_ns is not None and self.hold_ns >= self.stop_ns:
            self._stop(self.hold_ns, STOP_MISSION_COMPLETE)
            return True
        return False

    def crashed(self, t_ns: int) -> None:
        self._stop(t_ns, STOP_CRASH)

    def landed(self, t_ns: int) -> None:
        self._stop(t_ns, STOP_LANDED)

    def _release(self) -> None:
        self.phase, self.hold_ns = Phase.STEPPING, None

    def _stop(self, t_ns: int, reason: str) -> None:
        self.phase, self.hold_ns, self.stopped_at_ns, self.stop_reason = Phase.STOPPED, None, t_ns, reason


class VisionArrivals:
    """Which of a vision instant's messages have come: the frame's status, and for an accepted
    frame its attitude and its corridor pose. A rejected frame, or a frame that could not be
    rendered, is complete with its status alone."""

    COMPLETE = frozenset({"accepted", "attitude", "corridor"})

    def __init__(self) -> None:
        self._seen: dict[int, set[str]] = {}

    def add(self, t_ns: int, what: str) -> bool:
        """Note one message ('accepted', 'rejected', 'render_failed', 'attitude', 'corridor');
        True if the instant t_ns is complete with it."""
        for old in [t for t in self._seen if t < t_ns]:
            del self._seen[old]
        seen = self._seen.setdefault(t_ns, set())
        seen.add(what)
        return bool(seen & {"rejected", "render_failed"}) or self.COMPLETE <= seen
