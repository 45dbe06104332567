"""One flight of a campaign, on an engine worker: the run supervisor (`python -m
corridor_bringup.mission`, as scripts/sim.sh runs it) in a process of its own, with its own
temporary directories and a ROS domain from the machine's pool; its outcome and console
log are kept whatever happens (no ROS import here).

Layout under the campaign folder: `flights/<flight>/` the run folder (bag, summary.json,
logs/), `logs/<flight>.log` the supervisor's console, `records/<flight>.json` the outcome.

A flight's processes carry its temporary folder `<tmp>/campaign-<flight>-*` as TMPDIR (the
supervisor) or below it (its nodes): that is how they are found, on the worker, to stop
them. The supervisor runs in a session of its own (a Ctrl-C on the campaign's terminal
reaches only the campaign, which stops its flights), ends when its worker is gone and then
removes that folder itself (`--flight-tmpdir`).
"""
from __future__ import annotations

import contextlib
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterable, Iterator
from pathlib import Path

from corridor_bringup.campaign_spec import Flight

OK, FAILED, TIMEOUT, DIED, INTERRUPTED, NOT_RUN = "ok", "failed", "timeout", "died", "interrupted", "not_run"
"""Exit 0; another exit code; stopped at the spec's timeout_s; killed by a signal or its worker
lost; stopped by a SIGINT or SIGTERM (exit 130 or 143: the campaign's Ctrl-C); never started
(the engine was lost or the campaign interrupted first)."""
EXIT_INTERRUPTED = (128 + signal.SIGINT, 128 + signal.SIGTERM)
STOP_MARKER = ".stopping"
"""In the campaign folder while the campaign stops: a flight whose task starts then does not fly."""
STOP_GRACE_S = 60.0
"""After a timeout, wall seconds between the SIGTERM (the supervisor stops its nodes and
writes the summary) and a SIGKILL."""
LEFTOVER_GRACE_S = 10.0
"""Wall seconds a process left behind by a flight gets between SIGINT and SIGKILL."""
COMPLETE_KEYS = ("mission_complete", "crashed", "sim_time_s", "processes_died", "interrupted")


def run_process(cmd: list[str], env: dict[str, str], timeout_s: float, log: Path) -> tuple[str, int]:
    """(status, exit code) of `cmd`, its output in `log`; SIGTERM at `timeout_s`, SIGKILL
    `STOP_GRACE_S` later."""
    with log.open("w") as out:
        proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env,
                                start_new_session=True)
        try:
            code = proc.wait(timeout_s)
        except subprocess.TimeoutExpired:
            proc.send_signal(signal.SIGTERM)
            try:
                proc.wait(STOP_GRACE_S)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
            out.write(f"\n[campaign] stopped after the flight's timeout of {timeout_s:g} s\n")
            return TIMEOUT, proc.returncode
    status = OK if code == 0 else DIED if code < 0 else INTERRUPTED if code in EXIT_INTERRUPTED else FAILED
    return status, code


def _tmpdirs() -> Iterator[tuple[int, str]]:
    """(pid, TMPDIR) of every process of this user that has one."""
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                values = (entry / "environ").read_bytes().split(b"\0")
            except OSError:  # ended meanwhile, or another user's
                continue
            for v in values:
                if v.startswith(b"TMPDIR="):
                    yield int(entry.name), v[7:].decode(errors="replace")


def flight_processes(tmp: Path) -> list[int]:
    """The processes of the flight whose temporary folder is `tmp` (its supervisor, nodes, POV-Ray)."""
    return [pid for pid, d in _tmpdirs() if d == str(tmp) or d.startswith(f"{tmp}/")]


def tmp_prefix(name: str) -> str:
    """The start of the temporary folder of flight `name` on this machine."""
    return str(Path(tempfile.gettempdir()) / f"campaign-{name}-")


def processes_of(names: Iterable[str], supervisors_only: bool = False) -> list[int]:
    """The processes on this machine of the flights `names`: with `supervisors_only`, those whose
    TMPDIR is the flight's folder itself (its nodes have one below it)."""
    prefixes = tuple(tmp_prefix(n) for n in names)
    return [pid for pid, d in _tmpdirs()
            if d.startswith(prefixes) and not (supervisors_only and "/" in d[len(tempfile.gettempdir()) + 1:])]


_INTERRUPTED: set[int] = set()
"""The supervisors interrupt_flights signalled in this process (a second SIGINT would hurry them)."""


def interrupt_flights(names: list[str]) -> int:
    """SIGINT, once, the supervisors of the flights `names` on this machine (run on every worker):
    they stop their nodes and write their summaries. How many were signalled now."""
    pids = [p for p in processes_of(names, supervisors_only=True) if p not in _INTERRUPTED]
    _signal_all(pids, signal.SIGINT)
    _INTERRUPTED.update(pids)
    return len(pids)


