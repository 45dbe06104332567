"""planner_node: answers every vision instant with a /setpoint (INTERFACES.md lockstep)."""
from __future__ import annotations

import math

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from nav_msgs.msg import Odometry
from rclpy.node import Node
from rclpy.serialization import deserialize_message
from scipy.spatial.transform import Rotation
from sensor_msgs.msg import Range

from corridor_world.scene import load_scene
from fisheye_camera import contract
from fisheye_camera.messages import stamp_ns
from fisheye_camera.mount import R_BASE_CAM, WORLD_FRAME, p_world_cam
from fisheye_camera.ros import QOS, declare_from_yaml, spin
from setpoint_planner.planner import CorridorFix, CorridorPlanner, Phase, PlannerParams
from setpoint_planner.safety import SafePlanner, SafetyParams

SOURCES = {"heading_source": ("vision", "odometry"), "lateral_source": ("vision", "odometry"),
           "turn_trigger": ("vision", "range"), "corridor_source": ("vision", "navigation")}


def quaternion_matrix(q) -> np.ndarray:
    """geometry_msgs/Quaternion as a rotation matrix."""
    return Rotation.from_quat([q.x, q.y, q.z, q.w]).as_matrix()


def corridor_fix(msg: PoseWithCovarianceStamped, camera_offset: np.ndarray) -> CorridorFix | None:
    """The planner's view of a /vp_attitude/corridor message (None: unknown corridor frame)."""
    if msg.header.frame_id not in contract.CORRIDOR_FRAMES:
        return None
    axis, sign = contract.CORRIDOR_FRAMES[msg.header.frame_id]
    along = np.zeros(3)
    along[axis] = sign
    cov = msg.pose.covariance

    def seen(index: int, value: float) -> float | None:
        return float(value) if cov[index] >= 0.0 and math.isfinite(value) else None

    position, packed = msg.pose.pose.position, msg.pose.pose.orientation
    return CorridorFix(along, seen(contract.CORRIDOR_LATERAL, position.y), seen(contract.CORRIDOR_END, position.x),
                       camera_offset, seen(contract.CORRIDOR_WIDTH, packed.z))


