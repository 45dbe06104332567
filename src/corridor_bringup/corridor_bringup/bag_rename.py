"""bag_rename: copy a bag with its topics renamed or dropped, e.g. into the shape a real
camera driver's bag has (no ROS graph; rosbags).

    bag_rename SRC DST --rename /fisheye/image_raw:=/camera/fisheye1/image_raw \\
        --rename /fisheye/camera_info:=/camera/fisheye1/camera_info --drop /odom

Messages keep their bytes and their log times; a topic offered transient-local (the scene's
markers) stays latched.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from rosbags.highlevel import AnyReader, AnyReaderError
from rosbags.rosbag2 import ReaderError
from rosbags.typesys import Stores, get_typestore

from .bag import CONTRACT_TOPICS, RunBag


def parse_renames(items: list[str]) -> dict[str, str]:
    """OLD:=NEW pairs; ValueError of one line for a malformed one."""
    out = {}
    for item in items:
        old, sep, new = item.partition(":=")
        if not sep or not old.startswith("/") or not new.startswith("/"):
            raise ValueError(f"--rename {item!r}: expected /OLD:=/NEW")
        out[old] = new
    return out


def rename_bag(src: Path, dst: Path, renames: dict[str, str], drop: set[str]) -> dict[str, int]:
    """Write ``dst``: every message of ``src`` but the dropped topics, under its new name.
    Returns the message count per written topic."""
    if not (Path(src) / "metadata.yaml").is_file():
        raise ValueError(f"{src}: not a bag (no metadata.yaml)")
    if Path(dst).exists():
        raise ValueError(f"{dst} exists already")
    try:
        with AnyReader([Path(src)], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
            unknown = (set(renames) | drop) - {c.topic for c in reader.connections}
            if unknown:
                raise ValueError(f"{src}: has no topic {', '.join(sorted(unknown))}")
            kept = [c for c in reader.connections if c.topic not in drop]
            streamed = {renames.get(c.topic, c.topic): c.msgtype for c in kept if c.topic in CONTRACT_TOPICS}
            out = RunBag(dst, streamed)
            try:
                for conn, log_ns, raw in reader.messages(connections=kept):
                    topic = renames.get(conn.topic, conn.topic)
                    if conn.topic in CONTRACT_TOPICS:
                        out.write(topic, raw)
                    else:
                        out.write_latched(topic, conn.msgtype, raw, log_ns)
            finally:
                out.close()
    except (AnyReaderError, ReaderError, EOFError, OSError) as exc:
        raise ValueError(f"{src}: unreadable or truncated bag ({exc})") from None
    return {t: n for t, n in out.counts.items() if n}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="bag_rename", description=__doc__.splitlines()[0])
    parser.add_argument("src", type=Path)
    parser.add_argument("dst", type=Path)
    parser.add_argument("--rename", action="append", default=[], metavar="/OLD:=/NEW")
    parser.add_argument("--drop", action="append", default=[], metavar="TOPIC")
    args = parser.parse_args(argv)
    try:
        counts = rename_bag(args.src, args.dst, parse_renames(args.rename), set(args.drop))
    except ValueError as exc:
        print(f"bag_rename: error: {exc}", file=sys.stderr)
        return 2
    print(f"[bag_rename] {args.dst}: " + ", ".join(f"{t} {n}" for t, n in sorted(counts.items())))
    return 0


if __name__ == "__main__":
    sys.exit(main())
