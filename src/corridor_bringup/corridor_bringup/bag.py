"""Run bags: rosbag2 + MCAP per INTERFACES.md, written as they go (no ROS import).

The MCAP file is zstd-chunked. After every chunk the file on disk is a complete MCAP
(a summary-less footer is written after the chunk and overwritten by the next one) and
metadata.yaml is rewritten with the counts of the flushed chunks, so a recorder killed with
SIGKILL leaves a bag that rosbags, the mcap tools and `ros2 bag` read up to the last chunk.
Relies on rosbags 0.11's McapWriter internals (pinned in requirements.txt).
"""
from __future__ import annotations

import struct
from pathlib import Path

import yaml
from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime
from rosbags.rosbag2 import Writer
from rosbags.rosbag2.enums import CompressionFormat, CompressionMode, StoragePlugin
from rosbags.rosbag2.metadata import dump_qos_v9
from rosbags.rosbag2.storage_mcap import McapWriter
from rosbags.typesys import Stores, get_typestore

from fisheye_camera.contract import QOS_DEPTH, cdr_stamp_ns

# The contract topics of INTERFACES.md and their types.
CONTRACT_TOPICS: dict[str, str] = {
    "/clock": "rosgraph_msgs/msg/Clock",
    "/ground_truth/odom": "nav_msgs/msg/Odometry",
    "/odom": "nav_msgs/msg/Odometry",
    "/range/front": "sensor_msgs/msg/Range",
    "/imu/data": "sensor_msgs/msg/Imu",
    "/flow/velocity": "geometry_msgs/msg/TwistWithCovarianceStamped",
    "/range/down": "sensor_msgs/msg/Range",
    "/setpoint": "geometry_msgs/msg/PoseStamped",
    "/fisheye/image_raw": "sensor_msgs/msg/Image",
    "/fisheye/camera_info": "sensor_msgs/msg/CameraInfo",
    "/vp_attitude/pose": "geometry_msgs/msg/PoseStamped",
    "/vp_attitude/pose_cov": "geometry_msgs/msg/PoseWithCovarianceStamped",
    "/vp_attitude/status": "diagnostic_msgs/msg/DiagnosticArray",
    "/vp_attitude/debug_image": "sensor_msgs/msg/Image",
    "/vp_attitude/corridor": "geometry_msgs/msg/PoseWithCovarianceStamped",
    "/navigation/corridor": "geometry_msgs/msg/PoseWithCovarianceStamped",
    "/diagnostics": "diagnostic_msgs/msg/DiagnosticArray",
}

# Reliable, volatile, keep-last QOS_DEPTH: what every contract publisher offers (fisheye_camera.ros.QOS).
CONTRACT_QOS = Qos(
    history=QosHistory.KEEP_LAST, depth=QOS_DEPTH, reliability=QosReliability.RELIABLE,
    durability=QosDurability.VOLATILE, deadline=QosTime(0, 0), lifespan=QosTime(0, 0),
    liveliness=QosLiveliness.AUTOMATIC, liveliness_lease_duration=QosTime(0, 0),
    avoid_ros_namespace_conventions=False,
)

# The scene's markers: written once, offered transient-local (latched), so a player or a
# late subscriber still gets them (docs/INTERFACES.md, "Scene markers in bags and the live view").
LATCHED_QOS = Qos(
    history=QosHistory.KEEP_LAST, depth=1, reliability=QosReliability.RELIABLE,
    durability=QosDurability.TRANSIENT_LOCAL, deadline=QosTime(0, 0), lifespan=QosTime(0, 0),
    liveliness=QosLiveliness.AUTOMATIC, liveliness_lease_duration=QosTime(0, 0),
    avoid_ros_namespace_conventions=False,
)

_MAGIC = b"\x89MCAP0\r\n"
_FOOTER_WITHOUT_SUMMARY = b"\x02" + struct.pack("<QQQI", 20, 0, 0, 0) + _MAGIC


