"""./scripts/campaign.sh under the faults of a cluster: a worker killed during a flight, the
scheduler killed mid-campaign, a Ctrl-C. Every flight's processes carry its TMPDIR (under
the test's own temporary folder here), which is how the test finds what is left."""
import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from sim_helpers import flight_pids

from corridor_bringup.campaign_flight import DIED, INTERRUPTED, NOT_RUN, OK

CAMPAIGN = str(Path(__file__).resolve().parents[1] / "scripts" / "campaign.sh")
EXIT_ENGINE, EXIT_SIGINT = 1, 130


def spec(tmp_path: Path, seeds: str, duration: float = 20) -> Path:
    path = tmp_path / "faults.yaml"
    path.write_text(f"name: faults\nscenes: [test_turn]\nseeds: {seeds}\nresolution: 320x240\n"
                    f"duration: {duration}\ntimeout_s: 240\n")
    return path


def campaign_env(tmp: Path, **extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "ROS_DOMAIN_ID"}
    return env | {"TMPDIR": str(tmp), **extra}


def wait_for_supervisor(tmp: Path, flight: str, timeout: float = 120) -> int:
    """The pid of the flight's supervisor once its simulator has started."""
    deadline = time.monotonic() + timeout
    console = tmp / "out" / "logs" / f"{flight}.log"
    while time.monotonic() < deadline:
        if console.is_file() and "started dynamics_node" in console.read_text():
            return _supervisor(tmp, flight)
        time.sleep(0.2)
    raise AssertionError(f"flight {flight} never started its simulator")


def _environ(pid: int) -> list[bytes]:
    """A process's environment; empty once it has exited (between the listing and the read)."""
    try:
        return Path(f"/proc/{pid}/environ").read_bytes().split(b"\0")
    except OSError:
        return []


def _supervisor(tmp: Path, flight: str) -> int:
    folders = list(tmp.glob(f"campaign-{flight}-*"))
    assert len(folders) == 1, folders
    pids = [p for p in flight_pids(folders[0]) if f"TMPDIR={folders[0]}".encode() in _environ(p)]
    assert len(pids) == 1, pids
    return pids[0]


def gone_within(tmp: Path, seconds: float) -> float:
    """Wall seconds until no flight process and no campaign-* folder is left in `tmp`."""
    start = time.monotonic()
    while flight_pids(tmp) or list(tmp.glob("campaign-*")):
        assert time.monotonic() - start < seconds, (flight_pids(tmp), list(tmp.glob("campaign-*")))
        time.sleep(0.2)
    return time.monotonic() - start


def table(out: Path) -> dict[str, dict]:
    with (out / "campaign.csv").open() as f:
        return {r["flight"]: r for r in csv.DictReader(f)}


def assert_records_agree(out: Path) -> None:
    rows = table(out)
    for name, row in rows.items():
        record = json.loads((out / "records" / f"{name}.json").read_text())
        assert record["status"] == row["status"], (name, record, row)


def local_campaign(tmp_path: Path, seeds: str, out: Path, stderr: int) -> subprocess.Popen:
    """campaign.sh on a one-worker local cluster, in a session of its own (a terminal's process group)."""
    return subprocess.Popen([CAMPAIGN, str(spec(tmp_path, seeds)), "--workers", "1", "--out", str(out)],
                            stdout=subprocess.PIPE, stderr=stderr, env=campaign_env(tmp_path), start_new_session=True)


def test_a_flight_dies_with_its_worker_and_leaves_nothing(tmp_path):
    out = tmp_path / "out"
    proc = local_campaign(tmp_path, "[0]", out, subprocess.STDOUT)
    try:
        supervisor = wait_for_supervisor(tmp_path, "test_turn_seed0")
        worker = int(Path(f"/proc/{supervisor}/stat").read_text().rsplit(")", 1)[1].split()[1])
        assert len(flight_pids(tmp_path)) >= 6  # the supervisor, five nodes and POV-Ray
        os.kill(worker, signal.SIGKILL)
        gone_within(tmp_path, 15.0)
        output, _ = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == 0, output.decode()
    rows = table(out)
    assert rows["test_turn_seed0"]["status"] == DIED
    assert rows["test_turn_seed0"].get("sim_time_s", "") == ""  # the interrupted run's figures are not the flight's
    assert_records_agree(out)
    assert "[logs/test_turn_seed0.log](logs/test_turn_seed0.log)" in (out / "report.md").read_text()


def test_losing_the_scheduler_is_an_engine_failure_and_the_rest_is_not_run(tmp_path):
    env = campaign_env(tmp_path, DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES="0")
    address_file = tmp_path / "scheduler.json"
    dask = str(Path(sys.executable).with_name("dask"))
    scheduler = subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                  "--scheduler-file", str(address_file)], env=env, stdout=subprocess.DEVNULL,
                                 stderr=subprocess.DEVNULL)
    worker = campaign = None
    try:
        deadline = time.monotonic() + 60
        while not address_file.is_file():
            assert time.monotonic() < deadline, "no scheduler"
            time.sleep(0.2)
        address = json.loads(address_file.read_text())["address"]
        worker = subprocess.Popen([dask, "worker", address, "--nthreads", "1", "--nworkers", "1", "--host",
                                   "127.0.0.1", "--no-dashboard"], env=env, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL)
        out = tmp_path / "out"
        # 8 s of sim time: a flight on a worker that outlives its scheduler ends soon by itself
        campaign = subprocess.Popen([CAMPAIGN, str(spec(tmp_path, "[0, 1, 2]", duration=8)), "--address", address,
                                     "--workers", "1", "--out", str(out)],
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, start_new_session=True)
        wait_for_supervisor(tmp_path, "test_turn_seed0")
        scheduler.kill()
        _, err = campaign.communicate(timeout=180)
        assert campaign.returncode == EXIT_ENGINE, err.decode()
        errors = [line for line in err.decode().splitlines() if line.startswith("error:")]
        assert len(errors) == 1 and "the engine failed" in errors[0], err.decode()
        gone_within(tmp_path, 30.0)
    finally:
        for p in (campaign, worker, scheduler):
            if p is not None and p.poll() is None:
                p.kill()
                p.wait()
    rows = table(out)
    assert [rows[f"test_turn_seed{s}"]["status"] for s in (1, 2)] == [NOT_RUN, NOT_RUN]
    assert rows["test_turn_seed0"]["status"] in (DIED, INTERRUPTED, OK)
    assert_records_agree(out)


def test_ctrl_c_stops_the_flights_writes_what_is_done_and_exits_130(tmp_path):
    out = tmp_path / "out"
    proc = local_campaign(tmp_path, "[0, 1]", out, subprocess.PIPE)
    try:
        wait_for_supervisor(tmp_path, "test_turn_seed0")
        os.killpg(proc.pid, signal.SIGINT)  # as a terminal's Ctrl-C: the whole process group
        output, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == EXIT_SIGINT, err.decode()
    assert b"Traceback" not in output + err
    assert len([line for line in err.decode().splitlines() if "SIGINT: stopped" in line]) == 1
    assert flight_pids(tmp_path) == [] and list(tmp_path.glob("campaign-*")) == []
    rows = table(out)
    assert (rows["test_turn_seed0"]["status"], rows["test_turn_seed1"]["status"]) == (INTERRUPTED, NOT_RUN)
    summary = json.loads((out / "flights" / "test_turn_seed0" / "summary.json").read_text())
    assert summary["interrupted"]
    assert_records_agree(out)
    assert OK not in {r["status"] for r in rows.values()}
