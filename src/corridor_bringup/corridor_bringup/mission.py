"""The run supervisor behind ./scripts/sim.sh: input checked before anything starts, every
node as its own process, a progress line, a clean stop at a defined sim time, and the
run's summary.

Exit codes (README, "The main job"): 0 mission complete or duration reached, 1 crash,
2 usage error (nothing started), 3 a process died, 4 the vision chain failed (no
accepted frame, lockstep timeouts on more than ``MAX_TIMEOUT_SHARE`` of the vision
instants, or the planner's vision-loss failsafe landing), 128 + N interrupted by signal N
(130 SIGINT, 143 SIGTERM; the summary is written all the same). A landing stops the
simulator, which ends the run there.

The first SIGINT or SIGTERM ends the run the normal way; a later one only hurries the
shutdown (the nodes but the recorder get ``HURRY_S`` to stop instead of ``STOP_TIMEOUT_S``),
and the summary, the bag, the domain and the temporary folder are still seen to.
"""
from __future__ import annotations

import json
import os
import shutil
import signal
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import rclpy

from corridor_bringup import domain_pool
from corridor_bringup.monitor import MonitorNode, Progress
from corridor_bringup.processes import Child, start_nodes, stop
from corridor_bringup.run_options import RunOptions, UsageError, parse
from corridor_bringup.run_report import write_report, write_summary

EXIT_OK, EXIT_CRASH, EXIT_USAGE, EXIT_DIED, EXIT_VISION, EXIT_SIGNAL = 0, 1, 2, 3, 4, 128
MAX_TIMEOUT_SHARE = 0.1
STOP_WAIT_S = 5.0
"""Wall seconds to wait, after mission complete, for the simulator to stop at the next
vision instant."""


class Interrupt:
    """The signals the supervisor was sent (its SIGINT and SIGTERM handler, which raises
    nothing: the loops look at it). With ``watch_parent``, the loss of the parent process
    counts as a SIGTERM: a campaign flight ends with its worker."""

    def __init__(self, watch_parent: bool = False) -> None:
        self.signum: int | None = None
        self.count = 0
        self.parent = os.getppid() if watch_parent else None

    def __call__(self, signum: int, frame: object) -> None:
        self.signum = self.signum or signum
        self.count += 1

    def stopping(self) -> bool:
        """Whether the run must end now (a signal, or the parent is gone)."""
        if self.parent is not None and os.getppid() != self.parent and self.signum is None:
            print(f"[sim] the parent process {self.parent} is gone: stopping", file=sys.stderr, flush=True)
            self(signal.SIGTERM, None)
        return self.signum is not None

    def hurried(self) -> bool:
        """A second signal came: shut down quickly."""
        return self.count > 1


def fly(children: list[Child], monitor: MonitorNode, progress: Progress, duration_s: float,
        stopping: Callable[[], bool]) -> list[Child]:
    """Spin the monitor and print progress until the run ends (or ``stopping()``); the children that died."""
    tty = sys.stdout.isatty()
    last_print, complete_wall, faults = 0.0, None, (0, 0)
    while not stopping():
        monitor.spin_once(0.05)
        died = [c for c in children if c.proc.poll() is not None]
        wall = time.monotonic() - progress.first_wall if progress.first_wall else 0.0
        now_faults = (progress.render_failures, progress.lockstep_timeouts)
        if time.monotonic() - last_print > (1.0 if tty else 10.0) or now_faults != faults:
            last_print, faults = time.monotonic(), now_faults  # a new fault shows at once
            print(("\r" if tty else "") + progress.line(wall), end="" if tty else "\n", flush=True)
        if died:
            monitor.drain(0.5)  # a crashing simulator reports on /diagnostics before it exits
            return died
        if progress.mission_complete and complete_wall is None:
            complete_wall = time.monotonic()
        waited = complete_wall is not None and time.monotonic() - complete_wall > STOP_WAIT_S
        if progress.stopped or waited or progress.crashed or progress.sim_time_s >= duration_s:
            return []
    return []


def exit_code(summary: dict, dead: list[Child], vision_period_s: float) -> int:
    """The run's exit code from its summary (module docstring)."""
    if summary["crashed"]:
        return EXIT_CRASH
    if dead:
        return EXIT_DIED
    frames = summary.get("vision_frames") or 0
    accepted = frames - (summary.get("vision_rejected") or 0)
    instants = int(summary.get("sim_time_s", 0.0) / vision_period_s) + 1
    failsafe = summary.get("failsafe_landing_s") is not None
    if failsafe or accepted <= 0 or (summary.get("lockstep_timeouts") or 0) > MAX_TIMEOUT_SHARE * instants:
        return EXIT_VISION
    return EXIT_OK


