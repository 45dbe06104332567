"""planner_node: answers every vision instant with a /setpoint (INTERFACES.md lockstep)."""
from __future__ import annotations

import os

import numpy as np
import rclpy
import yaml
from ament_index_python.packages import get_package_share_directory
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry
from rclpy.executors import ExternalShutdownException
from rclpy.experimental import EventsExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rclpy.serialization import deserialize_message
from scipy.spatial.transform import Rotation
from sensor_msgs.msg import Range

from fisheye_camera.mount import R_BASE_CAM
from corridor_world.scene import load_scene
from setpoint_planner.planner import CorridorPlanner, Phase, PlannerParams

QOS = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
RENDER_FRAME_STATUS = "render_node: frame"


def stamp_ns(stamp) -> int:
    """builtin_interfaces/Time as integer nanoseconds."""
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def quaternion_matrix(q) -> np.ndarray:
    """geometry_msgs/Quaternion as a rotation matrix."""
    return Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix()


class PlannerNode(Node):
    """Maps /vp_attitude, /odom and /range/front onto CorridorPlanner and publishes /setpoint."""

    def __init__(self, **kwargs) -> None:
        super().__init__("planner_node", **kwargs)
        path = os.path.join(get_package_share_directory("setpoint_planner"), "config", "planner_node.yaml")
        with open(path) as f:
            defaults = yaml.safe_load(f)["planner_node"]["ros__parameters"]
        self.declare_parameters("", list(defaults.items()))
        p = {name: self.get_parameter(name).value for name in defaults}
        scene = load_scene(p["scene"])
        self.planner = CorridorPlanner(PlannerParams(
            step_m=p["step_m"], altitude_m=p["altitude_m"], turn_distance_m=p["turn_distance_m"],
            stop_distance_m=p["stop_distance_m"], turn=scene.turn, turn_offset_m=scene.width / 2,
            align_deg=p["align_deg"]))
        self.odom_raw: bytes | None = None
        self.range_raw: bytes | None = None
        self.poses: dict[int, np.ndarray] = {}
        self.awaiting_pose: set[int] = set()
        self.answered: set[int] = set()
        self.setpoint_pub = self.create_publisher(PoseStamped, "/setpoint", QOS)
        self.diag_pub = self.create_publisher(DiagnosticArray, "/diagnostics", QOS)
        # 100 Hz streams, of which only the sample at each vision instant is used: kept serialised.
        self.create_subscription(Odometry, "/odom", self.on_odom, QOS, raw=True)
        self.create_subscription(Range, "/range/front", self.on_range, QOS, raw=True)
        self.create_subscription(PoseStamped, "/vp_attitude/pose", self.on_pose, QOS)
        self.create_subscription(DiagnosticArray, "/vp_attitude/status", self.on_status, QOS)
        self.create_subscription(DiagnosticArray, "/diagnostics", self.on_diagnostics, QOS)
        self.get_logger().info(f"planner on scene '{scene.name}' (turn {scene.turn}), step {p['step_m']} m")

    def on_odom(self, raw: bytes) -> None:
        self.odom_raw = raw

    def on_range(self, raw: bytes) -> None:
        self.range_raw = raw

    def on_pose(self, msg: PoseStamped) -> None:
        t = stamp_ns(msg.header.stamp)
        self.poses[t] = quaternion_matrix(msg.pose.orientation)
        if t in self.awaiting_pose:
            self.awaiting_pose.discard(t)
            self.answer(msg.header.stamp, self.poses.pop(t))

    def on_status(self, msg: DiagnosticArray) -> None:
        t = stamp_ns(msg.header.stamp)
        if msg.status and msg.status[0].level == DiagnosticStatus.OK:
            if t in self.poses:
                self.answer(msg.header.stamp, self.poses.pop(t))
            else:
                self.awaiting_pose.add(t)
        else:
            self.answer(msg.header.stamp, None)

    def on_diagnostics(self, msg: DiagnosticArray) -> None:
        """A failed render still gets its setpoint: a rejected frame for that instant."""
        for status in msg.status:
            if status.name == RENDER_FRAME_STATUS and status.level == DiagnosticStatus.ERROR:
                self.answer(msg.header.stamp, None)

    def answer(self, stamp, R_cam_world: np.ndarray | None) -> None:
        """Publish the setpoint for the vision instant `stamp`, once."""
        t = stamp_ns(stamp)
        if t in self.answered:
            return
        if self.odom_raw is None:
            self.get_logger().warning("no /odom yet: cannot answer this vision instant")
            return
        self.answered.add(t)
        self.poses = {k: v for k, v in self.poses.items() if k > t}
        pose = deserialize_message(self.odom_raw, Odometry).pose.pose
        range_front = deserialize_message(self.range_raw, Range).range if self.range_raw else float("inf")
        position = np.array([pose.position.x, pose.position.y, pose.position.z])
        was_complete = self.planner.phase is Phase.COMPLETE
        was_first = self.planner.phase is Phase.FIRST_CORRIDOR
        sp = self.planner.advance_setpoint(position, quaternion_matrix(pose.orientation), R_BASE_CAM,
                                           R_cam_world, range_front)
        msg = PoseStamped()
        msg.header.stamp = stamp
        msg.header.frame_id = "world"
        msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = (float(v) for v in sp.position)
        msg.pose.orientation.z = float(np.sin(sp.yaw / 2))
        msg.pose.orientation.w = float(np.cos(sp.yaw / 2))
        self.setpoint_pub.publish(msg)
        if was_first and self.planner.phase is not Phase.FIRST_CORRIDOR:
            self.get_logger().info(f"turn taken at range {range_front:.2f} m, position {np.round(position, 2)}")
        if not was_complete and self.planner.phase is Phase.COMPLETE:
            self.get_logger().info(f"mission complete at position {np.round(position, 2)}")
        self.publish_diagnostics(stamp)

    def publish_diagnostics(self, stamp) -> None:
        c = self.planner.counters
        complete = self.planner.phase is Phase.COMPLETE
        turn = self.planner.turn_position
        values = {"phase": self.planner.phase.value, "updates": c.updates, "accepted": c.accepted,
                  "fallbacks": c.fallbacks, "held_without_vision": c.held_without_vision,
                  "turn_position": "" if turn is None else " ".join(f"{v:.3f}" for v in turn)}
        status = DiagnosticStatus(level=DiagnosticStatus.OK, name="planner_node: mission",
                                  message="mission complete" if complete else "flying",
                                  hardware_id="setpoint_planner",
                                  values=[KeyValue(key=k, value=str(v)) for k, v in values.items()])
        array = DiagnosticArray(status=[status])
        array.header.stamp = stamp
        self.diag_pub.publish(array)


def main(args=None) -> None:
    rclpy.init(args=args)
    node = PlannerNode()
    try:
        executor = EventsExecutor()  # why not rclpy.spin: see the README, 'CPU per message'
        executor.add_node(node)
        while rclpy.ok():
            executor.spin_once(timeout_sec=0.1)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