class PlannerNode(Node):
    """Maps /vp_attitude, /odom and /range/front onto CorridorPlanner and publishes /setpoint."""

    def __init__(self, **kwargs) -> None:
        super().__init__("planner_node", **kwargs)
        p = declare_from_yaml(self, "setpoint_planner", run=("scene", "vision_period_s"))
        for name, allowed in SOURCES.items():
            if p[name] not in allowed:
                raise ValueError(f"{name} must be one of {allowed}, not {p[name]!r}")
        scene = load_scene(p["scene"])
        self.planner = CorridorPlanner(PlannerParams(
            step_m=p["step_m"], altitude_m=p["altitude_m"], turn_distance_m=p["turn_distance_m"],
            stop_distance_m=p["stop_distance_m"], turn=scene.turn, turn_offset_m=scene.width / 2,
            turn_yaw_within_m=p["turn_yaw_within_m"],
            align_deg=p["align_deg"], heading_source=p["heading_source"], lateral_source=p["lateral_source"],
            turn_trigger=p["turn_trigger"], centre_jump_m=p["centre_jump_m"],
            drift_lead=p["drift_lead"], end_wall_range_m=p["end_wall_range_m"], centre_first_m=p["centre_first_m"],
            centre_first_holds=p["centre_first_holds"], from_map=p["corridor_source"] == "navigation"))
        self.safety = SafePlanner(self.planner, SafetyParams(
            wall_margin_m=p["wall_margin_m"], vision_timeout_s=p["vision_timeout_s"],
            landing_rate_mps=p["landing_rate_mps"], max_fallbacks=p["max_fallbacks"]))
        self.vision_ns = contract.period_ns(p["vision_period_s"])
        self.reported_ns: int | None = None  # the latest vision instant the vision chain reported
        self.needs_corridor = "vision" in (p["lateral_source"], p["turn_trigger"])
        self.odom_raw: bytes | None = None
        self.range_raw: bytes | None = None
        self.frames: dict[int, dict] = {}  # per vision instant: "accepted", "R", "corridor" as they come
        self.answered: set[int] = set()
        self.setpoint_pub = self.create_publisher(PoseStamped, contract.SETPOINT, QOS)
        self.diag_pub = self.create_publisher(DiagnosticArray, contract.DIAGNOSTICS, QOS)
        # 100 Hz streams, of which only the sample at each vision instant is used: kept serialised.
        self.create_subscription(Odometry, contract.ODOM, self.on_odom, QOS, raw=True)
        self.create_subscription(Range, contract.RANGE_FRONT, self.on_range, QOS, raw=True)
        self.create_subscription(PoseStamped, contract.VP_POSE, self.on_pose, QOS)
        corridor_topic = contract.NAV_CORRIDOR if p["corridor_source"] == "navigation" else contract.VP_CORRIDOR
        self.create_subscription(PoseWithCovarianceStamped, corridor_topic, self.on_corridor, QOS)
        self.create_subscription(DiagnosticArray, contract.VP_STATUS, self.on_status, QOS)
        self.create_subscription(DiagnosticArray, contract.DIAGNOSTICS, self.on_diagnostics, QOS)
        self.get_logger().info(
            f"planner on scene '{scene.name}' (turn {scene.turn}), step {p['step_m']} m, heading "
            f"{p['heading_source']}, lateral {p['lateral_source']}, turn trigger {p['turn_trigger']}")

    def on_odom(self, raw: bytes) -> None:
        """Keeps the latest /odom. At a vision instant, with the failsafe due and the vision chain silent
        since the instant before (a hung renderer or vision: the lockstep timed out), the instant is
        answered at once: the landing goes on without the chain."""
        self.odom_raw = raw
        t = contract.cdr_stamp_ns(raw)
        if t % self.vision_ns or t in self.answered or not self.safety.uses_vision:
            return
        silent = self.reported_ns is None or self.reported_ns < t - self.vision_ns
        if self.safety.failsafe.due(t / 1e9) and silent:
            self.answer(deserialize_message(raw, Odometry).header.stamp, None, None)

    def on_range(self, raw: bytes) -> None:
        self.range_raw = raw

    def on_pose(self, msg: PoseStamped) -> None:
        self._collect(msg.header.stamp, R=quaternion_matrix(msg.pose.orientation))

    def on_corridor(self, msg: PoseWithCovarianceStamped) -> None:
        self._collect(msg.header.stamp, corridor=msg)

    def on_status(self, msg: DiagnosticArray) -> None:
        self._collect(msg.header.stamp, accepted=bool(msg.status) and msg.status[0].level == DiagnosticStatus.OK)

    def on_diagnostics(self, msg: DiagnosticArray) -> None:
        """A failed render still gets its setpoint: a rejected frame for that instant."""
        for status in msg.status:
            if status.name == contract.RENDER_STATUS and status.level == DiagnosticStatus.ERROR:
                self._collect(msg.header.stamp, accepted=False)

    def _collect(self, stamp, **parts) -> None:
        """An accepted frame is answered once its pose (and corridor pose, if used) came too."""
        t = stamp_ns(stamp)
        if "accepted" in parts:
            self.reported_ns = t if self.reported_ns is None else max(t, self.reported_ns)
        if t in self.answered:
            return
        frame = self.frames.setdefault(t, {})
        frame.update(parts)
        if "accepted" not in frame:
            return
        if not frame["accepted"]:
            return self.answer(stamp, None, None)
        if "R" in frame and ("corridor" in frame or not self.needs_corridor):
            self.answer(stamp, frame["R"], frame.get("corridor"))

    def answer(self, stamp, R_cam_world: np.ndarray | None, corridor: PoseWithCovarianceStamped | None) -> None:
        """Publish the setpoint for the vision instant `stamp`, once."""
        t = stamp_ns(stamp)
        if self.odom_raw is None:
            self.get_logger().warning("no /odom yet: cannot answer this vision instant")
            return
        self.answered.add(t)
        self.frames = {k: v for k, v in self.frames.items() if k > t}
        pose = deserialize_message(self.odom_raw, Odometry).pose.pose
        range_front = deserialize_message(self.range_raw, Range).range if self.range_raw else float("inf")
        position = np.array([pose.position.x, pose.position.y, pose.position.z])
        R_world_base = quaternion_matrix(pose.orientation)
        fix = None if corridor is None else corridor_fix(corridor, p_world_cam(R_world_base, position) - position)
        was_complete = self.planner.phase is Phase.COMPLETE
        was_first = self.planner.phase is Phase.FIRST_CORRIDOR
        sp = self.safety.advance_setpoint(t / 1e9, position, R_world_base, R_BASE_CAM, R_cam_world, range_front, fix)
        for event in self.safety.events:
            self.get_logger().warning(f"t={t / 1e9:.3f} s: {event}")
        msg = PoseStamped()
        msg.header.stamp = stamp
        msg.header.frame_id = WORLD_FRAME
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
        c, sc, fs = self.planner.counters, self.safety.counters, self.safety.failsafe
        pp = self.planner.params
        phase = self.safety.phase
        turn = self.planner.turn_position
        values = {"phase": phase.value, "updates": c.updates, "accepted": c.accepted,
                  "fallbacks": c.fallbacks, "held_without_vision": c.held_without_vision,
                  "corridor_fixes": c.corridor_fixes, "corridor_dead_reckoned": c.corridor_dead_reckoned,
                  "corridor_outliers": c.corridor_outliers, "holds_centring": c.holds_centring,
                  "turn_position": "" if turn is None else " ".join(f"{v:.3f}" for v in turn),
                  "heading_source": pp.heading_source, "lateral_source": pp.lateral_source,
                  "turn_trigger": pp.turn_trigger, "turn_distance_m": pp.turn_distance_m,
                  "stop_distance_m": pp.stop_distance_m, "setpoints_clamped": sc.setpoints_clamped,
                  "holds_end_wall": sc.holds_end_wall, "holds_rejected": sc.holds_rejected,
                  "failsafe_landing_s": "" if fs.landing_s is None else f"{fs.landing_s:.3f}"}
        message = {Phase.COMPLETE: "mission complete", Phase.LANDING: "failsafe landing"}.get(phase, "flying")
        status = DiagnosticStatus(level=DiagnosticStatus.WARN if phase is Phase.LANDING else DiagnosticStatus.OK,
                                  name=contract.PLANNER_STATUS, message=message,
                                  hardware_id="setpoint_planner",
                                  values=[KeyValue(key=k, value=str(v)) for k, v in values.items()])
        array = DiagnosticArray(status=[status])
        array.header.stamp = stamp
        self.diag_pub.publish(array)


def main(args=None) -> None:
    rclpy.init(args=args)
    spin(PlannerNode())