def _signal_all(pids: list[int], sig: signal.Signals) -> None:
    for pid in pids:
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, sig)


def _wait_gone(tmp: Path, seconds: float) -> list[int]:
    """The flight's processes still there after at most `seconds`."""
    deadline = time.monotonic() + seconds
    while (alive := flight_processes(tmp)) and time.monotonic() < deadline:
        time.sleep(0.1)
    return alive


def stop_leftovers(tmp: Path) -> list[int]:
    """SIGINT, then SIGKILL after `LEFTOVER_GRACE_S`, every process the flight left behind (a
    supervisor killed while it starts its nodes leaves them running); their pids."""
    left = flight_processes(tmp)
    _signal_all(left, signal.SIGINT)
    _signal_all(_wait_gone(tmp, LEFTOVER_GRACE_S), signal.SIGKILL)
    _wait_gone(tmp, LEFTOVER_GRACE_S)
    return left


def complete_summary(folder: Path) -> dict | None:
    """The run's summary.json when the supervisor finished it (not interrupted), else None."""
    try:
        summary = json.loads((folder / "summary.json").read_text())
    except (OSError, ValueError):
        return None
    if not isinstance(summary, dict) or any(k not in summary for k in COMPLETE_KEYS) or summary["interrupted"]:
        return None
    return summary


def previous(out: Path, flight: Flight) -> dict | None:
    """The record of an earlier, finished run of this flight (a resumed campaign skips it)."""
    record = read_record(out, flight.name)
    return record if record is not None and complete_summary(out / "flights" / flight.name) is not None else None


def flight_env(tmp: Path) -> dict[str, str]:
    """The environment of a flight: no ROS_DOMAIN_ID (the supervisor takes a free one from the
    machine's pool), discovery on this machine only (the pool is per machine: a flight on
    another worker may have the same domain), temporary files and ROS logs in its own folder."""
    env = {k: v for k, v in os.environ.items() if k != "ROS_DOMAIN_ID"}
    env.update(ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST", TMPDIR=str(tmp), ROS_LOG_DIR=str(tmp / "ros_log"))
    return env


def fly(flight: Flight, root: str, out: str, timeout_s: float) -> dict:
    """Run one flight (on a worker); its record, also written to records/<flight>.json."""
    root_p, out_p = Path(root), Path(out)
    flights = out_p / "flights"
    for d in ("flights", "logs", "records"):
        (out_p / d).mkdir(parents=True, exist_ok=True)
    if (out_p / STOP_MARKER).exists():
        record = {"flight": flight.name, "status": NOT_RUN, "exit_code": None, "error": "the campaign was stopping",
                  "console_log": None}
        write_record(out_p, record)
        return record
    for stale in (flights / flight.name, flights / f"{flight.name}-logs"):  # an unfinished earlier try
        shutil.rmtree(stale, ignore_errors=True)
    console = out_p / "logs" / f"{flight.name}.log"
    tmp = Path(tempfile.mkdtemp(prefix=f"campaign-{flight.name}-"))
    cmd = [sys.executable, "-m", "corridor_bringup.mission", "--run-node", str(root_p / "scripts" / "run_node.sh"),
           *flight.mission_args(), "--out", str(flights), "--name", flight.name, "--flight-tmpdir", str(tmp)]
    start = time.monotonic()
    try:
        status, code = run_process(cmd, flight_env(tmp), timeout_s, console)
        leftovers = stop_leftovers(tmp)
        for work in tmp.glob("sim-run-*"):  # a supervisor killed before it moved its node logs
            if (work / "logs").is_dir():
                shutil.move(work / "logs", flights / f"{flight.name}-logs")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    if leftovers:
        with console.open("a") as log:
            log.write(f"[campaign] stopped {len(leftovers)} processes the flight left behind: pids {leftovers}\n")
    node_logs = next((p for p in (flights / flight.name / "logs", flights / f"{flight.name}-logs") if p.is_dir()),
                     None)
    record = {"flight": flight.name, "status": status, "exit_code": code,
              "flight_wall_s": round(time.monotonic() - start, 3), "processes_left": len(leftovers),
              "console_log": str(console.relative_to(out_p)),
              "node_logs": str(node_logs.relative_to(out_p)) if node_logs else None}
    write_record(out_p, record)
    return record


def write_record(out: Path, record: dict) -> None:
    """records/<flight>.json, replaced atomically (a reader never sees half of it)."""
    path = out / "records" / f"{record['flight']}.json"
    path.with_suffix(".tmp").write_text(json.dumps(record, indent=2) + "\n")
    path.with_suffix(".tmp").replace(path)


def read_record(out: Path, name: str) -> dict | None:
    """records/<name>.json, or None."""
    try:
        record = json.loads((out / "records" / f"{name}.json").read_text())
    except (OSError, ValueError):
        return None
    return record if isinstance(record, dict) else None