def run(opts: RunOptions, interrupt: Interrupt) -> int:
    """One run alone in its ROS graph: a domain of the machine's pool held from before the first
    node starts until the last one has stopped."""
    name = opts.name or f"{time.strftime('%Y%m%d-%H%M%S')}_{Path(opts.scene_name).stem}_seed{opts.seed}"
    bag = opts.out / name
    if bag.exists():
        raise UsageError(f"{bag} exists already")
    try:
        domain = domain_pool.acquire(domain_pool.requested_domain())
    except (domain_pool.DomainBusy, ValueError) as e:
        raise UsageError(str(e)) from e
    bag.parent.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix="sim-run-"))
    (work / "logs").mkdir()
    (work / "tmp").mkdir()
    # The nodes' temporary files die with the run; the domain stays held while a node lives.
    env = domain.env({**os.environ, "TMPDIR": str(work / "tmp")})
    progress = Progress()
    # Not sys.argv: rcl would read a --param NODE:NAME:=VALUE as a (deprecated) remap rule of its own.
    rclpy.init(args=[sys.argv[0]], domain_id=domain.domain,
               signal_handler_options=rclpy.signals.SignalHandlerOptions.NO)
    monitor = MonitorNode(progress)
    print(f"[sim] scene {opts.scene_name}, seed {opts.seed}, {opts.width}x{opts.height}, vision every "
          f"{opts.vision_period_s} s, up to {opts.duration_s} s of sim time; bag {bag}; ROS domain {domain.domain}",
          flush=True)
    children: list[Child] = []
    died: list[Child] = []
    if start_nodes(opts, bag, work / "logs", monitor, env, domain.fd, children, interrupt.stopping):
        died = fly(children, monitor, progress, opts.duration_s, interrupt.stopping)
    wall_time = time.monotonic() - progress.first_wall if progress.first_wall else 0.0
    if sys.stdout.isatty():
        print()
    if interrupt.signum is not None:
        print(f"[sim] {signal.Signals(interrupt.signum).name}: stopping the nodes (again to hurry)", flush=True)
    killed = stop(children, monitor, interrupt.hurried)
    monitor.destroy_node()
    rclpy.try_shutdown()
    domain.release()
    code = finish(opts, bag, work, progress, died, killed,
                  dict(wall_time_s=wall_time, seed=opts.seed, interrupted=interrupt.signum is not None,
                       ros_domain_id=domain.domain))
    return EXIT_SIGNAL + interrupt.signum if interrupt.signum is not None else code


def finish(opts: RunOptions, bag: Path, work: Path, progress: Progress, died: list[Child], killed: list[str],
           extra: dict) -> int:
    """Logs beside the bag, the temporary files gone, the summary written and printed."""
    shutil.rmtree(work / "tmp", ignore_errors=True)
    logs = bag / "logs" if bag.exists() else bag.with_name(bag.name + "-logs")
    shutil.move(str(work / "logs"), str(logs))
    shutil.rmtree(work, ignore_errors=True)
    if not bag.exists():
        print(f"[sim] no bag was written; node logs in {logs}", file=sys.stderr)
        return EXIT_DIED
    crashed = progress.crashed or any(
        c.name == "dynamics_node" and "CRASH" in (logs / c.log.name).read_text() for c in died)
    dead = [c for c in died if not (crashed and c.name == "dynamics_node" and c.proc.returncode == EXIT_CRASH)]
    extra.update(processes_died=[c.name for c in dead], nodes_killed_at_shutdown=killed)
    try:
        summary = write_report(bag, opts.scene_name, crashed=crashed, **extra)
    except ValueError as e:
        print(f"[sim] the bag cannot be summarised: {e}", file=sys.stderr)
        summary = {"mission_complete": False, "crashed": crashed, "sim_time_s": progress.sim_time_s,
                   "scene": opts.scene_name, "error": str(e), **extra}
        write_summary(bag / "summary.json", summary)
    for c in dead:
        with (logs / c.log.name).open("a") as log:  # its last words: a killed node has none of its own
            log.write(f"[sim] {c.name} ended with {describe_exit(c.proc.returncode)} at sim time "
                      f"{progress.sim_time_s:.1f} s\n")
        print(f"[sim] {c.name} died (exit {c.proc.returncode}); last lines of {logs / c.log.name}:", file=sys.stderr)
        print("".join((logs / c.log.name).read_text().splitlines(keepends=True)[-15:]), file=sys.stderr)
    print(json.dumps({k: v for k, v in summary.items() if k != "recorded_counts"}, indent=2))
    written = sorted(p.name + ("/" if p.is_dir() else "") for p in bag.iterdir())
    print(f"[sim] in {bag}: {', '.join(written)}")
    code = exit_code(summary, dead, opts.vision_period_s)
    if code == EXIT_VISION and not extra["interrupted"]:
        print(f"[sim] the vision chain failed: {summary.get('vision_frames', 0)} frames, "
              f"{summary.get('vision_rejected', 0)} rejected, {summary.get('lockstep_timeouts', 0)} lockstep "
              f"timeouts, {summary.get('render_failures', 0)} render failures; failsafe landing at "
              f"{summary.get('failsafe_landing_s')} s, landed at {summary.get('landed_at_s')} s", file=sys.stderr)
    return code


def describe_exit(code: int) -> str:
    """'exit 3', or 'signal SIGKILL' for a process a signal ended."""
    return f"signal {signal.Signals(-code).name}" if code < 0 else f"exit {code}"


def main(argv: list[str] | None = None) -> int:
    try:
        opts = parse(argv)
    except UsageError as e:
        print(f"sim.sh: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    interrupt = Interrupt(watch_parent=opts.flight_tmpdir is not None)
    signal.signal(signal.SIGINT, interrupt)
    signal.signal(signal.SIGTERM, interrupt)
    try:
        return run(opts, interrupt)
    except UsageError as e:
        print(f"sim.sh: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    finally:
        if opts.flight_tmpdir is not None:  # a campaign flight's own folder: its worker may be gone
            shutil.rmtree(opts.flight_tmpdir, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
