"""The run supervisor behind ./scripts/sim.sh: every node as its own process, a progress
line, a clean stop, and the run's summary (issue 5).

Each node starts through scripts/run_node.sh (`ros2 run` on a real ROS install) with its
package's params file and the run's overrides; the recorder starts first and stops last.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import rclpy
from ament_index_python.packages import get_package_share_directory
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

from corridor_bringup import domain_pool
from corridor_bringup.run_report import write_report

QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
EXIT_OK, EXIT_CRASH, EXIT_DIED = 0, 1, 2
SIMULATOR_STATUS = "dynamics_node: simulator"
SETTLE_S = 1.0


@dataclass
class Progress:
    """What the monitor has seen of the run."""

    sim_time_s: float = 0.0
    distance_m: float = 0.0
    frames: int = 0
    rejected: int = 0
    mission_complete: bool = False
    crashed: bool = False
    first_wall: float | None = None
    last_xyz: tuple[float, float, float] | None = None


class MonitorNode(Node):
    """Watches vision status and diagnostics for the progress line and the end. Sim time and
    position come from the simulator's status at each vision instant: no 100 Hz stream is read
    (summary.json has the exact path from the bag)."""

    def __init__(self, progress: Progress) -> None:
        super().__init__("mission_monitor")
        self.progress = progress
        self.create_subscription(DiagnosticArray, "/vp_attitude/status", self.on_status, QOS)
        self.create_subscription(DiagnosticArray, "/diagnostics", self.on_diagnostics, QOS)
        # One executor for the node's lifetime (rclpy.spin_once(node) adds and removes it each call).
        self.spinner = SingleThreadedExecutor()
        self.spinner.add_node(self)

    def spin_once(self, timeout_s: float) -> None:
        self.spinner.spin_once(timeout_sec=timeout_s)

    def on_simulator(self, values: dict[str, str]) -> None:
        """Sim time and the path sampled at the simulator's status (each vision instant)."""
        p = self.progress
        if p.first_wall is None:
            p.first_wall = time.monotonic()
        p.sim_time_s = float(values["sim_time_s"])
        xyz = tuple(float(v) for v in values["position"].split(","))
        if p.last_xyz is not None:
            p.distance_m += math.dist(xyz, p.last_xyz)
        p.last_xyz = xyz

    def on_status(self, msg: DiagnosticArray) -> None:
        self.progress.frames += 1
        if not msg.status or msg.status[0].level != DiagnosticStatus.OK:
            self.progress.rejected += 1

    def on_diagnostics(self, msg: DiagnosticArray) -> None:
        for s in msg.status:
            if s.name == "planner_node: mission" and s.message == "mission complete":
                self.progress.mission_complete = True
            elif s.name == SIMULATOR_STATUS:
                self.on_simulator({kv.key: kv.value for kv in s.values})
                if s.level == DiagnosticStatus.ERROR and "crash" in s.message.lower():
                    self.progress.crashed = True


@dataclass
class Child:
    name: str
    proc: subprocess.Popen
    log: Path


# Start order: the recorder first; the simulator (the clock and the lockstep) last.
NODES = (("recorder_node", "corridor_bringup"), ("planner_node", "setpoint_planner"),
         ("vp_attitude_node", "vp_attitude"), ("render_node", "fisheye_render"), ("dynamics_node", "quad_dynamics"))


def run_parameters(args: argparse.Namespace, bag: Path) -> dict[str, dict]:
    """Each node's parameters for this run (its params file holds the rest), then --param."""
    width, height = (int(v) for v in args.resolution.lower().split("x"))
    sim = {"use_sim_time": "true"}
    values = {
        "recorder_node": {**sim, "bag_path": bag},
        "planner_node": {**sim, "scene": args.scene},
        "vp_attitude_node": {**sim},
        "render_node": {**sim, "scene": args.scene, "period": args.vision_period, "width": width, "height": height},
        # Each node has its own executor here: the simulator may publish 10 periods per callback.
        # A new participant's endpoints take a while to match every reader (the recorder has 11)
        # on a busy machine: a longer settle before t_0 than in-process tests need.
        "dynamics_node": {"scene": args.scene, "vision_period_s": args.vision_period, "seed": args.seed,
                          "max_periods_per_callback": 10, "startup_settle_s": 3.0},
    }
    for exe, extra in args.param.items():
        values[exe].update(extra)
    return values


