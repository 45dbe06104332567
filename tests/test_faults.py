"""Fault injection through ./scripts/sim.sh: bad input is refused before anything starts,
every fault shows in summary.json and in the exit code (README, "The main job")."""
import json
import os
import re
import signal
import subprocess
import time
from pathlib import Path

import pytest
from sim_helpers import flight_pids, sim_env, wait_for_line

from corridor_bringup import domain_pool

SIM = str(Path(__file__).resolve().parents[1] / "scripts" / "sim.sh")
SMALL = ["--scene", "test_turn", "--resolution", "320x240"]
EXIT_USAGE, EXIT_DIED, EXIT_VISION, EXIT_SIGINT = 2, 3, 4, 130


def sim(args: list[str], tmp: Path, timeout: float = 240.0) -> subprocess.CompletedProcess:
    return subprocess.run([SIM, *args], capture_output=True, text=True, timeout=timeout, env=sim_env(tmp))


# Every option's check is unit-tested in src/corridor_bringup/test/test_run_options.py; here the
# whole path through sim.sh, for a few of them.
@pytest.mark.parametrize("args", [["--resolution", "abc"], ["--vision-period", "0"],
                                  ["--param", "vp_attitude_node:methd:=sequential"],
                                  ["--param", "vp_attitude_node:method:=bogus"]])
def test_bad_options_exit_2_with_one_line_and_leave_nothing(tmp_path, args):
    run = sim([*args, "--out", str(tmp_path / "bags")], tmp_path)
    assert run.returncode == EXIT_USAGE, run.stdout + run.stderr
    errors = [line for line in run.stderr.splitlines() if not line.startswith("[setup]")]
    assert len(errors) == 1 and errors[0].startswith("sim.sh: error: "), run.stderr
    assert "Traceback" not in run.stdout + run.stderr and "[sim] started" not in run.stdout
    assert [p.name for p in tmp_path.iterdir()] == [], "temporary folders or bags left behind"


@pytest.mark.parametrize("corridor, fragment", [
    ("{start: [0, 0], direction: [1, 0], length: 0}", "length"),
    ("{start: [0, 0], direction: [1, 0], length: -70}", "length"),
    ("{start: [0, 0], direction: [1, 0], length: [oops", "YAML"),
])
def test_bad_scene_files_exit_2_before_any_node(tmp_path, corridor, fragment):
    scene = tmp_path / "bad.yaml"
    scene.write_text(f"name: bad\nwidth: 2.0\nheight: 3.0\ncorridors:\n- {corridor}\n")
    run = sim(["--scene", str(scene), "--out", str(tmp_path / "bags")], tmp_path)
    assert run.returncode == EXIT_USAGE, run.stdout + run.stderr
    errors = [line for line in run.stderr.splitlines() if not line.startswith("[setup]")]
    assert len(errors) == 1 and fragment in errors[0], run.stderr
    assert "[sim] started" not in run.stdout


def test_every_render_failing_lands_by_failsafe_and_exits_4(tmp_path):
    """No image ever (the default duration, 150 s): the planner holds, lands once vision_timeout_s (5 s)
    has passed without an accepted frame (1.5 m at 0.3 m/s), the simulator stops on the touchdown, and
    the run ends there, exit 4, no crash."""
    run = sim([*SMALL, "--out", str(tmp_path / "bags"), "--name", "norender",
               "--param", "render_node:povray_executable:=/bin/false"], tmp_path)
    assert run.returncode == EXIT_VISION, run.stdout + run.stderr
    summary = json.loads((tmp_path / "bags" / "norender" / "summary.json").read_text())
    assert not summary["crashed"] and summary["failsafe_landing_s"] == 5.0
    assert 10.0 < summary["landed_at_s"] < 12.5 and summary["sim_time_s"] == summary["landed_at_s"]  # ended early
    instants = int(summary["sim_time_s"]) + 1  # vision every 1 s from t_0 = 0
    assert summary["render_failures"] == instants and summary["vision_frames"] == 0
    assert summary["holds_rejected"] == 0 and summary["min_wall_clearance_m"] > 0.9  # held, then down
    assert "the vision chain failed" in run.stderr and re.search(r"render failures [1-9]", run.stdout)
    logs = tmp_path / "bags" / "norender" / "logs"
    assert "t=5.000 s: vision lost: no accepted frame for 5.0 s" in (logs / "planner_node.log").read_text()
    assert "LANDED at t=" in (logs / "dynamics_node.log").read_text()
    leftovers = [p.name for p in tmp_path.iterdir() if p.name != "bags"]
    assert leftovers == [], f"temporary folders left behind: {leftovers}"


