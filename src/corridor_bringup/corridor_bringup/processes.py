"""The run's node processes: each started through scripts/run_node.sh (`ros2 run` on a
real ROS install) with its package's params file and the run's overrides, and stopped
so that nothing in flight is lost. A node gets SIGINT when its supervisor dies, even by
SIGKILL (util-linux ``setpriv --pdeathsig``, where installed): no node outlives its run."""
from __future__ import annotations

import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from corridor_bringup.monitor import MonitorNode
from corridor_bringup.run_options import RunOptions
from fisheye_camera.contract import CAMERA_INFO, GROUND_TRUTH, IMAGE, ODOM, SETPOINT, VP_STATUS
from fisheye_camera.ros import yaml_defaults
from fisheye_camera.share import share_dir
from fisheye_render.camera_sim import CameraSettings, camera_lens, render_cost, render_source

SETTLE_S = 1.0
"""After the simulator stops: time for what is in flight to arrive (a node that exits drops
the reliable samples not yet acknowledged)."""

CHAIN = ((GROUND_TRUTH, 0, 2), (ODOM, 0, 3), (IMAGE, 1, 2), (CAMERA_INFO, 1, 2), (VP_STATUS, 1, 3), (SETPOINT, 1, 1))
"""(topic, publishers, subscribers) in the graph before the simulator may publish t_0: the
monitor and the recorder subscribe too."""
STOP_TIMEOUT_S = 10.0
"""Wall seconds each group of nodes gets between its SIGINT and a SIGKILL."""
HURRY_S = 1.0
"""The same once the shutdown is hurried (a second Ctrl-C), for every node but the recorder,
which always gets STOP_TIMEOUT_S to close the bag."""
_SETPRIV = shutil.which("setpriv")


@dataclass
class Child:
    name: str
    proc: subprocess.Popen
    log: Path


def lockstep_timeout_s(opts: RunOptions) -> float:
    """dynamics_node's ``lockstep_timeout_s`` (set for the default 640x480 render) stretched by the
    render's pixels (`fisheye_render.camera_sim.render_cost`): a real lens's render is larger."""
    base = float(yaml_defaults("quad_dynamics", "dynamics_node")["lockstep_timeout_s"])
    lens = camera_lens(CameraSettings(lens=opts.lens, width=opts.width, height=opts.height))
    return base * render_cost(render_source(lens))


def run_parameters(opts: RunOptions, bag: Path) -> dict[str, dict]:
    """Each node's parameters for this run (its params file holds the rest), then --param.
    The scene, the camera (size, lens, sensor) and the vision period are set here once and handed to every
    node that needs them."""
    sim = {"use_sim_time": "true"}
    scene, period = opts.scene_name, opts.vision_period_s
    values = {
        "recorder_node": {**sim, "bag_path": bag, "scene": scene},
        "foxglove_node": {**sim, "scene": scene},
        "planner_node": {**sim, "scene": scene, "vision_period_s": period},
        "vp_attitude_node": {**sim},
        "render_node": {**sim, "scene": scene, "vision_period_s": period, "width": opts.width, "height": opts.height,
                        "lens": opts.lens, "sensor": opts.sensor, "sensor_seed": opts.seed},
        # Each node has its own executor here: the simulator may publish 10 periods per callback.
        # A new participant's endpoints take a while to match every reader (the recorder has 11)
        # on a busy machine: a longer settle before t_0 than in-process tests need.
        "dynamics_node": {"scene": scene, "vision_period_s": period, "seed": opts.seed,
                          "max_periods_per_callback": 10, "startup_settle_s": 3.0,
                          "lockstep_timeout_s": round(lockstep_timeout_s(opts), 3)},
    }
    for exe, extra in opts.params.items():
        values[exe].update(extra)
    return values


def start_nodes(opts: RunOptions, bag: Path, log_dir: Path, monitor: MonitorNode, env: dict[str, str],
                domain_fd: int, children: list[Child], stopping: Callable[[], bool]) -> bool:
    """Every node through run_node.sh, appended to ``children`` as it starts (so an interrupt
    stops those already started); the simulator once the vision chain is up. Each child
    inherits the domain lock's descriptor ``domain_fd``. False when ``stopping()`` came first."""
    values = run_parameters(opts, bag)
    for exe, pkg in opts.nodes():
        # Node-scoped, or the params file's node-scoped value would win over a plain -p.
        overrides = [a for k, v in values[exe].items() for a in ("-p", f"{exe}:{k}:={v}")]
        if exe == "dynamics_node":
            wait_for_chain(monitor, children, opts.startup_timeout_s, stopping)
        if stopping():
            return False
        log = log_dir / f"{exe}.log"
        params = share_dir(pkg) / "config" / f"{exe}.yaml"
        cmd = [opts.run_node, pkg, exe, "--ros-args", "--params-file", str(params), *overrides]
        if _SETPRIV is not None:
            cmd = [_SETPRIV, "--pdeathsig", "INT", "--", *cmd]
        with log.open("w") as out:
            proc = subprocess.Popen(cmd, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                    start_new_session=True, env=env, pass_fds=(domain_fd,))
        children.append(Child(exe, proc, log))
        print(f"[sim] started {exe} (pid {proc.pid}), log {log}", flush=True)
    return True


def wait_for_chain(monitor: MonitorNode, children: list[Child], timeout_s: float, stopping: Callable[[], bool]) -> None:
    """Until every node of the lockstep chain is in the graph (or a child died, ``stopping()``, or the timeout)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline and all(c.proc.poll() is None for c in children) and not stopping():
        if all(monitor.count_publishers(t) >= pubs and monitor.count_subscribers(t) >= subs
               for t, pubs, subs in CHAIN):
            return
        monitor.spin_once(0.1)
    if stopping():
        return
    print("[sim] warning: the vision chain is not complete in the ROS graph; starting the simulator anyway",
          file=sys.stderr)


def stop(children: list[Child], monitor: MonitorNode, hurried: Callable[[], bool]) -> list[str]:
    """SIGINT the simulator (the source of all traffic), let what is in flight arrive, then the
    other nodes, the recorder last; SIGKILL whatever is still there after ``STOP_TIMEOUT_S``
    (``HURRY_S`` but for the recorder once ``hurried()``). The names of the nodes that had to be killed."""
    simulator = [c for c in children if c.name == "dynamics_node"]
    recorder = [c for c in children if c.name == "recorder_node"]
    others = [c for c in children if c not in simulator + recorder]
    killed = []
    for group in (simulator, others, recorder):
        for c in group:
            if c.proc.poll() is None:
                c.proc.send_signal(signal.SIGINT)
        start = time.monotonic()
        while any(c.proc.poll() is None for c in group):
            waited = time.monotonic() - start
            if waited > STOP_TIMEOUT_S or (waited > HURRY_S and hurried() and group is not recorder):
                break
            time.sleep(0.05)
        for c in group:
            if c.proc.poll() is None:
                c.proc.kill()
                c.proc.wait()
                killed.append(c.name)
        if group is simulator and not hurried():
            monitor.drain(SETTLE_S)
    return killed
