"""Run bags: the contract layout, log time = stamp, and readable after a hard kill."""
import shutil
from pathlib import Path

import numpy as np
import pytest
from mcap.reader import make_reader
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

from corridor_bringup.bag import CONTRACT_TOPICS, RunBag
from fisheye_camera.contract import cdr_stamp_ns

TS = get_typestore(Stores.ROS2_JAZZY)
Time = TS.types["builtin_interfaces/msg/Time"]
Header = TS.types["std_msgs/msg/Header"]


def image(k: int) -> bytes:
    rng = np.random.default_rng(k)
    msg = TS.types["sensor_msgs/msg/Image"](
        header=Header(stamp=Time(sec=k, nanosec=0), frame_id="fisheye_optical_frame"), height=240, width=320,
        encoding="rgb8", is_bigendian=0, step=960, data=rng.integers(0, 255, 320 * 240 * 3, dtype=np.uint8))
    return TS.serialize_cdr(msg, "sensor_msgs/msg/Image")


def clock(ns: int) -> bytes:
    msg = TS.types["rosgraph_msgs/msg/Clock"](clock=Time(sec=ns // 10**9, nanosec=ns % 10**9))
    return TS.serialize_cdr(msg, "rosgraph_msgs/msg/Clock")


def write_run(bag: RunBag, frames: int) -> None:
    for k in range(frames):
        bag.write("/fisheye/image_raw", image(k))
        for j in range(100):
            bag.write("/clock", clock(k * 10**9 + j * 10**7))


def read_counts(path: Path) -> tuple[dict, dict, list[int]]:
    with AnyReader([path], default_typestore=TS) as reader:
        seen, stamps = {}, []
        for conn, t, raw in reader.messages():
            seen[conn.topic] = seen.get(conn.topic, 0) + 1
            stamps.append(t)
            assert t == cdr_stamp_ns(raw)
        return seen, {c.topic: c.msgcount for c in reader.connections}, stamps


def test_stamp_of_a_cdr_message():
    assert cdr_stamp_ns(clock(12_345_678_901)) == 12_345_678_901
    assert cdr_stamp_ns(image(7)) == 7 * 10**9


def test_closed_bag_has_every_message_in_log_time_order(tmp_path):
    bag = RunBag(tmp_path / "run")
    write_run(bag, 6)
    bag.close()
    seen, meta, stamps = read_counts(tmp_path / "run")
    assert seen == {"/fisheye/image_raw": 6, "/clock": 600}
    assert meta["/clock"] == 600 and meta["/fisheye/image_raw"] == 6
    assert set(meta) == set(CONTRACT_TOPICS)
    assert stamps == sorted(stamps)
    with AnyReader([tmp_path / "run"], default_typestore=TS) as reader:
        qos = {c.topic: c.ext.offered_qos_profiles for c in reader.connections}
        assert all(len(q) == 1 and q[0].reliability.name == "RELIABLE" for q in qos.values())


def test_a_killed_recording_is_readable_up_to_its_last_chunk(tmp_path):
    bag = RunBag(tmp_path / "run")
    write_run(bag, 8)
    # What SIGKILL leaves: the files as they are on disk now, never closed.
    shutil.copytree(tmp_path / "run", tmp_path / "killed")
    bag.close()
    seen, meta, _ = read_counts(tmp_path / "killed")
    assert 5 <= seen["/fisheye/image_raw"] < 8
    assert seen == {k: v for k, v in meta.items() if v}
    with (tmp_path / "killed" / "run.mcap").open("rb") as f:
        assert sum(1 for _ in make_reader(f).iter_messages()) == sum(seen.values())


def test_existing_folder_is_not_overwritten(tmp_path):
    (tmp_path / "run").mkdir()
    with pytest.raises(Exception, match="exists"):
        RunBag(tmp_path / "run")
