"""dynamics_node: the simulated quadrotor, the /clock source, in lockstep with the vision loop.

A short steady-clock timer advances the simulation in odometry periods (10 ms sim), at most
``max_periods_per_callback`` of them and ``wall_budget_s`` per callback, so /setpoint callbacks
interleave, the node can share one executor with the rest of the system, and no burst exceeds
a depth-10 subscriber queue. At every vision instant t_k it publishes the state at
t_k and (lockstep) holds until a /setpoint stamped t_k arrives or ``lockstep_timeout_s``.
"""
from __future__ import annotations

import math
import os
import signal
import sys
import threading
import time

import rclpy
import yaml
from ament_index_python.packages import get_package_share_directory
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rclpy.duration import Duration
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import Range

from corridor_world.scene import load_scene
from quad_dynamics.params import NoiseParams, load_gains, load_vehicle
from quad_dynamics.sim import Crash, QuadrotorSim

QOS = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
STATUS_NAME = "dynamics_node: simulator"
YAW_ONLY_TOL = 1e-3
ACK_TIMEOUT_S = 2.0


def stamp_ns(stamp) -> int:
    """builtin_interfaces/Time as integer nanoseconds."""
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def fill_stamp(stamp, t_ns: int) -> None:
    stamp.sec, stamp.nanosec = divmod(t_ns, 1_000_000_000)


def setpoint_problem(msg: PoseStamped, position, max_distance: float, z_range) -> str | None:
    """Why a /setpoint is unusable (None if it is fine)."""
    if msg.header.frame_id != "world":
        return f"frame_id '{msg.header.frame_id}' is not 'world'"
    p, q = msg.pose.position, msg.pose.orientation
    values = (p.x, p.y, p.z, q.x, q.y, q.z, q.w)
    if not all(math.isfinite(v) for v in values):
        return "non-finite value"
    norm = math.sqrt(q.x**2 + q.y**2 + q.z**2 + q.w**2)
    if abs(norm - 1.0) > 1e-3:
        return f"orientation is not a unit quaternion (norm {norm:.4f})"
    if abs(q.x) > YAW_ONLY_TOL or abs(q.y) > YAW_ONLY_TOL:
        return "orientation is not yaw-only"
    if not z_range[0] <= p.z <= z_range[1]:
        return f"z {p.z:.2f} m outside [{z_range[0]}, {z_range[1]}] m"
    dist = math.dist((p.x, p.y, p.z), position)
    if dist > max_distance:
        return f"{dist:.2f} m from the vehicle (max {max_distance} m)"
    return None


