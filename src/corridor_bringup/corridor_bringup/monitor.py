"""The supervisor's view of a run in flight: the progress line and the end conditions."""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node

from fisheye_camera.contract import DIAGNOSTICS, PLANNER_STATUS, RENDER_STATUS, SIMULATOR_STATUS, VP_STATUS
from fisheye_camera.ros import QOS


@dataclass
class Progress:
    """What the monitor has seen of the run."""

    sim_time_s: float = 0.0
    first_wall: float | None = None               # wall clock at the simulator's first status
    distance_m: float = 0.0
    last_xyz: tuple[float, float, float] | None = None
    frames: int = 0
    rejected: int = 0
    mission_complete: bool = False
    render_failures: int = 0
    lockstep_timeouts: int = 0
    stopped: bool = False                         # the simulator stopped for good (defined end)
    crashed: bool = False

    def line(self, wall_s: float) -> str:
        """The progress line: sim time, distance, vision frames and every fault counter."""
        rtf = self.sim_time_s / wall_s if wall_s > 0 else 0.0
        return (f"[sim] t {self.sim_time_s:6.1f} s | flown {self.distance_m:5.1f} m | frames {self.frames:3d} | "
                f"rejected {self.rejected:2d} | render failures {self.render_failures} | "
                f"lockstep timeouts {self.lockstep_timeouts} | RTF {rtf:4.2f}")


class MonitorNode(Node):
    """Watches vision status and diagnostics for the progress line and the end. Sim time and
    position come from the simulator's status at each vision instant: no 100 Hz stream is read
    (summary.json has the exact path from the bag)."""

    def __init__(self, progress: Progress) -> None:
        super().__init__("mission_monitor")
        self.progress = progress
        self.create_subscription(DiagnosticArray, VP_STATUS, self.on_status, QOS)
        self.create_subscription(DiagnosticArray, DIAGNOSTICS, self.on_diagnostics, QOS)
        # One executor for the node's lifetime (rclpy.spin_once(node) adds and removes it each call).
        self.spinner = SingleThreadedExecutor()
        self.spinner.add_node(self)

    def spin_once(self, timeout_s: float) -> None:
        self.spinner.spin_once(timeout_sec=timeout_s)

    def drain(self, seconds: float) -> None:
        """Take what is still queued."""
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.spin_once(0.05)

    def on_status(self, msg: DiagnosticArray) -> None:
        self.progress.frames += 1
        if not msg.status or msg.status[0].level != DiagnosticStatus.OK:
            self.progress.rejected += 1

    def on_diagnostics(self, msg: DiagnosticArray) -> None:
        for s in msg.status:
            if s.name == PLANNER_STATUS and s.message == "mission complete":
                self.progress.mission_complete = True
            elif s.name == RENDER_STATUS and s.level == DiagnosticStatus.ERROR:
                self.progress.render_failures += 1
            elif s.name == SIMULATOR_STATUS:
                self.on_simulator({kv.key: kv.value for kv in s.values})
                if s.level == DiagnosticStatus.ERROR and "crash" in s.message.lower():
                    self.progress.crashed = True

    def on_simulator(self, values: dict[str, str]) -> None:
        """Sim time, the path sampled at the simulator's status (each vision instant), its
        lockstep timeouts, and whether it has stopped for good."""
        p = self.progress
        if p.first_wall is None:
            p.first_wall = time.monotonic()
        p.sim_time_s = float(values["sim_time_s"])
        p.lockstep_timeouts = int(values.get("lockstep_timeouts", p.lockstep_timeouts))
        p.stopped = p.stopped or "stopped_at_s" in values
        xyz = tuple(float(v) for v in values["position"].split(","))
        if p.last_xyz is not None:
            p.distance_m += math.dist(xyz, p.last_xyz)
        p.last_xyz = xyz
