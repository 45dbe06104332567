"""dynamics_node in-process: lockstep, frames, /range/front, bad setpoints, the estimate on /odom,
the stop after mission complete, crash, exit code."""
import math
import os
import subprocess
import time

import pytest
import rclpy
from ament_index_python.packages import get_package_prefix
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock as ClockMsg
from scipy.spatial.transform import Rotation
from sensor_msgs.msg import Range

from fisheye_camera import contract
from fisheye_camera.messages import stamp_ns
from fisheye_camera.ros import QOS
from quad_dynamics.node import DynamicsNode
from quad_dynamics.state import POSITION, VZ, YAW, Z

VISION_NS = 200_000_000  # 0.2 s vision period in these tests
SUB_QOS = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)


def setpoint_msg(t_ns, x, y, z, yaw=0.0, frame="world", quat=None) -> PoseStamped:
    msg = PoseStamped()
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(t_ns, 1_000_000_000)
    msg.header.frame_id = frame
    msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = float(x), float(y), float(z)
    q = quat if quat is not None else (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
    o = msg.pose.orientation
    o.x, o.y, o.z, o.w = q
    return msg


class FakePlanner(Node):
    """Answers every vision instant seen on /ground_truth/odom with a /setpoint stamped t_k."""

    def __init__(self, context, target=(1.0, 0.0, 1.5, 0.0), withhold=(), advance=0.0):
        super().__init__("fake_planner", context=context)
        self.target = target
        self.advance = advance  # x of the target grows by this at every instant, m
        self.withhold = set(withhold)  # instants (ns) not answered until release()
        self.pending: list[int] = []
        self.odom: list[Odometry] = []
        self.estimates: list[Odometry] = []
        self.ranges: list[Range] = []
        self.clock_ns: list[int] = []
        self.diags: list[DiagnosticArray] = []
        self.pub = self.create_publisher(PoseStamped, "/setpoint", QOS)
        self.create_subscription(Odometry, "/ground_truth/odom", self.on_odom, SUB_QOS)
        self.create_subscription(Odometry, "/odom", self.estimates.append, SUB_QOS)
        self.create_subscription(Range, "/range/front", self.ranges.append, SUB_QOS)
        self.create_subscription(ClockMsg, "/clock", lambda m: self.clock_ns.append(stamp_ns(m.clock)), SUB_QOS)
        self.create_subscription(DiagnosticArray, "/diagnostics", self.diags.append, SUB_QOS)

    def on_odom(self, msg: Odometry) -> None:
        self.odom.append(msg)
        t = stamp_ns(msg.header.stamp)
        if t % VISION_NS == 0:
            x, y, z, yaw = self.target
            self.target = (x + self.advance, y, z, yaw)
            if t in self.withhold:
                self.pending.append(t)
            else:
                self.pub.publish(setpoint_msg(t, *self.target))

    def release(self) -> None:
        for t in self.pending:
            self.pub.publish(setpoint_msg(t, *self.target))
        self.pending.clear()

    def last_values(self) -> dict:
        mine = [d for d in self.diags if d.status and d.status[0].name == contract.SIMULATOR_STATUS]
        return {kv.key: kv.value for kv in mine[-1].status[0].values} if mine else {}


@pytest.fixture
def ros():
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    ex = SingleThreadedExecutor(context=ctx)
    nodes = []

    def add(node):
        nodes.append(node)
        ex.add_node(node)
        return node

    yield ctx, ex, add
    for n in nodes:
        ex.remove_node(n)
        n.destroy_node()
    ex.shutdown()
    rclpy.shutdown(context=ctx)


def dynamics(ctx, **overrides) -> DynamicsNode:
    params = dict(vision_period_s=VISION_NS * 1e-9, startup_settle_s=0.2, startup_timeout_s=5.0,
                  lockstep_timeout_s=10.0, noise_profile="ideal")
    params.update(overrides)
    return DynamicsNode(context=ctx, parameter_overrides=[Parameter(k, value=v) for k, v in params.items()])


def spin_until(ex, cond, timeout=20.0) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if cond():
            return True
        ex.spin_once(timeout_sec=0.01)
    return cond()


def gt_time(planner) -> int:
    return stamp_ns(planner.odom[-1].header.stamp) if planner.odom else -1


def test_clock_at_its_rate_and_every_vision_instant(ros):
    ctx, ex, add = ros
    planner = add(FakePlanner(ctx))
    add(dynamics(ctx, clock_rate_hz=4.0))
    assert spin_until(ex, lambda: gt_time(planner) >= 1_000_000_000)
    spin_until(ex, lambda: planner.clock_ns and planner.clock_ns[-1] >= 1_000_000_000)
    expected = sorted({*range(0, 1_000_000_001, 250_000_000), *range(0, 1_000_000_001, VISION_NS)})
    assert planner.clock_ns[:len(expected)] == expected


def test_lockstep_holds_at_t_k_and_resumes(ros):
    ctx, ex, add = ros
    planner = add(FakePlanner(ctx, withhold={2 * VISION_NS}))
    node = add(dynamics(ctx))
    assert spin_until(ex, lambda: gt_time(planner) == 2 * VISION_NS)
    t_hold = time.monotonic()
    while time.monotonic() - t_hold < 1.0:  # 1 s wall without an answer: sim time must not move
        ex.spin_once(timeout_sec=0.01)
    assert gt_time(planner) == 2 * VISION_NS
    assert max(planner.clock_ns) == 2 * VISION_NS
    assert node.lockstep.hold_ns == 2 * VISION_NS
    planner.release()
    assert spin_until(ex, lambda: gt_time(planner) >= 4 * VISION_NS)
    times = [stamp_ns(m.header.stamp) for m in planner.odom]
    assert times == list(range(0, times[-1] + 1, 10_000_000))  # every 10 ms, 100 Hz, nothing skipped
    assert planner.clock_ns == list(range(0, planner.clock_ns[-1] + 1, 100_000_000))  # clock_rate_hz 10
    assert node.counters["lockstep_timeouts"] == 0
    assert node.counters["lockstep_waits"] >= 4


def test_lockstep_timeout_is_counted_and_the_sim_goes_on(ros):
    ctx, ex, add = ros
    planner = add(FakePlanner(ctx, withhold={VISION_NS}))
    node = add(dynamics(ctx, lockstep_timeout_s=0.3))
    assert spin_until(ex, lambda: gt_time(planner) >= 2 * VISION_NS)
    assert node.counters["lockstep_timeouts"] == 1
    assert spin_until(ex, lambda: planner.last_values().get("lockstep_timeouts") == "1")
    assert planner.diags[-1].status[0].level == DiagnosticStatus.WARN


def test_frames_leave_in_enu_flu_and_range_front(ros):
    ctx, ex, add = ros
    planner = add(FakePlanner(ctx, target=(2.0, 0.0, 1.5, 0.5)))
    add(dynamics(ctx))
    assert spin_until(ex, lambda: len(planner.ranges) > 0)
    assert planner.ranges[0].range == pytest.approx(39.0, abs=1e-6)  # start (1, 0) yaw 0 -> end wall x=40
    assert planner.ranges[0].header.frame_id == "base_link"
    assert spin_until(ex, lambda: gt_time(planner) >= 7_000_000_000, timeout=40.0)
    last = planner.odom[-1]
    assert last.header.frame_id == "world" and last.child_frame_id == "base_link"
    assert last.pose.pose.position.x == pytest.approx(2.0, abs=0.02)  # a +x setpoint moves +x
    assert abs(last.pose.pose.position.y) < 0.02
    q = last.pose.pose.orientation
    R = Rotation.from_quat([q.x, q.y, q.z, q.w])
    assert R.as_euler("ZYX")[0] == pytest.approx(0.5, abs=0.01)
    assert R.apply([1.0, 0.0, 0.0])[1] > 0.4  # positive yaw turns the nose left (+y)
    # heading 0.5 rad from x=2: the ray meets the left wall y=+1.2 at 1.2 / sin(0.5)
    assert planner.ranges[-1].range == pytest.approx(1.2 / math.sin(0.5), abs=0.05)


def test_hover_without_setpoints_holds_the_start_pose(ros):
    ctx, ex, add = ros
    node = add(dynamics(ctx, lockstep=False, real_time_factor=20.0, startup_timeout_s=0.1,
                        startup_settle_s=0.0, start_pose=[3.0, 0.5, 1.2, 0.3]))
    assert spin_until(ex, lambda: node.sim.t_ns >= 3_000_000_000)
    assert math.dist(node.sim.state[POSITION], (3.0, 0.5, 1.2)) < 0.03  # ideal: 5 mm position noise
    assert node.sim.state[YAW] == pytest.approx(0.3, abs=0.01)


def test_bad_setpoints_are_rejected_and_the_last_good_kept(ros):
    ctx, ex, add = ros
    node = add(dynamics(ctx, lockstep=False, startup_timeout_s=0.1, startup_settle_s=0.0))
    pub_node = add(Node("bad_planner", context=ctx))
    pub = pub_node.create_publisher(PoseStamped, "/setpoint", QOS)
    good = setpoint_msg(0, 1.5, 0.2, 1.6, 0.1)
    bad = [
        setpoint_msg(0, float("nan"), 0.0, 1.5),
        setpoint_msg(0, 1.0, 0.0, float("inf")),
        setpoint_msg(0, 1.0, 0.0, 1.5, frame="map"),
        setpoint_msg(0, 1e6, 0.0, 1.5),
        setpoint_msg(0, 1.0, 0.0, 50.0),
        setpoint_msg(0, 1.0, 0.0, 1.5, quat=(0.1, 0.0, 0.0, math.sqrt(1 - 0.01))),  # roll: not yaw-only
        setpoint_msg(0, 1.0, 0.0, 1.5, quat=(0.0, 0.0, 0.0, 2.0)),
    ]
    assert spin_until(ex, lambda: pub.get_subscription_count() > 0)
    pub.publish(good)
    assert spin_until(ex, lambda: node.counters["setpoints_accepted"] == 1)
    for m in bad:
        pub.publish(m)
    assert spin_until(ex, lambda: node.counters["setpoints_rejected"] == len(bad))
    assert node.counters["setpoints_accepted"] == 1
    sp = node.sim.setpoint
    assert sp[:3] == (1.5, 0.2, 1.6) and sp[3] == pytest.approx(0.1, abs=1e-12)


def test_crash_on_floor_contact_is_reported(ros):
    ctx, ex, add = ros
    planner = add(FakePlanner(ctx, target=(1.0, 0.0, 0.0, 0.0)))  # descend onto the floor
    # it touches at 0.16 m/s: faster than this touchdown allows, so a crash
    node = add(dynamics(ctx, start_pose=[1.0, 0.0, 0.5, 0.0], touchdown_max_speed_mps=0.05))
    assert spin_until(ex, lambda: node.crashed, timeout=30.0)
    assert node.crash.reason == "floor contact"
    assert node.sim.state[Z] <= 0.1
    assert spin_until(ex, lambda: planner.last_values().get("crashed") == "true")
    assert planner.diags[-1].status[0].level == DiagnosticStatus.ERROR
    t = node.sim.t_ns
    for _ in range(50):
        ex.spin_once(timeout_sec=0.01)
    assert node.sim.t_ns == t  # stopped stepping


def test_a_gentle_descent_onto_the_floor_is_a_landing_not_a_crash(ros):
    """The setpoint on the floor, the touchdown at 0.16 m/s and level: landed, the rotors stopped, the
    stepping stopped (stopped_at_s, landed_at_s), the process left to the supervisor's signal."""
    ctx, ex, add = ros
    planner = add(FakePlanner(ctx, target=(1.0, 0.0, 0.0, 0.0)))
    node = add(dynamics(ctx, start_pose=[1.0, 0.0, 0.5, 0.0]))
    assert spin_until(ex, lambda: "landed_at_s" in planner.last_values(), timeout=30.0)
    values = planner.last_values()
    assert not node.crashed and not node.done and values["crashed"] == "false"
    assert node.lockstep.stop_reason == "landed" and values["stopped_at_s"] == values["landed_at_s"]
    assert 1.0 < float(values["landed_at_s"]) < 2.5  # 0.4 m down, the last 0.1 m slowly
    assert node.sim.omega == (0.0, 0.0, 0.0, 0.0) and node.sim.state[Z] <= 0.1
    assert -0.5 <= node.sim.state[VZ] < 0.0
    t = node.sim.t_ns
    for _ in range(50):
        ex.spin_once(timeout_sec=0.01)
    assert node.sim.t_ns == t


def test_crash_on_wall_contact(ros):
    ctx, ex, add = ros
    node = add(dynamics(ctx, lockstep=False, real_time_factor=50.0, startup_timeout_s=0.1, startup_settle_s=0.0,
                        start_pose=[5.0, 0.8, 1.5, 0.0]))  # 0.4 m from the left wall, radius 0.48
    assert spin_until(ex, lambda: node.crashed)
    assert node.crash.reason == "wall contact"


def test_executable_exits_1_on_crash():
    exe = os.path.join(get_package_prefix("quad_dynamics"), "lib", "quad_dynamics", "dynamics_node")
    proc = subprocess.run(
        [exe, "--ros-args", "-p", "start_pose:=[1.0, 0.0, 0.05, 0.0]", "-p", "startup_timeout_s:=0.1",
         "-p", "startup_settle_s:=0.0", "-p", "lockstep:=false"],
        capture_output=True, text=True, timeout=60)
    assert proc.returncode == 1
    assert "CRASH: floor contact" in proc.stderr + proc.stdout


def test_lockstep_run_with_noise_is_reproducible():
    def run() -> list[tuple]:
        ctx = rclpy.Context()
        rclpy.init(context=ctx)
        ex = SingleThreadedExecutor(context=ctx)
        planner = FakePlanner(ctx, target=(1.0, 0.3, 1.7, 0.2), advance=0.3)
        node = dynamics(ctx, seed=4, noise_profile="mems")
        for n in (planner, node):
            ex.add_node(n)
        try:
            assert spin_until(ex, lambda: gt_time(planner) >= 1_500_000_000)
            assert planner.odom[150].pose.pose.position.x > 2.0  # it followed the advancing target
            assert spin_until(ex, lambda: len(planner.estimates) >= 151)
            return [(stamp_ns(m.header.stamp), m.pose.pose.position.x, m.pose.pose.position.y,
                     m.pose.pose.position.z, m.pose.pose.orientation.z, m.pose.covariance[35])
                    for m in planner.odom[:151] + planner.estimates[:151]]
        finally:
            for n in (planner, node):
                ex.remove_node(n)
                n.destroy_node()
            ex.shutdown()
            rclpy.shutdown(context=ctx)

    a, b = run(), run()
    assert len(a) == 302 and a == b
    truth, estimate = a[:151], a[151:]
    assert [e[0] for e in estimate] == [t[0] for t in truth]
    assert 0.0 < max(abs(e[1] - t[1]) for t, e in zip(truth, estimate)) < 0.1  # /odom is an estimate


def test_a_rejected_setpoint_at_t_k_does_not_release_the_hold(ros):
    ctx, ex, add = ros
    planner = add(FakePlanner(ctx, withhold={2 * VISION_NS}))
    node = add(dynamics(ctx))
    assert spin_until(ex, lambda: node.lockstep.hold_ns == 2 * VISION_NS)
    planner.pub.publish(setpoint_msg(2 * VISION_NS, 1.0, 0.0, 1.5, frame="map"))
    planner.pub.publish(setpoint_msg(2 * VISION_NS, float("nan"), 0.0, 1.5))
    assert spin_until(ex, lambda: node.counters["setpoints_rejected"] == 2)
    t_hold = time.monotonic()
    while time.monotonic() - t_hold < 0.5:
        ex.spin_once(timeout_sec=0.01)
    assert gt_time(planner) == 2 * VISION_NS and node.lockstep.hold_ns == 2 * VISION_NS
    planner.release()
    assert spin_until(ex, lambda: gt_time(planner) >= 3 * VISION_NS)
    assert node.counters["lockstep_timeouts"] == 0 and node.counters["setpoints_rejected"] == 2


def mission_status(t_ns: int, message: str) -> DiagnosticArray:
    msg = DiagnosticArray(status=[DiagnosticStatus(name=contract.PLANNER_STATUS, message=message)])
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(t_ns, 1_000_000_000)
    return msg


def test_after_mission_complete_it_stops_at_the_next_vision_instant(ros):
    ctx, ex, add = ros
    planner = add(FakePlanner(ctx, advance=0.2))
    node = add(dynamics(ctx))
    diag = planner.create_publisher(DiagnosticArray, contract.DIAGNOSTICS, QOS)
    assert spin_until(ex, lambda: gt_time(planner) >= 2 * VISION_NS)
    diag.publish(mission_status(2 * VISION_NS, "flying"))
    diag.publish(mission_status(3 * VISION_NS, "mission complete"))
    assert spin_until(ex, lambda: planner.last_values().get("stopped_at_s") == "0.800")
    t_stop = time.monotonic()
    while time.monotonic() - t_stop < 0.5:
        ex.spin_once(timeout_sec=0.01)
    assert gt_time(planner) == 4 * VISION_NS and node.sim.t_ns == 4 * VISION_NS
    assert not node.done  # it waits for the supervisor's signal
    assert planner.diags[-1].status[0].message == "stopped: mission complete"

