"""quad_dynamics' range sensor reads the same scene file: the vehicle at a known
distance from the end wall reads that distance on /range/front."""
import time

import pytest
import rclpy
from geometry_msgs.msg import PoseStamped
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from sensor_msgs.msg import Range

from corridor_world.scene import load_scene
from fisheye_camera.ros import QOS
from quad_dynamics import node as dynamics


@pytest.mark.parametrize("start, expected", [([5.0, 0.0, 1.5, 0.0], 3.0), ([6.8, 1.0, 1.5, 1.5707963267948966], 5.0)])
def test_range_front_is_the_distance_to_the_scene_wall(start, expected):
    assert load_scene("test_turn").range_along(start[:2], start[3]) == pytest.approx(expected, abs=1e-6)
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    node = dynamics.DynamicsNode(context=ctx, parameter_overrides=[
        Parameter("scene", value="test_turn"), Parameter("start_pose", value=start),
        Parameter("startup_settle_s", value=0.1)])
    probe = rclpy.create_node("range_probe", context=ctx)
    ranges: list[Range] = []
    probe.create_subscription(Range, "/range/front", ranges.append, QOS)
    probe.create_publisher(PoseStamped, "/setpoint", QOS)
    executor = SingleThreadedExecutor(context=ctx)
    executor.add_node(node)
    executor.add_node(probe)
    try:
        deadline = time.monotonic() + 15.0
        while not ranges and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        assert ranges, "no /range/front"
        assert ranges[0].range == pytest.approx(expected, abs=0.01)
    finally:
        executor.shutdown()
        node.destroy_node()
        probe.destroy_node()
        rclpy.shutdown(context=ctx)
