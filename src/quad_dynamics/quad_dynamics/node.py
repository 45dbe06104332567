"""dynamics_node: the simulated quadrotor, the /clock source, in lockstep with the vision loop.

A short steady-clock timer advances the simulation in odometry periods (10 ms sim), at most
``max_periods_per_callback`` of them and ``wall_budget_s`` per callback, so /setpoint callbacks
interleave, the node can share one executor with the rest of the system, and no burst exceeds
a subscriber queue. When it may step, and when it holds or stops, is lockstep.Lockstep's call.
With ``navigation: fused`` it also takes the vision's attitude and corridor pose into the
flight computer's filter (flight_computer.py), and a hold ends only once they are in.
What it publishes: publishing.py.
"""
from __future__ import annotations

import math
import signal
import sys
import threading
import time

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from rclpy.clock import Clock, ClockType
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from corridor_world.scene import load_scene
from fisheye_camera import contract
from fisheye_camera.messages import stamp_ns
from fisheye_camera.mount import T_BASE_CAM
from fisheye_camera.ros import QOS, declare_from_yaml
from quad_dynamics.flight_computer import FusedNavigation, FusionOptions
from quad_dynamics.fusion import REFERENCE_CORRIDOR
from quad_dynamics.lockstep import STOP_MAX_SIM_TIME, Event, Lockstep, Phase, Schedule, VisionArrivals
from quad_dynamics.node_messages import corridor_message
from quad_dynamics.params import NAVIGATIONS, load_filter, load_fusion, load_gains, load_profile, load_vehicle
from quad_dynamics.publishing import StatePublisher
from quad_dynamics.setpoints import setpoint_problem, yaw_of
from quad_dynamics.sim import Crash, QuadrotorSim, describe_state
from quad_dynamics.state import HORIZONTAL, POSITION
from quad_dynamics.vision_inputs import stamp_of, vision_attitude, vision_corridor

ACK_TIMEOUT_S = 2.0
MISSION_COMPLETE = "mission complete"