def start_nodes(args: argparse.Namespace, bag: Path, log_dir: Path, monitor: MonitorNode,
                domain: domain_pool.DomainLease) -> list[Child]:
    """Every node through run_node.sh; the simulator once the vision chain is up."""
    values = run_parameters(args, bag)
    children = []
    for exe, pkg in NODES:
        # Node-scoped, or the params file's node-scoped value would win over a plain -p.
        overrides = [a for k, v in values[exe].items() for a in ("-p", f"{exe}:{k}:={v}")]
        if exe == "dynamics_node":
            wait_for_chain(monitor, children, args.startup_timeout)
        log = log_dir / f"{exe}.log"
        with log.open("w") as out:
            proc = subprocess.Popen(
                [args.run_node, pkg, exe, "--ros-args", "--params-file", params_file(pkg, exe), *overrides],
                stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, start_new_session=True,
                env=domain.env(), pass_fds=(domain.fd,))  # the domain stays held while a node lives
        children.append(Child(exe, proc, log))
        print(f"[sim] started {exe} (pid {proc.pid}), log {log}", flush=True)
    return children


# (topic, publishers, subscribers) in the graph before the simulator may publish t_0: the
# monitor and the recorder subscribe too.
CHAIN = (("/ground_truth/odom", 0, 2), ("/odom", 0, 3), ("/fisheye/image_raw", 1, 2), ("/fisheye/camera_info", 1, 2),
         ("/vp_attitude/status", 1, 3), ("/setpoint", 1, 1))


def wait_for_chain(monitor: MonitorNode, children: list[Child], timeout_s: float) -> None:
    """Until every node of the lockstep chain is in the graph (or a child died, or the timeout)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline and all(c.proc.poll() is None for c in children):
        if all(monitor.count_publishers(t) >= pubs and monitor.count_subscribers(t) >= subs
               for t, pubs, subs in CHAIN):
            return
        monitor.spin_once(0.1)
    print("[sim] warning: the vision chain is not complete in the ROS graph; starting the simulator anyway",
          file=sys.stderr)


def params_file(pkg: str, exe: str) -> str:
    """The node's installed config/<exe>.yaml."""
    return os.path.join(get_package_share_directory(pkg), "config", f"{exe}.yaml")


