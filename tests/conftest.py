"""Shared fixture of the integration tests: a ROS context per test."""
import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor


@pytest.fixture
def ros():
    """(context, executor, nodes): nodes appended to the list are destroyed before shutdown."""
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    executor = SingleThreadedExecutor(context=ctx)
    nodes: list = []
    yield ctx, executor, nodes
    executor.shutdown()
    for node in nodes:
        node.destroy_node()
    rclpy.shutdown(context=ctx)
