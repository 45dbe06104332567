"""Bag playback core (no ROS): messages in log-time order, pacing and the reply gate."""
from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore


@dataclass(frozen=True)
class BagMessage:
    topic: str
    msgtype: str
    log_ns: int
    data: bytes


def bag_topics(path: Path) -> dict[str, tuple[str, int]]:
    """Topic -> (type, message count) of a bag; a clear error for a missing or unreadable bag."""
    path = Path(path)
    if not (path / "metadata.yaml").exists():
        raise ValueError(f"{path}: not a rosbag2 folder (no metadata.yaml)")
    with AnyReader([path], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        return {c.topic: (c.msgtype, c.msgcount) for c in reader.connections}


def read_messages(path: Path, topics: list[str] | None = None) -> Iterator[BagMessage]:
    """Every message of the selected topics once, in log-time order."""
    with AnyReader([Path(path)], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        conns = [c for c in reader.connections if topics is None or c.topic in topics]
        for conn, log_ns, raw in reader.messages(connections=conns):
            yield BagMessage(conn.topic, conn.msgtype, log_ns, bytes(raw))


@dataclass
class Pacer:
    """Maps bag time to wall time at `rate` x (rate <= 0: as fast as possible)."""

    rate: float
    bag_start_ns: int | None = None
    wall_start_s: float | None = None

    def delay_s(self, log_ns: int, wall_now_s: float) -> float:
        """Seconds to wait before publishing a message logged at `log_ns`."""
        if self.rate <= 0:
            return 0.0
        if self.bag_start_ns is None:
            self.bag_start_ns, self.wall_start_s = log_ns, wall_now_s
        due = self.wall_start_s + (log_ns - self.bag_start_ns) * 1e-9 / self.rate
        return max(0.0, due - wall_now_s)

    def shift(self, seconds: float) -> None:
        """Time spent waiting for a reply does not count as bag time."""
        if self.wall_start_s is not None:
            self.wall_start_s += seconds
