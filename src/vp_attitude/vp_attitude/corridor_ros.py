"""/vp_attitude/corridor: the corridor pose's ROS edge, attached to vp_attitude_node.

Parameters `corridor.*` (defaults: config/corridor.yaml), the message packing of
docs/INTERFACES.md ("Corridor pose"), and a `vp_attitude_node: corridor` status with
counters on /diagnostics.
"""
from __future__ import annotations

import math
from collections import Counter

import numpy as np
import yaml
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from geometry_msgs.msg import PoseWithCovarianceStamped
from nav_msgs.msg import Odometry
from rclpy.node import Node

from fisheye_camera import contract
from fisheye_camera.camera import FisheyeModel
from fisheye_camera.mount import R_BASE_CAM, R_cam_world, p_world_cam
from fisheye_camera.ros import QOS
from fisheye_camera.share import share_dir

from .corridor import UNSEEN, CorridorParams, CorridorPose, CorridorTracker, FrameLines, corridor_pose
from .estimator import VpResult

FRAME_IDS = {v: k for k, v in contract.CORRIDOR_FRAMES.items()}


def corridor_message(header, pose: CorridorPose) -> PoseWithCovarianceStamped:
    """The packed PoseWithCovarianceStamped (INTERFACES.md): unseen values NaN, variance -1."""
    msg = PoseWithCovarianceStamped()
    msg.header.stamp = header.stamp
    msg.header.frame_id = FRAME_IDS[(pose.along_axis, pose.along_sign)]
    p, q = msg.pose.pose.position, msg.pose.pose.orientation
    p.x, p.y, p.z = float(pose.end_m), float(pose.lateral_m), float(pose.height_m)
    q.x, q.y, q.z, q.w = float(pose.opening_m), float(pose.opening_side), float(pose.width_m), 0.0
    cov = np.zeros(36)
    cov[[contract.CORRIDOR_END, contract.CORRIDOR_LATERAL, contract.CORRIDOR_HEIGHT, contract.CORRIDOR_OPENING,
         contract.CORRIDOR_OPENING_SIDE, contract.CORRIDOR_WIDTH]] = [
        pose.end_var, pose.lateral_var, pose.height_var, pose.opening_var,
        0.0 if pose.opening_side else UNSEEN, pose.width_var]
    msg.pose.covariance = cov.tolist()
    return msg


class CorridorPublisher:
    """Computes and publishes the corridor pose of every accepted frame of `node`."""

    def __init__(self, node: Node, R_base_cam: np.ndarray = R_BASE_CAM) -> None:
        self.R_base_cam = R_base_cam
        path = share_dir("vp_attitude") / "config" / "corridor.yaml"
        defaults = yaml.safe_load(path.read_text())["vp_attitude_node"]["ros__parameters"]["corridor"]
        node.declare_parameters("corridor", list(defaults.items()))
        values = {k: node.get_parameter(f"corridor.{k}").value for k in defaults}
        self.tracker = CorridorTracker(CorridorParams(**{k: float(v) for k, v in values.items()}))
        self.pub = node.create_publisher(PoseWithCovarianceStamped, contract.VP_CORRIDOR, QOS)
        self.diag = node.create_publisher(DiagnosticArray, contract.DIAGNOSTICS, QOS)
        self.counts: Counter[str] = Counter()

    def publish(self, header, result: VpResult, model: FisheyeModel, odom: Odometry | None) -> None:
        """One accepted frame: its corridor pose, with /odom at its stamp as the metric cue
        (pose.position.z: the rangefinder height) and the displacement for the tracker."""
        if odom is None:
            self.pub.publish(corridor_message(header, CorridorPose.unseen(result.R_cam_world, self.R_base_cam)))
            self._status(header, "no_odometry")
            return
        o = odom.pose.pose
        R_odom_cam = R_cam_world([o.orientation.x, o.orientation.y, o.orientation.z, o.orientation.w],
                                 self.R_base_cam).T
        R_odom_base = R_odom_cam @ self.R_base_cam.T
        p_cam = p_world_cam(R_odom_base, np.array([o.position.x, o.position.y, o.position.z]))
        lines = FrameLines(result.plane_normals, result.plane_labels, model.lift(result.edge_pixels),
                           result.edge_plane, result.R_cam_world, math.radians(result.pixel_deg), self.R_base_cam)
        pose = corridor_pose(lines, p_cam, R_odom_cam, max(0.0, odom.pose.covariance[14]), self.tracker)
        self.pub.publish(corridor_message(header, pose))
        self.counts["lateral_seen"] += pose.lateral_source != "none"
        self.counts["end_seen"] += math.isfinite(pose.end_m)
        self._status(header, pose.lateral_source)

    def _status(self, header, source: str) -> None:
        self.counts["frames"] += 1
        self.counts[f"lateral_{source}"] += 1
        status = DiagnosticStatus(
            level=DiagnosticStatus.OK if source != "no_odometry" else DiagnosticStatus.WARN,
            name=contract.VISION_CORRIDOR_STATUS, message=f"lateral from {source}", hardware_id="vp_attitude_node",
            values=[KeyValue(key=k, value=str(v)) for k, v in sorted(self.counts.items())])
        array = DiagnosticArray(status=[status])
        array.header = header
        self.diag.publish(array)
