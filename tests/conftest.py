"""Shared fixtures of the integration tests: a ROS context per test, the repo's scripts."""
from pathlib import Path

import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor

REPO = Path(__file__).resolve().parents[1]
RUN_NODE = REPO / "scripts" / "run_node.sh"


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