class DynamicsNode(Node):
    """Maps parameters, topics and time onto quad_dynamics.sim.QuadrotorSim."""

    def __init__(self, **kwargs) -> None:
        super().__init__("dynamics_node", **kwargs)
        path = os.path.join(get_package_share_directory("quad_dynamics"), "config", "dynamics_node.yaml")
        with open(path) as f:
            defaults = yaml.safe_load(f)["dynamics_node"]["ros__parameters"]
        self.declare_parameters("", list(defaults.items()))
        p = self.p = {name: self.get_parameter(name).value for name in defaults}
        noise = NoiseParams(p["noise_position_m"], p["noise_attitude_rad"], p["noise_velocity_mps"],
                            p["noise_rate_radps"])
        self.sim = QuadrotorSim(
            load_vehicle(p["vehicle_file"]), load_gains(p["gains"], p["vehicle_file"]),
            dt_s=p["physics_dt_s"], noise=noise, seed=p["seed"], start=tuple(p["start_pose"]))
        self.scene = load_scene(p["scene"])
        self.odom_ns = round(1e9 / p["odom_rate_hz"])
        self.vision_ns = round(p["vision_period_s"] * 1e9)
        self.clock_ns = round(1e9 / p["clock_rate_hz"])
        if self.odom_ns % self.sim.dt_ns or self.vision_ns % self.odom_ns or self.clock_ns % self.odom_ns:
            raise ValueError("odometry period must be a multiple of physics_dt_s; vision_period_s and the "
                             "clock period must be multiples of the odometry period")
        self.steps_per_odom = self.odom_ns // self.sim.dt_ns
        self.counters = {"lockstep_waits": 0, "lockstep_timeouts": 0, "setpoints_accepted": 0,
                         "setpoints_rejected": 0}
        self.crash: Crash | None = None
        self.periods_published = 0
        self.finished = False
        self.running = False
        self.holding_ns: int | None = None
        self._created = time.monotonic()
        self._publisher_seen: float | None = None
        self._wall0 = 0.0
        self.clock_pub = self.create_publisher(ClockMsg, "/clock", QOS)
        self.gt_pub = self.create_publisher(Odometry, "/ground_truth/odom", QOS)
        self.odom_pub = self.create_publisher(Odometry, "/odom", QOS)
        self.range_pub = self.create_publisher(Range, "/range/front", QOS)
        self.diag_pub = self.create_publisher(DiagnosticArray, "/diagnostics", QOS)
        self._messages(noise)
        self.create_subscription(PoseStamped, "/setpoint", self.on_setpoint, QOS)
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.step_timer = self.create_timer(p["timer_period_s"], self.on_timer, clock=steady)
        # while holding, the step timer is off (no CPU taken from the renderer); this one times out
        self.hold_timer = self.create_timer(p["lockstep_timeout_s"], self.on_hold_timeout, clock=steady,
                                            autostart=False)
        self.get_logger().info(
            f"gains '{p['gains']}', scene '{self.scene.name}', start {list(p['start_pose'])}, "
            f"lockstep {p['lockstep']} (vision period {p['vision_period_s']} s)")

    @property
    def crashed(self) -> bool:
        return self.crash is not None

    @property
    def done(self) -> bool:
        return self.crashed or self.finished

    # --- /setpoint ------------------------------------------------------------------------------

    def on_setpoint(self, msg: PoseStamped) -> None:
        t = stamp_ns(msg.header.stamp)
        problem = setpoint_problem(msg, self.sim.state[:3], self.p["setpoint_max_distance_m"],
                                   self.p["setpoint_z_range_m"])
        if problem:
            self.counters["setpoints_rejected"] += 1
            self.get_logger().warning(f"/setpoint stamped {t * 1e-9:.3f} s rejected: {problem}; keeping the last one")
        else:
            q, pos = msg.pose.orientation, msg.pose.position
            self.sim.set_setpoint(pos.x, pos.y, pos.z, 2.0 * math.atan2(q.z, q.w))
            self.counters["setpoints_accepted"] += 1
        if self.holding_ns is not None and t == self.holding_ns:
            self.release_hold()

    # --- stepping ----------------------------------------------------------------------------------

    def on_timer(self) -> None:
        if self.done:
            return
        now = time.monotonic()
        if not self.running:
            if self.startup_complete(now):
                self.running = True
                self._wall0 = now
                self.publish_state()
                if not self.check_crash():
                    self.at_vision_instant()
            return
        deadline = now + self.p["wall_budget_s"]
        for _ in range(self.p["max_periods_per_callback"]):
            if time.monotonic() >= deadline:
                return
            if self.holding_ns is not None:
                return
            if not self.p["lockstep"] and self.sim.t_ns >= (time.monotonic() - self._wall0) * \
                    self.p["real_time_factor"] * 1e9:
                return
            self.sim.step(self.steps_per_odom)
            self.publish_state()
            if self.check_crash():
                return
            if self.p["max_sim_time_s"] > 0.0 and self.sim.t_ns >= round(self.p["max_sim_time_s"] * 1e9):
                self.finished = True
                self.publish_diagnostics()
                self.get_logger().info(f"max_sim_time_s reached at {self.sim.t_ns * 1e-9:.3f} s")
                return
            if self.sim.t_ns % self.vision_ns == 0:
                self.at_vision_instant()

    def startup_complete(self, now: float) -> bool:
        """Before t_0: a /setpoint publisher (or the startup timeout), then the settle time."""
        if self._publisher_seen is None:
            if self.count_publishers("/setpoint") > 0:
                self._publisher_seen = now
            elif now - self._created > self.p["startup_timeout_s"]:
                self.get_logger().warning(f"no /setpoint publisher after {self.p['startup_timeout_s']} s; starting")
                self._publisher_seen = now - self.p["startup_settle_s"]
            else:
                return False
        return now - self._publisher_seen >= self.p["startup_settle_s"]

    def at_vision_instant(self) -> None:
        self.publish_diagnostics()
        if self.p["lockstep"]:
            self.holding_ns = self.sim.t_ns
            self.counters["lockstep_waits"] += 1
            self.step_timer.cancel()
            self.hold_timer.reset()

    def release_hold(self) -> None:
        self.holding_ns = None
        self.hold_timer.cancel()
        if not self.done:
            self.step_timer.reset()

    def on_hold_timeout(self) -> None:
        if self.holding_ns is None:
            return
        self.counters["lockstep_timeouts"] += 1
        self.get_logger().warning(
            f"lockstep: no /setpoint stamped {self.holding_ns * 1e-9:.3f} s after {self.p['lockstep_timeout_s']} s"
            f" (timeout {self.counters['lockstep_timeouts']}); continuing with the last setpoint")
        self.release_hold()
        self.publish_diagnostics()

    def check_crash(self) -> bool:
        sim = self.sim
        reason = sim.crash_reason(self.p["floor_contact_height_m"],
                                  self.scene.height - self.p["ceiling_contact_margin_m"])
        if reason is None and self.scene.wall_clearance(sim.state[:2]) < self.p["collision_radius_m"]:
            reason = "wall contact"
        if reason is None:
            return False
        self.crash = sim.crash(reason)
        self.get_logger().error(f"CRASH: {self.crash.describe()}")
        self.publish_diagnostics()
        return True

    # --- publishing -----------------------------------------------------------------------------

    def _messages(self, noise: NoiseParams) -> None:
        """The state messages, built once: each period only fills in what changes."""
        self.clock_msg = ClockMsg()
        self.odom_msg = self._odometry_template([noise.position**2] * 3 + [noise.attitude**2] * 3,
                                                [noise.velocity**2] * 3 + [noise.rate**2] * 3)
        self.gt_msg = self._odometry_template([0.0] * 6, [0.0] * 6)
        self.range_msg = Range(radiation_type=Range.INFRARED, field_of_view=float(self.p["range_fov_rad"]),
                               min_range=float(self.p["range_min_m"]), max_range=float(self.p["range_max_m"]))
        self.range_msg.header.frame_id = "base_link"

    @staticmethod
    def _odometry_template(pose_var: list[float], twist_var: list[float]) -> Odometry:
        msg = Odometry()
        msg.header.frame_id, msg.child_frame_id = "world", "base_link"
        for i in range(6):
            msg.pose.covariance[7 * i] = pose_var[i]
            msg.twist.covariance[7 * i] = twist_var[i]
        return msg

    def _fill_odometry(self, msg: Odometry, s) -> Odometry:
        fill_stamp(msg.header.stamp, self.sim.t_ns)
        pose, twist = msg.pose.pose, msg.twist.twist
        pose.position.x, pose.position.y, pose.position.z = s[0], s[1], s[2]
        o = pose.orientation
        o.x, o.y, o.z, o.w = QuadrotorSim.quaternion(s)
        v = QuadrotorSim.body_velocity(s)
        twist.linear.x, twist.linear.y, twist.linear.z = float(v[0]), float(v[1]), float(v[2])
        twist.angular.x, twist.angular.y, twist.angular.z = s[9], s[10], s[11]
        return msg

    def publish_state(self) -> None:
        """/clock (at its own rate and every vision instant), /odom, /range/front, then
        /ground_truth/odom (the renderer's trigger) at the current sim time: what the vehicle
        measures is out before the chain that ends in /setpoint starts."""
        s, t_ns = self.sim.state, self.sim.t_ns
        self.periods_published += 1
        if t_ns % self.clock_ns == 0 or t_ns % self.vision_ns == 0:
            fill_stamp(self.clock_msg.clock, t_ns)
            self.clock_pub.publish(self.clock_msg)
        self.odom_pub.publish(self._fill_odometry(self.odom_msg, self.sim.measured))
        rng = self.range_msg
        fill_stamp(rng.header.stamp, t_ns)
        d = self.scene.range_along(s[:2], s[3]) if all(math.isfinite(a) for a in s[:4]) else math.inf
        rng.range = d if d <= rng.max_range else math.inf
        self.range_pub.publish(rng)
        self.gt_pub.publish(self._fill_odometry(self.gt_msg, s))

    def flush(self, timeout_s: float) -> bool:
        """True once every subscriber acknowledged every message published so far."""
        deadline = time.monotonic() + timeout_s
        return all(pub.wait_for_all_acked(Duration(seconds=max(0.0, deadline - time.monotonic())))
                   for pub in (self.clock_pub, self.odom_pub, self.range_pub, self.gt_pub, self.diag_pub))

    def publish_diagnostics(self) -> None:
        s = self.sim.state
        st = DiagnosticStatus(name=STATUS_NAME, hardware_id="quad_dynamics")
        if self.crash:
            st.level, st.message = DiagnosticStatus.ERROR, f"crashed: {self.crash.describe()}"
        elif self.counters["lockstep_timeouts"]:
            st.level, st.message = DiagnosticStatus.WARN, f"{self.counters['lockstep_timeouts']} lockstep timeouts"
        else:
            st.level, st.message = DiagnosticStatus.OK, "running"
        values = {"sim_time_s": f"{self.sim.t_ns * 1e-9:.3f}", **{k: str(v) for k, v in self.counters.items()},
                  "crashed": str(self.crashed).lower(), "gains": self.p["gains"],
                  "position": ", ".join(f"{a:.3f}" for a in s[:3]), "yaw": f"{s[3]:.4f}",
                  "peak_rotor_speed": f"{self.sim.peak_omega:.1f}"}
        st.values = [KeyValue(key=k, value=v) for k, v in values.items()]
        msg = DiagnosticArray(status=[st])
        fill_stamp(msg.header.stamp, self.sim.t_ns)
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
