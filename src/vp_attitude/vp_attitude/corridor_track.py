"""The corridor pose's frame-to-frame memory (seed §5.3 scenario): junction lines kept only
when they persist at one place, carried by the odometry's displacement, and the corridor
width measured so far. Pure NumPy, no ROS."""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

UNSEEN = -1.0
"""Variance of a quantity that was not seen in the frame (its value is NaN)."""


@dataclass(frozen=True)
class CorridorParams:
    """Thresholds of the corridor pose (defaults: config/corridor.yaml)."""

    min_depression_deg: float   # a line (or line end) closer than this to the horizon is not placed
    min_length_m: float         # a junction's inliers span at least this, metres along the line
    near_m: float               # a side junction's inliers come within this of the camera, along the corridor
    line_sigma_deg: float       # angular noise of a projection plane's normal (for the variances)
    side_gate_m: float          # a side junction's pick agrees with the track within this, metres
    end_gate_ratio: float       # an end-wall pick agrees with the track within this share of its distance
    end_margin_m: float         # a side junction ending this far before the end wall leaves an opening


@dataclass
class LineTrack:
    """One junction's position relative to the camera along C's `axis`, carried across frames
    by the odometry's displacement: a pick is kept when it agrees with the track, or with the
    previous frame's pick (then it becomes the track)."""

    axis: int
    value: float | None = None
    pending: float | None = None
    run: int = 0
    variance: float = 0.0       # of the pick that last placed `value`

    def move(self, delta_C: np.ndarray) -> None:
        """The camera moved by delta_C (corridor frame): the line moved by -delta_C relative to it."""
        d = float(delta_C[self.axis])
        self.value = None if self.value is None else self.value - d
        self.pending = None if self.pending is None else self.pending - d

    def update(self, pick: float | None, gate: float, switch_frames: int = 2, variance: float = 0.0) -> bool:
        """Whether `pick` (of `variance`) is consistent across frames: with the track, or with the
        previous frame's pick; a track already held gives way to another line once `switch_frames`
        consecutive frames agree on it, or two, as an empty track, when that line lies beyond it (a
        held wall would hide it) and the held one was placed by a pick over OUTRESOLVED_RATIO times as
        uncertain."""
        if pick is None:
            return False
        if self.value is not None and abs(pick - self.value) <= gate:
            self.value, self.variance, self.pending, self.run = pick, variance, None, 0
            return True
        self.run = self.run + 1 if self.pending is not None and abs(pick - self.pending) <= gate else 1
        beyond = self.value is not None and abs(pick) > abs(self.value)
        outresolved = self.value is None or (beyond and self.variance > OUTRESOLVED_RATIO * variance)
        if self.run >= (2 if outresolved else switch_frames):
            self.value, self.variance, self.pending, self.run = pick, variance, None, 0
            return True
        self.pending = pick
        return False


@dataclass
class MarkedLine:
    """A long floor line of one side: its position relative to the camera (y in C), the
    log-likelihood ratio that it is a marking rather than a wall's junction, and the frames since
    it was last seen."""

    position: float
    llr: float = 0.0
    unseen: int = 0


@dataclass
class MarkingEvidence:
    """Per side, the long floor lines seen so far, carried by the odometry's displacement, with
    their marking evidence. The cue (junctions.verdict: floor joints continuing beyond the line)
    fires in a frame for P_MARKING of a marking's frames and P_WALL of a wall's (measured by
    benchmarks/junction_cues.py): one frame decides nothing, a marking is told over frames."""

    lines: dict = field(default_factory=lambda: {1.0: [], -1.0: []})

    def move(self, dy: float) -> None:
        """The camera moved by dy to the left: the lines moved by -dy relative to it."""
        for side in self.lines.values():
            for line in side:
                line.position -= dy
                line.unseen += 1
            side[:] = [line for line in side if line.unseen <= MARKING_MEMORY_FRAMES]

    def observe(self, side: float, positions: list[float], verdicts: list) -> list[float]:
        """Add one frame's verdicts of the side's lines; the log-likelihood ratio of each: a marking
        above MARKING_LLR, no marking below UNMARKED_LLR."""
        known, out = self.lines[side], []
        free = list(known)
        for y, v in zip(positions, verdicts):
            line = min(free, key=lambda e: abs(e.position - y), default=None)
            if line is None or abs(line.position - y) > MARKING_ASSOCIATE_M:
                line = MarkedLine(y)
                known.append(line)
            else:
                free.remove(line)
            line.position, line.unseen = y, 0
            if v.joints:
                step = math.log(P_MARKING / P_WALL if v.kind == "marking" else (1 - P_MARKING) / (1 - P_WALL))
                line.llr = min(MAX_LLR, max(-MAX_LLR, line.llr + step))
            out.append(line.llr)
        return out