def stop(children: list[Child], monitor: MonitorNode, timeout_s: float = 15.0) -> None:
    """SIGINT the simulator (the source of all traffic), let what is in flight arrive
    (`SETTLE_S`: a node that exits drops the reliable samples not yet acknowledged), then the
    other nodes, the recorder last; SIGKILL whatever is still there after `timeout_s`."""
    simulator = [c for c in children if c.name == "dynamics_node"]
    recorder = [c for c in children if c.name == "recorder_node"]
    others = [c for c in children if c not in simulator + recorder]
    for group in (simulator, others, recorder):
        for c in group:
            if c.proc.poll() is None:
                c.proc.send_signal(signal.SIGINT)
        deadline = time.monotonic() + timeout_s
        for c in group:
            try:
                c.proc.wait(max(0.1, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                c.proc.kill()
                c.proc.wait()
        if group is simulator:
            drain(monitor, SETTLE_S)


def drain(node: MonitorNode, seconds: float) -> None:
    """Take what is still queued for the monitor."""
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        node.spin_once(0.05)


def _interrupt(signum, frame) -> None:
    raise KeyboardInterrupt


def progress_line(p: Progress, wall_s: float) -> str:
    rtf = p.sim_time_s / wall_s if wall_s > 0 else 0.0
    return (f"[sim] t {p.sim_time_s:6.1f} s | flown {p.distance_m:5.1f} m | frames {p.frames:3d} | "
            f"rejected {p.rejected:2d} | RTF {rtf:4.2f}")


def run(args: argparse.Namespace) -> int:
    name = args.name or f"{time.strftime('%Y%m%d-%H%M%S')}_{Path(args.scene).stem}_seed{args.seed}"
    bag = Path(args.out) / name
    if bag.exists():
        print(f"error: {bag} exists already", file=sys.stderr)
        return EXIT_DIED
    try:
        domain = domain_pool.acquire(domain_pool.requested_domain())
    except (domain_pool.DomainBusy, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_DIED
    bag.parent.mkdir(parents=True, exist_ok=True)
    log_dir = Path(tempfile.mkdtemp(prefix="sim-logs-"))
    progress = Progress()
    rclpy.init(domain_id=domain.domain, signal_handler_options=rclpy.signals.SignalHandlerOptions.NO)
    monitor = MonitorNode(progress)
    print(f"[sim] scene {args.scene}, seed {args.seed}, {args.resolution}, vision every {args.vision_period} s, "
          f"up to {args.duration} s of sim time; bag {bag}; ROS domain {domain.domain}", flush=True)
    children = start_nodes(args, bag, log_dir, monitor, domain)
    interrupted = False
    signal.signal(signal.SIGTERM, _interrupt)
    tty = sys.stdout.isatty()
    last_print = 0.0
    died: list[Child] = []
    try:
        while True:
            monitor.spin_once(0.05)
            died = [c for c in children if c.proc.poll() is not None]
            wall = time.monotonic() - progress.first_wall if progress.first_wall else 0.0
            if time.monotonic() - last_print > (1.0 if tty else 10.0):
                last_print = time.monotonic()
                print(("\r" if tty else "") + progress_line(progress, wall), end="" if tty else "\n", flush=True)
            if died:
                drain(monitor, 0.5)  # a crashing simulator reports on /diagnostics before it exits
                break
            if progress.mission_complete or progress.crashed or progress.sim_time_s >= args.duration:
                break
    except KeyboardInterrupt:
        interrupted = True
    wall_time = time.monotonic() - progress.first_wall if progress.first_wall else 0.0
    if tty:
        print()
    stop(children, monitor)
    monitor.destroy_node()
    rclpy.try_shutdown()
    domain.release()
    target = bag / "logs" if bag.exists() else bag.with_name(bag.name + "-logs")
    shutil.move(str(log_dir), str(target))
    if not bag.exists():
        print(f"[sim] no bag was written; node logs in {target}", file=sys.stderr)
        return EXIT_DIED
    crashed = progress.crashed or any(
        c.name == "dynamics_node" and "CRASH" in (target / c.log.name).read_text() for c in died)
    dead = [c for c in died if not (crashed and c.name == "dynamics_node" and c.proc.returncode == EXIT_CRASH)]
    extra = dict(wall_time_s=wall_time, seed=args.seed, interrupted=interrupted,
                 processes_died=[c.name for c in dead], ros_domain_id=domain.domain)
    try:
        summary = write_report(bag, args.scene, crashed=crashed, **extra)
    except ValueError as e:
        print(f"[sim] the bag cannot be summarised: {e}", file=sys.stderr)
        summary = {"mission_complete": False, "crashed": crashed, "sim_time_s": progress.sim_time_s,
                   "scene": args.scene, "error": str(e), **extra}
        (bag / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    crashed = summary["crashed"]
    for c in dead:
        print(f"[sim] {c.name} died (exit {c.proc.returncode}); last lines of {target / c.log.name}:", file=sys.stderr)
        print("".join((target / c.log.name).read_text().splitlines(keepends=True)[-15:]), file=sys.stderr)
    print(json.dumps({k: v for k, v in summary.items() if k != "recorded_counts"}, indent=2))
    print(f"[sim] bag, summary.json, trajectory.png, errors.png and logs/ in {bag}")
    if crashed:
        return EXIT_CRASH
    return EXIT_DIED if dead else EXIT_OK


def parse_params(items: list[str]) -> dict[str, dict[str, str]]:
    """NODE:NAME:=VALUE overrides, by node."""
    out: dict[str, dict[str, str]] = {}
    for item in items:
        exe, _, rest = item.partition(":")
        name, sep, value = rest.partition(":=")
        names = [n for n, _ in NODES]
        if not sep or not name or exe not in names:
            raise argparse.ArgumentTypeError(f"--param {item!r}: expected NODE:NAME:=VALUE, NODE one of {names}")
        out.setdefault(exe, {})[name] = value
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="sim.sh", description="Fly the corridor mission and record it.",
                                     formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    parser.add_argument("--scene", default="two_corridors", help="scene name or path (corridor_world scene file)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the simulator's measurement noise")
    parser.add_argument("--duration", type=float, default=150.0, help="sim seconds at most, as the seed")
    parser.add_argument("--vision-period", type=float, default=1.0, help="sim seconds between vision instants")
    parser.add_argument("--resolution", default="640x480", help="fisheye image WxH")
    parser.add_argument("--out", default="bags", help="folder of the run folders")
    parser.add_argument("--name", default="", help="run folder name; empty: <date>-<time>_<scene>_seed<N>")
    parser.add_argument("--param", action="append", default=[], metavar="NODE:NAME:=VALUE",
                        help="override one node parameter, e.g. planner_node:step_m:=0.5 (repeatable)")
    parser.add_argument("--startup-timeout", type=float, default=60.0, help="wall seconds for the nodes to come up")
    parser.add_argument("--run-node", required=True, help=argparse.SUPPRESS)  # sim.sh passes scripts/run_node.sh
    args = parser.parse_args(argv)
    try:
        args.param = parse_params(args.param)
    except argparse.ArgumentTypeError as e:
        parser.error(str(e))
    return run(args)


if __name__ == "__main__":
    sys.exit(main())