def _cpu_s(pid: int, last: float = 0.0) -> float:
    """User + system CPU seconds of a process; `last` once it has ended (a POV-Ray that finished
    its frame and exited spins no more than one asleep on its stopped renderer's pipe)."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except FileNotFoundError:
        return last
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _child(pid: int, name: str) -> int | None:
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            comm, rest = stat.read_text().rsplit(")", 1)
        except OSError:
            continue
        if comm.endswith(f"({name}") and int(rest.split()[1]) == pid:
            return int(stat.parent.name)
    return None


def _kill_stopped_renderer(pid: int | None) -> None:
    """A failed run leaves the stopped render node behind (its POV-Ray spun 2.5 h once): kill it, if
    it is still that node (POV-Ray dies with it, by its parent-death signal)."""
    try:
        if pid is not None and b"render_node" in Path(f"/proc/{pid}/cmdline").read_bytes():
            os.kill(pid, signal.SIGKILL)
    except (FileNotFoundError, ProcessLookupError):
        pass


def test_a_hung_renderer_times_out_is_killed_and_listed_and_its_povray_sleeps(tmp_path):
    # 3 s per timed-out hold: the run (the holds from the stop to the failsafe, 5 s of sim) outlasts the
    # wait for POV-Ray to end its frame (with 0.5 s, a loaded machine ended the run, and POV-Ray, first);
    # 14 s of sim keep those holds inside the run for a stop as late as t = 9 s (at 8 s, one at t = 5 s
    # left two)
    env = sim_env(tmp_path)
    proc = subprocess.Popen([SIM, *SMALL, "--duration", "14", "--out", str(tmp_path / "bags"), "--name", "hung",
                             "--param", "dynamics_node:lockstep_timeout_s:=3.0"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=env)
    pid = None
    try:
        pid = int(wait_for_line(proc, r"started render_node \(pid (\d+)\)", 120)[1])
        wait_for_line(proc, r"started dynamics_node", 120)
        deadline = time.monotonic() + 60
        while (povray := _child(pid, "povray")) is None or _cpu_s(povray) < 0.5:  # frames are rendered
            assert time.monotonic() < deadline and proc.poll() is None, "POV-Ray never rendered"
            time.sleep(0.05)
        os.kill(pid, signal.SIGSTOP)  # most likely in the middle of a frame
        settle = time.monotonic() + 30.0  # POV-Ray ends the frame it renders (on a loaded machine, > 10 s once)
        before = _cpu_s(povray)
        while True:
            time.sleep(0.5)
            now = _cpu_s(povray, before)
            if now - before <= 0.05:
                break
            assert time.monotonic() < settle, "POV-Ray never stopped rendering"
            before = now
        before = _cpu_s(povray, now)
        time.sleep(2.0)
        assert _cpu_s(povray, before) - before < 0.2, "POV-Ray spins while its renderer is stopped"
        assert proc.wait(timeout=180) == EXIT_VISION
    finally:
        if proc.poll() is None:
            proc.kill()
        _kill_stopped_renderer(pid)
    summary = json.loads((tmp_path / "bags" / "hung" / "summary.json").read_text())
    assert summary["lockstep_timeouts"] >= 3
    assert summary["nodes_killed_at_shutdown"] == ["render_node"]


def test_a_second_sigint_hurries_the_shutdown_and_the_run_still_ends_clean(tmp_path):
    # two_corridors: a mission long enough to be in flight at the first progress line on a fast machine
    proc = subprocess.Popen([SIM, "--scene", "two_corridors", "--resolution", "320x240", "--duration", "120",
                             "--out", str(tmp_path / "bags"), "--name", "twice"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=sim_env(tmp_path))
    try:
        wait_for_line(proc, r"started dynamics_node", 120)
        assert flight_pids(tmp_path), "no node runs with the run's TMPDIR"
        wait_for_line(proc, r"\[sim\] t +[1-9]", 120)  # in flight (a progress line every 10 s)
        proc.send_signal(signal.SIGINT)
        time.sleep(1.5)
        proc.send_signal(signal.SIGINT)
        out, _ = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == EXIT_SIGINT, out
    assert b"Traceback" not in out
    summary = json.loads((tmp_path / "bags" / "twice" / "summary.json").read_text())
    assert summary["interrupted"] and summary["sim_time_s"] > 0.0 and summary["processes_died"] == []
    assert (tmp_path / "bags" / "twice" / "metadata.yaml").is_file()  # the bag was closed
    assert flight_pids(tmp_path) == []
    assert [p.name for p in tmp_path.iterdir()] == ["bags"]  # the temporary folder is gone
    domain_pool.acquire(summary["ros_domain_id"]).release()  # the domain is free again


def test_summary_json_is_strict(tmp_path):
    from corridor_bringup.run_report import write_summary

    write_summary(tmp_path / "s.json", {"a": float("nan"), "b": [1.0, float("inf")], "c": {"d": -float("inf")}})
    assert json.loads((tmp_path / "s.json").read_text()) == {"a": None, "b": [1.0, None], "c": {"d": None}}