@dataclass
class CorridorTracker:
    """Frame-to-frame consistency of the junction lines, and the tracked corridor width."""

    params: CorridorParams
    tracks: dict = field(default_factory=dict)
    width: float | None = None
    width_var: float = UNSEEN
    key: tuple | None = None
    last_position: np.ndarray | None = None
    skirtings: list = field(default_factory=list)
    wider: list = field(default_factory=list)
    settle_count: int = 0
    markings: MarkingEvidence = field(default_factory=MarkingEvidence)
    travelled: float = math.inf
    first_frame: bool = False

    @property
    def skirting_m(self) -> float:
        """The skirting's height: the median of the side walls' measures so far, else SKIRTING_M."""
        return float(np.median(self.skirtings)) if self.skirtings else SKIRTING_M

    @property
    def skirting_measured(self) -> bool:
        """Whether the skirting's height is known (MIN_SKIRTINGS measures)."""
        return len(self.skirtings) >= MIN_SKIRTINGS

    def note_skirting(self, heights: list[float | None]) -> None:
        """Skirting heights measured in a frame (a side junction and its skirting's top edge)."""
        self.skirtings += [s for s in heights if s is not None]
        del self.skirtings[:-MAX_SKIRTINGS]

    def start_frame(self, key: tuple, R_C_odom: np.ndarray, p_odom_cam: np.ndarray) -> None:
        """Carry the tracks by the odometry displacement since the last frame; a new corridor
        axis (the turn) starts new tracks: the end wall and the side lines are new lines."""
        p = np.asarray(p_odom_cam, float)
        self.first_frame = self.key is None
        if key != self.key:
            self.travelled = 0.0 if self.key is not None else math.inf
            self.tracks, self.key, self.settle_count, self.markings = {}, key, 0, MarkingEvidence()
        elif self.last_position is not None:
            delta = R_C_odom @ (p - self.last_position)
            for t in self.tracks.values():
                t.move(delta)
            self.markings.move(float(delta[1]))
            self.travelled += float(delta[0])
        self.last_position = p

    def turned_at(self) -> float:
        """Where the vehicle turned into this corridor (its axis first faced), x relative to the
        camera; -inf in the first corridor."""
        return -self.travelled

    def track(self, name: str, axis: int, pick: float, gate: float, switch_frames: int = 2,
              variance: float = 0.0) -> bool:
        """Whether this frame's pick for the line `name` agrees with the previous frames
        (`LineTrack.update`)."""
        return self.tracks.setdefault(name, LineTrack(axis)).update(pick, gate, switch_frames, variance)

    def held(self, name: str) -> float | None:
        """Where the track of the line `name` holds it relative to the camera; None if nowhere."""
        track = self.tracks.get(name)
        return None if track is None else track.value

    def at_wall(self, side: float, position: float) -> bool:
        """Whether a junction pick of `side` lies at that side's tracked wall (True before any)."""
        wall = self.tracks.get(f"wall{side:+.0f}")
        return wall is None or wall.value is None or abs(position - wall.value) <= self.params.side_gate_m

    def marking_llr(self, side: float, position: float) -> float:
        """The ratio above which a line of `side` at `position` is a marking: MARKING_LLR, and
        AT_WALL_MARKING_LLR at the side's tracked wall (a wall under sun stripes shows the cue
        now and then; dropped, the next line out, beyond the wall, would take the width)."""
        return AT_WALL_MARKING_LLR if self.walls_placed() and self.at_wall(side, position) else MARKING_LLR

    def walls_placed(self) -> bool:
        """Whether this corridor's walls were placed (`place_walls`) since its first frame."""
        return "wall+1" in self.tracks

    def place_walls(self, lateral: float) -> None:
        """Both walls relative to the camera from a lateral offset and the tracked width."""
        if self.width is not None:
            for side in (1.0, -1.0):
                self.tracks[f"wall{side:+.0f}"] = LineTrack(1, side * 0.5 * self.width - lateral)

    def wider_pair(self, width: float | None) -> int:
        """Consecutive frames (this one included) with a pair of solid junctions wider than the
        tracked width, agreeing with each other within the side gate; None: not this frame."""
        if width is None or (self.wider and abs(width - self.wider[-1]) > self.params.side_gate_m):
            self.wider = []
        if width is not None:
            self.wider.append(width)
        return len(self.wider)

    def settled(self, lateral: float) -> bool:
        """Whether this corridor's lateral offsets have agreed (carried by the odometry, within the
        side gate) over SETTLE_FRAMES consecutive frames, this one included; once settled, it stays.
        The first corridor is settled from its first offset: no carried estimate could hold instead,
        and the navigation drifts on until one comes (1.8-4.7 cm in the 2 s a settling took at the
        start of 10 fused two_corridors flights)."""
        if self.travelled == math.inf:
            return True
        centre = self.tracks.setdefault("centre", LineTrack(1))
        if self.settle_count < SETTLE_FRAMES:
            agrees = centre.value is not None and abs(-lateral - centre.value) <= self.params.side_gate_m
            self.settle_count = self.settle_count + 1 if agrees or centre.value is None else 1
        centre.value = -lateral
        return self.settle_count >= SETTLE_FRAMES

    def reset_width(self) -> None:
        """Forget the tracked width: the walls seen so far were furniture's feet."""
        self.width, self.width_var, self.wider = None, UNSEEN, []

    def update_width(self, width: float, var: float) -> None:
        """Running inverse-variance mean of the measured widths, each frame weighing at least
        MIN_WIDTH_WEIGHT (a corridor after the turn may differ a little)."""
        if self.width is None:
            self.width, self.width_var = width, var
            return
        w = max(MIN_WIDTH_WEIGHT, self.width_var / (self.width_var + var))
        self.width += w * (width - self.width)
        self.width_var = max(self.width_var * var / (self.width_var + var), w * w * var)


