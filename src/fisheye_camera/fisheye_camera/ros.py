"""The ROS edge shared by every node: the contract's QoS profile, parameters declared from
a package's installed YAML, and the events-executor loop. The only module of this package
that imports rclpy (message stamps and images as numbers: ``messages.py``)."""
from __future__ import annotations

import rclpy
import yaml
from rclpy.executors import ExternalShutdownException
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from .contract import QOS_DEPTH
from .share import run_defaults, share_dir

QOS = QoSProfile(depth=QOS_DEPTH, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
"""The one QoS profile of every contract topic (docs/INTERFACES.md, "QoS")."""

def yaml_defaults(package: str, node_name: str) -> dict:
    """The node's ``ros__parameters`` in ``<share>/config/<node_name>.yaml``: the only copy
    of its defaults."""
    path = share_dir(package) / "config" / f"{node_name}.yaml"
    return yaml.safe_load(path.read_text())[node_name]["ros__parameters"]


def declare_from_yaml(node: Node, package: str, run: tuple[str, ...] = ()) -> dict:
    """Declare every parameter of the node's installed YAML, and the ``run`` settings it needs
    (scene, width, height, vision_period_s) with the run's defaults; return their values."""
    shared = run_defaults()
    defaults = {**{k: shared[k] for k in run}, **yaml_defaults(package, node.get_name())}
    node.declare_parameters("", list(defaults.items()))
    return {name: node.get_parameter(name).value for name in defaults}


def spin(node: Node) -> None:
    """Spin ``node`` on an EventsExecutor until shutdown or Ctrl-C, then destroy it.

    ``spin_once`` in a loop: ``EventsExecutor.spin()`` busy-waits at 100 % CPU in
    rclpy 7.1.6 (README, "CPU per message")."""
    executor = EventsExecutor()
    executor.add_node(node)
    try:
        while rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()