class DynamicsNode(Node):
    """Maps parameters, topics and time onto QuadrotorSim and Lockstep."""

    def __init__(self, **kwargs) -> None:
        super().__init__("dynamics_node", **kwargs)
        p = self.p = declare_from_yaml(self, "quad_dynamics", run=("scene", "vision_period_s"))
        vehicle_file = p["vehicle_file"]
        self.odom_ns = contract.period_ns(1.0 / p["odom_rate_hz"])
        if p["navigation"] not in NAVIGATIONS:
            raise ValueError(f"navigation must be one of {NAVIGATIONS}, not {p['navigation']!r}")
        fusion = None
        if p["navigation"] == "fused":
            fusion = FusionOptions(load_fusion(vehicle_file), self.odom_ns // round(p["physics_dt_s"] * 1e9),
                                   contract.period_ns(p["vision_latency_s"]), tuple(float(v) for v in T_BASE_CAM))
        profile = load_profile(p["noise_profile"], vehicle_file)
        self.sim = QuadrotorSim(
            load_vehicle(vehicle_file), load_gains(p["gains"], vehicle_file), start=tuple(p["start_pose"]),
            dt_s=p["physics_dt_s"], profile=profile, filter_gains=load_filter(vehicle_file), fusion=fusion,
            seed=p["seed"])
        self.fused = isinstance(self.sim.navigation, FusedNavigation)
        self.scene = load_scene(p["scene"])
        self.clock_ns = contract.period_ns(1.0 / p["clock_rate_hz"])
        vision_ns = contract.period_ns(p["vision_period_s"])
        if self.odom_ns % self.sim.dt_ns or vision_ns % self.odom_ns or self.clock_ns % self.odom_ns:
            raise ValueError("odometry period must be a multiple of physics_dt_s; vision_period_s and the "
                             "clock period must be multiples of the odometry period")
        self.vision_ns = vision_ns
        self.steps_per_odom = self.odom_ns // self.sim.dt_ns
        self.lockstep = Lockstep(Schedule(
            vision_ns, p["lockstep"], p["lockstep_timeout_s"], p["startup_timeout_s"], p["startup_settle_s"],
            p["real_time_factor"], contract.period_ns(p["max_sim_time_s"])), time.monotonic)
        self.crash: Crash | None = None
        self.out = StatePublisher(self, p, profile, self.clock_ns, vision_ns, self.odom_ns)
        self.arrivals = VisionArrivals()
        self.corridor = (REFERENCE_CORRIDOR, (1.0, 0.0))  # the corridor the vision last saw, and its direction
        self.width = (math.nan, -1.0)                      # and its width, with variance
        self.corridor_due_ns, self.corridor_camera = None, None  # a /navigation/corridor due: t_k, /odom's camera
        if self.fused:  # before /setpoint's: a wait cycle that has both takes the vision first
            self.nav_corridor_pub = self.create_publisher(PoseWithCovarianceStamped, contract.NAV_CORRIDOR, QOS)
            self.create_subscription(PoseWithCovarianceStamped, contract.VP_POSE_COV, self.on_vision_attitude, QOS)
            self.create_subscription(PoseWithCovarianceStamped, contract.VP_CORRIDOR, self.on_vision_corridor, QOS)
            self.create_subscription(DiagnosticArray, contract.VP_STATUS, self.on_vision_status, QOS)
        self.create_subscription(PoseStamped, contract.SETPOINT, self.on_setpoint, QOS)
        self.create_subscription(DiagnosticArray, contract.DIAGNOSTICS, self.on_diagnostics, QOS)
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.step_timer = self.create_timer(p["timer_period_s"], self.on_timer, clock=steady)
        # while holding, the step timer is off (no CPU taken from the renderer); this one times out
        self.hold_timer = self.create_timer(p["lockstep_timeout_s"], self.on_hold_timeout, clock=steady,
                                            autostart=False)
        self.get_logger().info(
            f"gains '{p['gains']}', noise profile '{p['noise_profile']}', scene '{self.scene.name}', start "
            f"{list(p['start_pose'])}, lockstep {p['lockstep']} (vision period {p['vision_period_s']} s), "
            f"navigation '{p['navigation']}'" + (f" (vision latency {p['vision_latency_s']} s)" if self.fused else ""))

    @property
    def crashed(self) -> bool:
        return self.crash is not None

    @property
    def done(self) -> bool:
        """The executable may exit: a crash, or max_sim_time_s (a stop after mission complete or a
        landing waits for the supervisor's signal)."""
        return self.crashed or self.lockstep.stop_reason == STOP_MAX_SIM_TIME

    @property
    def counters(self) -> dict[str, int]:
        return self.lockstep.counters

    # --- inputs ---------------------------------------------------------------------------------

    def on_setpoint(self, msg: PoseStamped) -> None:
        t = stamp_ns(msg.header.stamp)
        p, q = msg.pose.position, msg.pose.orientation
        position, orientation = (p.x, p.y, p.z), (q.x, q.y, q.z, q.w)
        problem = setpoint_problem(msg.header.frame_id, position, orientation, self.sim.state[POSITION],
                                   self.p["setpoint_max_distance_m"], self.p["setpoint_z_range_m"])
        if problem:
            self.get_logger().warning(f"/setpoint stamped {t * 1e-9:.3f} s rejected: {problem}; keeping the last one")
        else:
            self.sim.set_setpoint(*position, yaw_of(orientation), self.corridor)
        if self.lockstep.on_setpoint(t, problem is None):
            self.hold_timer.cancel()
            self.step_timer.reset()

    def on_vision_attitude(self, msg: PoseWithCovarianceStamped) -> None:
        self.sim.navigation.vision(vision_attitude(msg))
        self.vision_in(stamp_of(msg), "attitude")

    def on_vision_corridor(self, msg: PoseWithCovarianceStamped) -> None:
        m = vision_corridor(msg)
        if m is not None:
            self.sim.navigation.vision(m)
            self.corridor = (m.corridor, m.direction)
            self.width = (msg.pose.pose.orientation.z, msg.pose.covariance[contract.CORRIDOR_WIDTH])
        self.vision_in(stamp_of(msg), "corridor")

    def on_vision_status(self, msg: DiagnosticArray) -> None:
        if msg.status and msg.status[0].name == contract.VISION_FRAME_STATUS:
            accepted = msg.status[0].level == DiagnosticStatus.OK
            self.vision_in(stamp_of(msg), "accepted" if accepted else "rejected")

    def vision_in(self, t_ns: int, what: str) -> None:
        """Note a vision message; once all of t_k's are in, the navigation's corridor pose goes out and
        the hold may end (lockstep.VisionArrivals)."""
        if not self.arrivals.add(t_ns, what):
            return
        if t_ns == self.corridor_due_ns:
            self.publish_navigation_corridor()
        if self.lockstep.on_vision(t_ns):
            self.hold_timer.cancel()
            self.step_timer.reset()

    def on_diagnostics(self, msg: DiagnosticArray) -> None:
        if self.fused:
            for st in msg.status:
                if st.name == contract.RENDER_STATUS and st.level == DiagnosticStatus.ERROR:
                    self.vision_in(stamp_ns(msg.header.stamp), "render_failed")
        if any(s.name == contract.PLANNER_STATUS and s.message == MISSION_COMPLETE for s in msg.status):
            if self.lockstep.on_mission_complete(stamp_ns(msg.header.stamp)):
                self.stopped()

    # --- stepping ---------------------------------------------------------------------------------

    def on_timer(self) -> None:
        ls = self.lockstep
        if ls.phase is Phase.STARTING:
            if ls.try_start(self.count_publishers(contract.SETPOINT) > 0):
                if ls.startup_timed_out:
                    self.get_logger().warning(f"no /setpoint publisher after {self.p['startup_timeout_s']} s; starting")
                self.advance(0)
            return
        deadline = time.monotonic() + self.p["wall_budget_s"]
        for _ in range(self.p["max_periods_per_callback"]):
            if time.monotonic() >= deadline or not ls.may_step(self.sim.t_ns):
                return
            self.advance(self.steps_per_odom)

    def advance(self, steps: int) -> None:
        """Step one odometry period (or none, at t_0), publish the state, act on the schedule."""
        self.sim.step(steps)
        self.out.state(self.sim, self.scene)
        if self.check_landing() or self.check_crash():
            return
        event = self.lockstep.reached(self.sim.t_ns)
        if event is Event.STOP:
            self.stopped()
        elif event is Event.VISION_INSTANT:
            self.publish_status()
            if self.fused:
                self.navigation_instant()
            if self.lockstep.phase is Phase.HOLDING:
                self.step_timer.cancel()
                self.hold_timer.reset()

    def on_hold_timeout(self) -> None:
        ls = self.lockstep
        held = ls.hold_ns
        if not ls.check_timeout():
            return
        self.get_logger().warning(
            f"lockstep: no accepted /setpoint stamped {held * 1e-9:.3f} s after {self.p['lockstep_timeout_s']} s"
            f" (timeout {ls.counters['lockstep_timeouts']}); continuing with the last setpoint")
        self.hold_timer.cancel()
        self.step_timer.reset()
        if self.corridor_due_ns == held:
            self.publish_navigation_corridor()
        self.publish_status()

    def stopped(self) -> None:
        self.step_timer.cancel()
        self.hold_timer.cancel()
        self.get_logger().info(f"stopped at {self.lockstep.stopped_at_ns * 1e-9:.3f} s: {self.lockstep.stop_reason}")
        self.publish_status()

    def check_landing(self) -> bool:
        """A landing (sim.touchdown) stops the rotors and the stepping; the process waits for its signal."""
        sim, p = self.sim, self.p
        if not sim.touchdown(p["floor_contact_height_m"], p["touchdown_max_speed_mps"],
                             math.radians(p["touchdown_max_tilt_deg"])):
            return False
        self.get_logger().info(f"LANDED at {describe_state(sim.t_ns, sim.state)}; rotors stopped")
        sim.stop_rotors()
        self.lockstep.landed(sim.t_ns)
        self.stopped()
        return True

    def check_crash(self) -> bool:
        sim = self.sim
        reason = sim.crash_reason(self.p["floor_contact_height_m"],
                                  self.scene.height - self.p["ceiling_contact_margin_m"])
        if reason is None and self.scene.wall_clearance(sim.state[HORIZONTAL]) < self.p["collision_radius_m"]:
            reason = "wall contact"
        if reason is None:
            return False
        self.crash = sim.crash(reason)
        self.lockstep.crashed(sim.t_ns)
        self.step_timer.cancel()
        self.hold_timer.cancel()
        self.get_logger().error(f"CRASH: {self.crash.describe()}")
        self.publish_status()
        return True

    # --- publishing -----------------------------------------------------------------------------

    def navigation_instant(self) -> None:
        """At t_k, note /odom's camera; in a hold with the vision running, await t_k's vision, else publish."""
        self.corridor_camera = self.sim.navigation.filter.camera_centre()
        self.corridor_due_ns = self.sim.t_ns
        if self.lockstep.phase is Phase.HOLDING and self.count_publishers(contract.VP_STATUS) > 0:
            self.lockstep.expect_vision()
        else:
            self.publish_navigation_corridor()

    def publish_navigation_corridor(self) -> None:
        """The filter's corridor pose at t_k with every vision measurement due by then fused, in the
        corridor the vision last saw, from /odom's camera centre at t_k (docs/INTERFACES.md)."""
        self.corridor_due_ns = None
        pose, height = self.sim.navigation.corridor_pose(*self.corridor, self.corridor_camera)
        self.nav_corridor_pub.publish(corridor_message(self.sim.t_ns, self.corridor[0], pose, height, self.width))

    def publish_status(self) -> None:
        fused = None
        if self.fused:  # the start as exact float reprs: a replay starts from the same floats
            nav = self.sim.navigation
            fused = {**nav.filter.counters, "filter_start": " ".join(repr(float(v)) for v in nav.start)}
        self.out.status(self.sim, self.lockstep, self.crash, fused)


def main(args=None) -> None:
    """Run until a crash, `max_sim_time_s`, SIGINT or SIGTERM; then wait for every subscriber to
    acknowledge what was published (a writer that exits drops its unacknowledged samples: the
    recorder lost the last ~0.25 s of a run that way) and exit 1 on a crash, else 0."""
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())
    node = DynamicsNode()
    executor = SingleThreadedExecutor()  # one for the run, see the README, 'CPU per message'
    executor.add_node(node)
    try:
        while not stop.is_set() and not node.done:
            executor.spin_once(timeout_sec=0.1)
        if not node.out.flush(ACK_TIMEOUT_S):
            node.get_logger().warning(f"some samples not acknowledged after {ACK_TIMEOUT_S} s")
        node.get_logger().info(f"published {node.out.periods} odometry periods, the last at "
                               f"{node.sim.t_ns * 1e-9:.3f} s")
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    sys.exit(1 if node.crashed else 0)


if __name__ == "__main__":
    main()
