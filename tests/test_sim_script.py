"""./scripts/sim.sh end to end: its exit codes (success, crash, a node that dies) and its outputs."""
import json
import os
import re
import signal
import subprocess
import time
from pathlib import Path

from sim_helpers import sim_env, wait_for_line

SIM = str(Path(__file__).resolve().parents[1] / "scripts" / "sim.sh")
SMALL = ["--resolution", "320x240"]


def test_success_flies_test_turn_and_writes_the_run_folder(tmp_path):
    run = subprocess.run([SIM, "--scene", "test_turn", *SMALL, "--duration", "30", "--out", str(tmp_path),
                          "--name", "ok", "--seed", "3"], capture_output=True, text=True, timeout=300, env=sim_env())
    assert run.returncode == 0, run.stdout + run.stderr
    folder = tmp_path / "ok"
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["mission_complete"] and not summary["crashed"]
    assert summary["seed"] == 3 and summary["scene"] == "test_turn"
    assert summary["distance_flown_m"] > 7.0
    assert summary["vision_frames"] >= 9 and summary["vision_rejected"] < summary["vision_frames"] // 2
    assert summary["min_wall_clearance_m"] > 0.48
    assert summary["wall_time_s"] > 0 and summary["render_time_s"] > 0
    for name in ("metadata.yaml", "ok.mcap", "trajectory.png", "errors.png", "logs/dynamics_node.log"):
        assert (folder / name).stat().st_size > 0, name
    # nothing in flight is lost at the stop: every odometry period the simulator published is in the bag
    published = int(re.search(r"published (\d+) odometry periods", (folder / "logs/dynamics_node.log").read_text())[1])
    for topic in ("/odom", "/ground_truth/odom", "/range/front"):
        assert summary["recorded_counts"][topic] == published, topic
    assert "[sim] t " in run.stdout


def test_a_crash_exits_1_and_is_summarised(tmp_path):
    scene = tmp_path / "narrow.yaml"
    # 0.9 m wide: the vehicle (radius 0.48 m) touches a wall where it starts.
    scene.write_text("name: narrow\nwidth: 0.9\nheight: 3.0\ncorridors:\n"
                     "- {start: [0.0, 0.0], direction: [1, 0], length: 10.0}\n")
    run = subprocess.run([SIM, "--scene", str(scene), *SMALL, "--duration", "30", "--out", str(tmp_path),
                          "--name", "crash"], capture_output=True, text=True, timeout=300, env=sim_env())
    assert run.returncode == 1, run.stdout + run.stderr
    summary = json.loads((tmp_path / "crash" / "summary.json").read_text())
    assert summary["crashed"] and not summary["mission_complete"]


def test_a_node_that_dies_exits_3(tmp_path):
    proc = subprocess.Popen([SIM, "--scene", "test_turn", *SMALL, "--duration", "60", "--out", str(tmp_path),
                             "--name", "died"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, env=sim_env())
    try:
        pid = int(wait_for_line(proc, r"started vp_attitude_node \(pid (\d+)\)", 120)[1])
        wait_for_line(proc, r"started dynamics_node", 120)  # the chain is up: the flight begins
        time.sleep(3.0)
        os.kill(pid, signal.SIGKILL)
        out, _ = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 3, out
    assert b"vp_attitude_node died" in out
    # its log tail has the supervisor's last words for it (the node was killed without a word)
    assert b"[sim] vp_attitude_node ended with signal SIGKILL at sim time" in out
    summary = json.loads((tmp_path / "died" / "summary.json").read_text())
    assert summary["processes_died"] == ["vp_attitude_node"]