class _ChunkSafeMcapWriter(McapWriter):
    """McapWriter that leaves a valid MCAP on disk after every chunk."""

    on_chunk = None

    def close_chunk(self) -> None:
        super().close_chunk()
        end = self.bio.tell()
        self.bio.write(_FOOTER_WITHOUT_SUMMARY)
        self.bio.flush()
        self.bio.seek(end)
        if self.on_chunk is not None:
            self.on_chunk(dict(self.channel_stats), self.message_start_time, self.message_end_time)


class _RunWriter(Writer):
    STORAGE_PLUGINS = {StoragePlugin.MCAP: _ChunkSafeMcapWriter}


class RunBag:
    """A bag being recorded: raw CDR messages of known topics, log time = their stamp."""

    def __init__(self, path: Path | str, topics: dict[str, str] = CONTRACT_TOPICS) -> None:
        self.path = Path(path)
        self.typestore = get_typestore(Stores.ROS2_JAZZY)
        self.writer = _RunWriter(self.path, version=9, storage_plugin=StoragePlugin.MCAP)
        self.writer.set_compression(CompressionMode.STORAGE, CompressionFormat.ZSTD)
        self.writer.open()
        self.writer.storage.on_chunk = self._write_metadata
        self.connections = {
            topic: self.writer.add_connection(topic, msgtype, typestore=self.typestore,
                                              offered_qos_profiles=[CONTRACT_QOS])
            for topic, msgtype in topics.items()
        }
        self.counts = dict.fromkeys(topics, 0)
        self._write_metadata({c.id: 0 for c in self.connections.values()}, 0, 0)

    def write(self, topic: str, data: bytes | memoryview) -> None:
        """Append one serialised message, logged at its own stamp."""
        self.writer.write(self.connections[topic], cdr_stamp_ns(data), data)
        self.counts[topic] += 1

    def write_latched(self, topic: str, msgtype: str, data: bytes, log_ns: int) -> None:
        """Add a transient-local topic holding the one serialised message ``data``, logged at ``log_ns``."""
        self.connections[topic] = self.writer.add_connection(topic, msgtype, typestore=self.typestore,
                                                             offered_qos_profiles=[LATCHED_QOS])
        self.writer.write(self.connections[topic], log_ns, data)
        self.counts[topic] = 1

    def close(self) -> None:
        """Finalise: the full MCAP summary and metadata.yaml."""
        self.writer.close()

    def _write_metadata(self, channel_counts: dict[int, int], start_ns: int, end_ns: int) -> None:
        """metadata.yaml for what is on disk now (the rosbag2 v9 layout rosbags writes at close)."""
        count = sum(channel_counts.values())
        start = start_ns if count else 0
        duration = max(0, end_ns - start_ns) if count else 0
        name = f"{self.path.name}.mcap"
        info = {
            "version": 9,
            "storage_identifier": "mcap",
            "relative_file_paths": [name],
            "duration": {"nanoseconds": duration},
            "starting_time": {"nanoseconds_since_epoch": start},
            "message_count": count,
            "topics_with_message_count": [
                {"topic_metadata": {"name": c.topic, "type": c.msgtype, "serialization_format": "cdr",
                                    "offered_qos_profiles": dump_qos_v9(c.ext.offered_qos_profiles),
                                    "type_description_hash": c.digest},
                 "message_count": channel_counts.get(c.id, 0)}
                for c in self.connections.values()
            ],
            "compression_format": "",
            "compression_mode": "",
            "files": [{"path": name, "starting_time": {"nanoseconds_since_epoch": start},
                       "duration": {"nanoseconds": duration}, "message_count": count}],
            "custom_data": None,
            "ros_distro": "jazzy",
        }
        tmp = self.path / "metadata.yaml.tmp"
        with tmp.open("w") as f:
            # libyaml's dumper: ~1 ms, where ruamel's took ~28 ms, twice a frame, beside the lockstep.
            yaml.dump({"rosbag2_bagfile_information": info}, f, Dumper=yaml.CSafeDumper,
                      default_flow_style=False, sort_keys=False)
        tmp.replace(self.path / "metadata.yaml")
