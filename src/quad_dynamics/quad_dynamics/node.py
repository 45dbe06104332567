"""dynamics_node: the simulated quadrotor, the /clock source, in lockstep with the vision loop.

A short steady-clock timer advances the simulation in odometry periods (10 ms sim), at most
``max_periods_per_callback`` of them and ``wall_budget_s`` per callback, so /setpoint callbacks
interleave, the node can share one executor with the rest of the system, and no burst exceeds
a subscriber queue. When it may step, and when it holds or stops, is lockstep.Lockstep's call.
"""
from __future__ import annotations

import math
import signal
import sys
import threading
import time

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rclpy.duration import Duration
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import Range

from corridor_world.scene import load_scene
from fisheye_camera import contract
from fisheye_camera.messages import set_stamp, stamp_ns
from fisheye_camera.mount import BASE_FRAME, WORLD_FRAME
from fisheye_camera.ros import QOS, declare_from_yaml
from quad_dynamics.lockstep import STOP_LANDED, STOP_MAX_SIM_TIME, Event, Lockstep, Phase, Schedule
from quad_dynamics.model import body_velocity, quaternion
from quad_dynamics.params import load_filter, load_gains, load_profile, load_vehicle
from quad_dynamics.setpoints import setpoint_problem, yaw_of
from quad_dynamics.sim import Crash, QuadrotorSim, describe_state
from quad_dynamics.state import EULER, HORIZONTAL, POSITION, POSITION_YAW, RATES, YAW

ACK_TIMEOUT_S = 2.0
MISSION_COMPLETE = "mission complete"


