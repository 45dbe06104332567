"""planner_node in process: an accepted frame is answered once its corridor pose came, the
setpoint is pulled to the centre line, and a frame without one is dead-reckoned and counted."""
from __future__ import annotations

import math
import time

import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from nav_msgs.msg import Odometry
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from scipy.spatial.transform import Rotation

from fisheye_camera import contract
from fisheye_camera.messages import set_stamp
from fisheye_camera.mount import R_BASE_CAM
from fisheye_camera.ros import QOS
from setpoint_planner.node import PlannerNode


def stamped(msg, t_ns: int):
    set_stamp(msg.header.stamp, t_ns)
    return msg


@pytest.fixture
def harness():
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = PlannerNode(context=ctx, parameter_overrides=[Parameter("scene", value="two_corridors"),
                                                         Parameter("centre_first_holds", value=0)])  # no start wait
    peer = rclpy.create_node("planner_test_peer", context=ctx)
    pubs = {t: peer.create_publisher(m, t, QOS) for t, m in (
        (contract.ODOM, Odometry), (contract.VP_POSE, PoseStamped), (contract.VP_STATUS, DiagnosticArray),
        (contract.VP_CORRIDOR, PoseWithCovarianceStamped))}
    setpoints, diags = [], []
    peer.create_subscription(PoseStamped, contract.SETPOINT, setpoints.append, QOS)
    peer.create_subscription(DiagnosticArray, contract.DIAGNOSTICS, lambda m: diags.extend(
        s for s in m.status if s.name == contract.PLANNER_STATUS), QOS)
    executor = SingleThreadedExecutor(context=ctx)
    executor.add_node(node)
    executor.add_node(peer)

    def spin_until(done, timeout: float = 10.0) -> bool:
        deadline = time.monotonic() + timeout
        while not done() and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        return done()

    assert spin_until(lambda: min(p.get_subscription_count() for p in pubs.values()) > 0)
    odom = Odometry()
    odom.pose.pose.position.x, odom.pose.pose.position.y, odom.pose.pose.position.z = 5.0, 0.3, 1.5
    odom.pose.pose.orientation.w = 1.0
    pubs[contract.ODOM].publish(stamped(odom, 0))
    assert spin_until(lambda: node.odom_raw is not None)
    yield node, pubs, setpoints, diags, spin_until
    executor.shutdown()
    node.destroy_node()
    peer.destroy_node()
    rclpy.shutdown(context=ctx)


def accepted_frame(pubs, t_ns: int) -> None:
    status = DiagnosticArray(status=[DiagnosticStatus(level=DiagnosticStatus.OK, message="accepted")])
    pubs[contract.VP_STATUS].publish(stamped(status, t_ns))
    pose = PoseStamped()
    x, y, z, w = Rotation.from_matrix(R_BASE_CAM.T).as_quat()  # level, facing +x: (R_world_base R_base_cam)^T
    pose.pose.orientation.x, pose.pose.orientation.y, pose.pose.orientation.z, pose.pose.orientation.w = x, y, z, w
    pubs[contract.VP_POSE].publish(stamped(pose, t_ns))


def corridor(t_ns: int, lateral: float, end: float | None) -> PoseWithCovarianceStamped:
    msg = stamped(PoseWithCovarianceStamped(), t_ns)
    msg.header.frame_id = "corridor_+x"
    msg.pose.pose.position.x = end if end is not None else math.nan
    msg.pose.pose.position.y = lateral
    msg.pose.pose.orientation.z = 2.4  # the tracked width
    cov = [0.0] * 36
    cov[contract.CORRIDOR_END] = 1e-4 if end is not None else -1.0
    cov[contract.CORRIDOR_LATERAL] = cov[contract.CORRIDOR_WIDTH] = 1e-4
    msg.pose.covariance = cov
    return msg


def test_accepted_frame_waits_for_its_corridor_pose_and_is_centred(harness):
    node, pubs, setpoints, diags, spin_until = harness
    accepted_frame(pubs, 1_000_000_000)
    spin_until(lambda: bool(setpoints), timeout=1.0)
    assert not setpoints  # status and pose alone: the corridor pose is still due
    pubs[contract.VP_CORRIDOR].publish(corridor(1_000_000_000, 0.3, 20.0))
    assert spin_until(lambda: len(setpoints) == 1)
    sp = setpoints[0].pose.position
    assert (sp.x, sp.y, sp.z) == pytest.approx((6.0, 0.0, 1.5), abs=1e-6)  # one step ahead, on the centre line
    assert node.planner.end_wall[0] == pytest.approx(25.0, abs=1e-6) and node.safety.width_m == pytest.approx(2.4)
    # Next frame: rejected, then accepted with nothing usable: dead-reckoned from the first.
    pubs[contract.VP_STATUS].publish(stamped(DiagnosticArray(status=[DiagnosticStatus(
        level=DiagnosticStatus.WARN, message="rejected: few_planes")]), 2_000_000_000))
    accepted_frame(pubs, 3_000_000_000)
    pubs[contract.VP_CORRIDOR].publish(corridor(3_000_000_000, math.nan, None))
    assert spin_until(lambda: len(setpoints) == 3 and len(diags) >= 3)
    values = {kv.key: kv.value for kv in diags[-1].values}
    assert values["corridor_fixes"] == "1" and values["corridor_dead_reckoned"] == "2"
    assert values["turn_trigger"] == "vision" and values["lateral_source"] == "vision"
    assert setpoints[-1].pose.position.y == pytest.approx(0.0, abs=1e-6)


def test_a_silent_vision_chain_still_lands_on_the_odometry_stamps(harness):
    """No status, pose or render report ever (a hung renderer: the lockstep times out at every instant):
    the planner answers nothing until vision_timeout_s (5 s) has passed since the first instant, then
    answers each vision instant from /odom alone with the landing setpoint."""
    node, pubs, setpoints, diags, spin_until = harness
    odom = Odometry()
    odom.pose.pose.position.x, odom.pose.pose.position.y, odom.pose.pose.position.z = 5.0, 0.3, 1.5
    odom.pose.pose.orientation.w = 1.0
    for k in range(1, 8):
        pubs[contract.ODOM].publish(stamped(odom, k * 1_000_000_000))
        spin_until(lambda k=k: len(setpoints) >= k - 4, timeout=0.5 if k < 5 else 10.0)
    assert [round(m.header.stamp.sec) for m in setpoints] == [5, 6, 7]
    assert [m.pose.position.z for m in setpoints] == pytest.approx([1.5, 1.2, 0.9])
    assert all((m.pose.position.x, m.pose.position.y) == pytest.approx((5.0, 0.3)) for m in setpoints)
    assert spin_until(lambda: len(diags) == 3)
    values = {kv.key: kv.value for kv in diags[-1].values}
    assert values["phase"] == "landing" and values["failsafe_landing_s"] == "5.000"
    assert diags[-1].message == "failsafe landing" and diags[-1].level == DiagnosticStatus.WARN
