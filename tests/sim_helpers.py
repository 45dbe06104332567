"""Helpers of the sim.sh tests (not a test module)."""
import os
import re
import select
import subprocess
import time
from pathlib import Path


def wait_for_line(proc: subprocess.Popen, pattern: str, timeout: float) -> re.Match:
    """The first stdout line matching ``pattern``, read with a deadline."""
    deadline = time.monotonic() + timeout
    buffer = ""
    while time.monotonic() < deadline:
        ready, _, _ = select.select([proc.stdout], [], [], 0.2)
        if not ready:
            continue
        chunk = os.read(proc.stdout.fileno(), 4096).decode()
        assert chunk, f"sim.sh ended before {pattern!r}:\n{buffer}"
        buffer += chunk
        if m := re.search(pattern, buffer):
            return m
    raise AssertionError(f"no line {pattern!r} within {timeout} s:\n{buffer}")


def sim_env(tmp: str | None = None) -> dict[str, str]:
    """The environment of a sim.sh run started by a test: without the test's own ROS_DOMAIN_ID
    (the run takes a free domain of the pool), with its own TMPDIR if given."""
    env = {k: v for k, v in os.environ.items() if k != "ROS_DOMAIN_ID"}
    return env | {"TMPDIR": str(tmp)} if tmp else env


def flight_pids(tmp: Path) -> list[int]:
    """The processes whose TMPDIR is ``tmp`` or a folder in it (a run's supervisor and nodes)."""
    pids = []
    for environ in Path("/proc").glob("[0-9]*/environ"):
        try:
            values = environ.read_bytes().split(b"\0")
        except OSError:
            continue
        if any(v == f"TMPDIR={tmp}".encode() or v.startswith(f"TMPDIR={tmp}/".encode()) for v in values):
            pids.append(int(environ.parent.name))
    return pids
