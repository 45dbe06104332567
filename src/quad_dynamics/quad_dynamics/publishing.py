"""What dynamics_node publishes: the clock, the state, the sensors and its status (the ROS edge).

Per odometry period, in this order: /clock (at its own rate and every vision instant), the
sensors' period means (/imu/data, /flow/velocity, /range/down; inertial profiles only), /odom
(the estimate, with the navigation's own covariances), /range/front, then /ground_truth/odom
(the renderer's trigger): what the vehicle measures is out before the chain that ends in
/setpoint starts. The messages are built once and only their changing fields are refilled.
"""
from __future__ import annotations

import math
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import TwistWithCovarianceStamped
from nav_msgs.msg import Odometry
from rclpy.duration import Duration
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import Imu, Range

from fisheye_camera import contract
from fisheye_camera.messages import set_stamp
from fisheye_camera.mount import BASE_FRAME, WORLD_FRAME
from fisheye_camera.ros import QOS

from .lockstep import STOP_LANDED, Lockstep, Phase
from .node_messages import SensorMessages, fill_covariances, fill_odometry
from .params import InertialSensors
from .sim import Crash, QuadrotorSim
from .state import HORIZONTAL, POSITION, POSITION_YAW, YAW


class StatePublisher:
    """dynamics_node's publishers and messages (module docstring)."""

    def __init__(self, node, p: dict, profile, clock_ns: int, vision_ns: int, odom_ns: int) -> None:
        self.p, self.clock_ns, self.vision_ns = p, clock_ns, vision_ns
        self.clock_pub = node.create_publisher(ClockMsg, contract.CLOCK, QOS)
        self.gt_pub = node.create_publisher(Odometry, contract.GROUND_TRUTH, QOS)
        self.odom_pub = node.create_publisher(Odometry, contract.ODOM, QOS)
        self.range_pub = node.create_publisher(Range, contract.RANGE_FRONT, QOS)
        self.diag_pub = node.create_publisher(DiagnosticArray, contract.DIAGNOSTICS, QOS)
        limits = (p["range_fov_rad"], p["range_min_m"], p["range_max_m"])
        self.sensor_pubs = ()
        if isinstance(profile, InertialSensors):
            self.sensors = SensorMessages(profile, odom_ns * 1e-9, limits)
            self.sensor_pubs = (node.create_publisher(Imu, contract.IMU, QOS),
                                node.create_publisher(TwistWithCovarianceStamped, contract.FLOW, QOS),
                                node.create_publisher(Range, contract.RANGE_DOWN, QOS))
        self.clock_msg = ClockMsg()
        self.odom_msg, self.gt_msg = Odometry(), Odometry()
        for msg in (self.odom_msg, self.gt_msg):
            msg.header.frame_id, msg.child_frame_id = WORLD_FRAME, BASE_FRAME
        self.range_msg = Range(radiation_type=Range.INFRARED, field_of_view=float(limits[0]),
                               min_range=float(limits[1]), max_range=float(limits[2]))
        self.range_msg.header.frame_id = BASE_FRAME
        self.periods = 0

    def state(self, sim: QuadrotorSim, scene) -> None:
        """One odometry period's messages (module docstring)."""
        s, t_ns = sim.state, sim.t_ns
        self.periods += 1
        if t_ns % self.clock_ns == 0 or t_ns % self.vision_ns == 0:
            set_stamp(self.clock_msg.clock, t_ns)
            self.clock_pub.publish(self.clock_msg)
        for sample in sim.take_samples():
            for pub, msg in zip(self.sensor_pubs, self.sensors.fill(sample)):
                pub.publish(msg)
        odom = fill_odometry(self.odom_msg, sim.measured, t_ns)
        fill_covariances(odom, *sim.navigation.covariances())
        self.odom_pub.publish(odom)
        rng = self.range_msg
        set_stamp(rng.header.stamp, t_ns)
        d = scene.range_along(s[HORIZONTAL], s[YAW]) if all(map(math.isfinite, s[POSITION_YAW])) else math.inf
        rng.range = d if d <= rng.max_range else math.inf
        self.range_pub.publish(rng)
        self.gt_pub.publish(fill_odometry(self.gt_msg, s, t_ns))

    def status(self, sim: QuadrotorSim, ls: Lockstep, crash: Crash | None, fused: dict | None) -> None:
        """The simulator's status on /diagnostics (docs/INTERFACES.md, "Topics"); ``fused``: the
        fused filter's counters and start, if it runs."""
        s = sim.state
        st = DiagnosticStatus(name=contract.SIMULATOR_STATUS, hardware_id="quad_dynamics")
        if crash:
            st.level, st.message = DiagnosticStatus.ERROR, f"crashed: {crash.describe()}"
        elif ls.counters["lockstep_timeouts"]:
            st.level, st.message = DiagnosticStatus.WARN, f"{ls.counters['lockstep_timeouts']} lockstep timeouts"
        elif ls.phase is Phase.STOPPED:
            st.level, st.message = DiagnosticStatus.OK, f"stopped: {ls.stop_reason}"
        else:
            st.level, st.message = DiagnosticStatus.OK, "running"
        values = {"sim_time_s": f"{sim.t_ns * 1e-9:.3f}", **{k: str(v) for k, v in ls.counters.items()},
                  "crashed": str(crash is not None).lower(), "gains": self.p["gains"],
                  "noise_profile": self.p["noise_profile"], "navigation": self.p["navigation"],
                  "position": ", ".join(f"{a:.3f}" for a in s[POSITION]), "yaw": f"{s[YAW]:.4f}",
                  "peak_rotor_speed": f"{sim.peak_omega:.1f}"}
        if fused is not None:
            values["vision_latency_s"] = repr(float(self.p["vision_latency_s"]))
            values.update((k, str(v)) for k, v in fused.items())
        if ls.stopped_at_ns is not None:
            values["stopped_at_s"] = f"{ls.stopped_at_ns * 1e-9:.3f}"
        if ls.stop_reason == STOP_LANDED:
            values["landed_at_s"] = f"{ls.stopped_at_ns * 1e-9:.3f}"
        st.values = [KeyValue(key=k, value=v) for k, v in values.items()]
        msg = DiagnosticArray(status=[st])
        set_stamp(msg.header.stamp, sim.t_ns)
        self.diag_pub.publish(msg)

    def flush(self, timeout_s: float) -> bool:
        """True once every subscriber acknowledged every message published so far."""
        deadline = time.monotonic() + timeout_s
        pubs = (self.clock_pub, self.odom_pub, self.range_pub, self.gt_pub, self.diag_pub, *self.sensor_pubs)
        return all(pub.wait_for_all_acked(Duration(seconds=max(0.0, deadline - time.monotonic()))) for pub in pubs)