P_MARKING = 0.5
"""Share of a marking's frames in which floor joints are seen continuing beyond it."""

P_WALL = 0.1
"""Share of a wall junction's frames in which they seem to (a joint's great circle crossing a
line on the wall, furniture's edges beyond it)."""

MARKING_LLR = 2.0
"""A line whose marking log-likelihood ratio exceeds this is a marking."""

AT_WALL_MARKING_LLR = 4.5
"""The same at a tracked wall: the cue on about three more of its frames than without it."""

UNMARKED_LLR = -1.5
"""A line whose ratio is below this is no marking: its frames saw the floor joints inside it end
on it (three frames with joints inside and none continuing)."""

MAX_LLR = 6.0
"""The ratio is held within +-MAX_LLR, so that the evidence of old frames can be outweighed."""

MARKING_ASSOCIATE_M = 0.04
"""A line within this of a known line, carried by the odometry, is that line, metres."""

MARKING_MEMORY_FRAMES = 10
"""A line not seen for this many frames is forgotten."""

OUTRESOLVED_RATIO = 4.0
"""A held line placed by a pick over this many times as uncertain as a new one beyond it gives way
to that one as an empty track would (a floor line's variance grows as its distance to the fourth
power: a pick at under 0.7 times the distance). furnished_pale_gallery's end wall, held from tile
joints merged into one line 9-18 m ahead, 1.5 m before the wall, turned away the wall itself at 5.8
and 4.9 m. A line nearer than the held one still waits END_SWITCH_FRAMES: a runner's end 0.4 m
before furnished_hotel_runner's end wall, picked 3.6 and 2.6 m ahead, would have taken it."""

END_SWITCH_FRAMES = 3
"""Consecutive frames that must agree on another line before a held end wall gives way to it: a
guide line round the turn, picked in two frames near the corner of furnished_hospital_ward, took
the end wall 0.68 m nearer, and the turn so early that the vehicle flew the next corridor 0.6-0.8 m
off its centre line, into the wall."""

SETTLE_FRAMES = 2
"""Consecutive consistent lateral offsets before a corridor's offset is believed."""

SKIRTING_M = 0.1
"""A skirting's height before any was measured, metres (a common board)."""

MIN_SKIRTINGS = 5
"""Measures of the skirting's height before its top edge is looked for at h / (h - s) only."""

MAX_SKIRTINGS = 50
"""Measures of the skirting's height the tracker keeps (the building's skirting, over frames)."""

MIN_WIDTH_WEIGHT = 0.1
"""Least weight of one frame's width in the tracked width."""