class DynamicsNode(Node):
    """Maps parameters, topics and time onto QuadrotorSim and Lockstep."""

    def __init__(self, **kwargs) -> None:
        super().__init__("dynamics_node", **kwargs)
        p = self.p = declare_from_yaml(self, "quad_dynamics", run=("scene", "vision_period_s"))
        vehicle_file = p["vehicle_file"]
        self.sim = QuadrotorSim(
            load_vehicle(vehicle_file), load_gains(p["gains"], vehicle_file), start=tuple(p["start_pose"]),
            dt_s=p["physics_dt_s"], profile=load_profile(p["noise_profile"], vehicle_file),
            filter_gains=load_filter(vehicle_file), seed=p["seed"])
        self.scene = load_scene(p["scene"])
        self.odom_ns = contract.period_ns(1.0 / p["odom_rate_hz"])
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
        self.periods_published = 0
        self.clock_pub = self.create_publisher(ClockMsg, contract.CLOCK, QOS)
        self.gt_pub = self.create_publisher(Odometry, contract.GROUND_TRUTH, QOS)
        self.odom_pub = self.create_publisher(Odometry, contract.ODOM, QOS)
        self.range_pub = self.create_publisher(Range, contract.RANGE_FRONT, QOS)
        self.diag_pub = self.create_publisher(DiagnosticArray, contract.DIAGNOSTICS, QOS)
        self._messages()
        self.create_subscription(PoseStamped, contract.SETPOINT, self.on_setpoint, QOS)
        self.create_subscription(DiagnosticArray, contract.DIAGNOSTICS, self.on_diagnostics, QOS)
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.step_timer = self.create_timer(p["timer_period_s"], self.on_timer, clock=steady)
        # while holding, the step timer is off (no CPU taken from the renderer); this one times out
        self.hold_timer = self.create_timer(p["lockstep_timeout_s"], self.on_hold_timeout, clock=steady,
                                            autostart=False)
        self.get_logger().info(
            f"gains '{p['gains']}', noise profile '{p['noise_profile']}', scene '{self.scene.name}', start "
            f"{list(p['start_pose'])}, lockstep {p['lockstep']} (vision period {p['vision_period_s']} s)")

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
            self.sim.set_setpoint(*position, yaw_of(orientation))
        if self.lockstep.on_setpoint(t, problem is None):
            self.hold_timer.cancel()
            self.step_timer.reset()

    def on_diagnostics(self, msg: DiagnosticArray) -> None:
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
        self.publish_state()
        if self.check_landing() or self.check_crash():
            return
        event = self.lockstep.reached(self.sim.t_ns)
        if event is Event.STOP:
            self.stopped()
        elif event is Event.VISION_INSTANT:
            self.publish_diagnostics()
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
        self.publish_diagnostics()

    def stopped(self) -> None:
        self.step_timer.cancel()
        self.hold_timer.cancel()
        self.get_logger().info(f"stopped at {self.lockstep.stopped_at_ns * 1e-9:.3f} s: {self.lockstep.stop_reason}")
        self.publish_diagnostics()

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
        self.publish_diagnostics()
        return True

    # --- publishing -----------------------------------------------------------------------------

    def _messages(self) -> None:
        """The state messages, built once: each period only fills in what changes."""
        self.clock_msg = ClockMsg()
        self.odom_msg, self.gt_msg = Odometry(), Odometry()
        for msg in (self.odom_msg, self.gt_msg):
            msg.header.frame_id, msg.child_frame_id = WORLD_FRAME, BASE_FRAME
        self.range_msg = Range(radiation_type=Range.INFRARED, field_of_view=float(self.p["range_fov_rad"]),
                               min_range=float(self.p["range_min_m"]), max_range=float(self.p["range_max_m"]))
        self.range_msg.header.frame_id = BASE_FRAME

    def _fill_odometry(self, msg: Odometry, s) -> Odometry:
        set_stamp(msg.header.stamp, self.sim.t_ns)
        pose, twist = msg.pose.pose, msg.twist.twist
        pose.position.x, pose.position.y, pose.position.z = s[POSITION]
        o = pose.orientation
        o.x, o.y, o.z, o.w = quaternion(*s[EULER])
        v = body_velocity(s)
        twist.linear.x, twist.linear.y, twist.linear.z = float(v[0]), float(v[1]), float(v[2])
        twist.angular.x, twist.angular.y, twist.angular.z = s[RATES]
        return msg

    def publish_state(self) -> None:
        """/clock (at its own rate and every vision instant), /odom (the estimate, with its
        variances), /range/front, then /ground_truth/odom (the renderer's trigger) at the current
        sim time: what the vehicle measures is out before the chain that ends in /setpoint starts."""
        s, t_ns = self.sim.state, self.sim.t_ns
        self.periods_published += 1
        if t_ns % self.clock_ns == 0 or t_ns % self.vision_ns == 0:
            set_stamp(self.clock_msg.clock, t_ns)
            self.clock_pub.publish(self.clock_msg)
        odom = self._fill_odometry(self.odom_msg, self.sim.measured)
        pose_var, twist_var = self.sim.navigation.variances()
        for i in range(6):
            odom.pose.covariance[7 * i], odom.twist.covariance[7 * i] = pose_var[i], twist_var[i]
        self.odom_pub.publish(odom)
        rng = self.range_msg
        set_stamp(rng.header.stamp, t_ns)
        d = self.scene.range_along(s[HORIZONTAL], s[YAW]) if all(map(math.isfinite, s[POSITION_YAW])) else math.inf
        rng.range = d if d <= rng.max_range else math.inf
        self.range_pub.publish(rng)
        self.gt_pub.publish(self._fill_odometry(self.gt_msg, s))

    def flush(self, timeout_s: float) -> bool:
        """True once every subscriber acknowledged every message published so far."""
        deadline = time.monotonic() + timeout_s
        return all(pub.wait_for_all_acked(Duration(seconds=max(0.0, deadline - time.monotonic())))
                   for pub in (self.clock_pub, self.odom_pub, self.range_pub, self.gt_pub, self.diag_pub))

    def publish_diagnostics(self) -> None:
        s, ls = self.sim.state, self.lockstep
        st = DiagnosticStatus(name=contract.SIMULATOR_STATUS, hardware_id="quad_dynamics")
        if self.crash:
            st.level, st.message = DiagnosticStatus.ERROR, f"crashed: {self.crash.describe()}"
        elif ls.counters["lockstep_timeouts"]:
            st.level, st.message = DiagnosticStatus.WARN, f"{ls.counters['lockstep_timeouts']} lockstep timeouts"
        elif ls.phase is Phase.STOPPED:
            st.level, st.message = DiagnosticStatus.OK, f"stopped: {ls.stop_reason}"
        else:
            st.level, st.message = DiagnosticStatus.OK, "running"
        values = {"sim_time_s": f"{self.sim.t_ns * 1e-9:.3f}", **{k: str(v) for k, v in ls.counters.items()},
                  "crashed": str(self.crashed).lower(), "gains": self.p["gains"],
                  "noise_profile": self.p["noise_profile"],
                  "position": ", ".join(f"{a:.3f}" for a in s[POSITION]), "yaw": f"{s[YAW]:.4f}",
                  "peak_rotor_speed": f"{self.sim.peak_omega:.1f}"}
        if ls.stopped_at_ns is not None:
            values["stopped_at_s"] = f"{ls.stopped_at_ns * 1e-9:.3f}"
        if ls.stop_reason == STOP_LANDED:
            values["landed_at_s"] = f"{ls.stopped_at_ns * 1e-9:.3f}"
        st.values = [KeyValue(key=k, value=v) for k, v in values.items()]
        msg = DiagnosticArray(status=[st])
        set_stamp(msg.header.stamp, self.sim.t_ns)
        self.diag_pub.publish(msg)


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
        if not node.flush(ACK_TIMEOUT_S):
            node.get_logger().warning(f"some samples not acknowledged after {ACK_TIMEOUT_S} s")
        node.get_logger().info(f"published {node.periods_published} odometry periods, the last at "
                               f"{node.sim.t_ns * 1e-9:.3f} s")
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    sys.exit(1 if node.crashed else 0)


if __name__ == "__main__":
    main()
