"""A campaign flight's outcome: exit, failure, hang and death are recorded as such; only a
finished flight is skipped on resume; the report's numbers per cell."""
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from corridor_bringup import campaign_flight
from corridor_bringup.campaign_flight import (
    DIED,
    FAILED,
    OK,
    TIMEOUT,
    complete_summary,
    flight_env,
    flight_processes,
    fly,
    previous,
    run_process,
    stop_leftovers,
)
from corridor_bringup.campaign_report import cell_stats, report_md, write_tables
from corridor_bringup.campaign_spec import Flight

PY = sys.executable


@pytest.mark.parametrize("code, status, exit_code", [
    ("print('flying')", OK, 0),
    ("raise SystemExit(2)", FAILED, 2),
    ("import os, signal; os.kill(os.getpid(), signal.SIGKILL)", DIED, -9),
])
def test_a_flight_process_ends_as_ok_failed_or_died(tmp_path, code, status, exit_code):
    assert run_process([PY, "-c", code], dict(os.environ), 30, tmp_path / "log") == (status, exit_code)


def test_a_hung_flight_is_stopped_at_its_timeout_and_recorded(tmp_path, monkeypatch):
    monkeypatch.setattr(campaign_flight, "STOP_GRACE_S", 1.0)
    ignores_sigterm = "import signal, time; signal.signal(signal.SIGTERM, signal.SIG_IGN); print('up', flush=True); " \
                      "time.sleep(60)"
    start = time.monotonic()
    assert run_process([PY, "-c", ignores_sigterm], dict(os.environ), 1.0, tmp_path / "log") == (TIMEOUT, -9)
    assert time.monotonic() - start < 10
    log = (tmp_path / "log").read_text()
    assert log.startswith("up") and "stopped after the flight's timeout of 1 s" in log
    stops_on_sigterm = "import time; time.sleep(60)"
    assert run_process([PY, "-c", stops_on_sigterm], dict(os.environ), 0.5, tmp_path / "log2") == (TIMEOUT, -15)


def test_processes_a_flight_leaves_behind_are_stopped(tmp_path, monkeypatch):
    monkeypatch.setattr(campaign_flight, "LEFTOVER_GRACE_S", 1.0)
    tmp = tmp_path / "flight_tmp"
    tmp.mkdir()
    leave = ("import subprocess, sys; code = 'import signal, time; signal.signal(signal.SIGINT, signal.SIG_IGN); "
             "time.sleep(60)'; [subprocess.Popen([sys.executable, '-c', c], start_new_session=True) "
             "for c in (code, 'import time; time.sleep(60)')]")
    other = tmp_path / "other_tmp"  # another flight's process: untouched
    with subprocess.Popen([PY, "-c", "import sys; sys.stdin.read()"], env=flight_env(other), stdin=subprocess.PIPE):
        try:
            assert run_process([PY, "-c", leave], flight_env(tmp), 30, tmp_path / "log") == (OK, 0)
            assert len(flight_processes(tmp)) == 2 and len(flight_processes(other)) == 1
            start = time.monotonic()
            assert len(stop_leftovers(tmp)) == 2
            assert flight_processes(tmp) == [] and len(flight_processes(other)) == 1
            assert time.monotonic() - start < 5
        finally:
            campaign_flight.LEFTOVER_GRACE_S = 0.0
            stop_leftovers(tmp)
            stop_leftovers(other)


def test_the_flight_environment_has_no_domain_and_its_own_temp(tmp_path, monkeypatch):
    monkeypatch.setenv("ROS_DOMAIN_ID", "16")
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "SUBNET")
    env = flight_env(tmp_path)
    assert "ROS_DOMAIN_ID" not in env and env["ROS_AUTOMATIC_DISCOVERY_RANGE"] == "LOCALHOST"
    assert env["TMPDIR"] == str(tmp_path) and env["ROS_LOG_DIR"] == str(tmp_path / "ros_log")


FINISHED = {"mission_complete": True, "crashed": False, "sim_time_s": 12.0, "processes_died": [],
            "interrupted": False}


def test_only_a_finished_flight_counts_as_done(tmp_path):
    flight = Flight("cell", "test_turn", 0, (), ())
    folder = tmp_path / "flights" / flight.name
    folder.mkdir(parents=True)
    (tmp_path / "records").mkdir()
    (tmp_path / "records" / f"{flight.name}.json").write_text(json.dumps({"flight": flight.name, "status": OK}))
    assert previous(tmp_path, flight) is None  # no summary
    for broken in ("{", json.dumps({**FINISHED, "interrupted": True}), json.dumps({"sim_time_s": 1.0})):
        (folder / "summary.json").write_text(broken)
        assert complete_summary(folder) is None and previous(tmp_path, flight) is None
    (folder / "summary.json").write_text(json.dumps(FINISHED))
    assert previous(tmp_path, flight) == {"flight": flight.name, "status": OK}


def test_a_flight_whose_supervisor_fails_at_once_is_recorded_with_its_log(tmp_path):
    # a resolution the spec would refuse, to make the supervisor fail before any node starts
    flight = Flight("bad", "test_turn", 0, (("resolution", "320by240"),), ())
    stale = tmp_path / "flights" / f"{flight.name}-logs" / "old.log"  # of an unfinished earlier try
    stale.parent.mkdir(parents=True)
    stale.write_text("old")
    record = fly(flight, str(Path(__file__).resolve().parents[3]), str(tmp_path), 60.0)
    assert record["status"] == FAILED and record["exit_code"] not in (0, None)
    assert record["console_log"] == "logs/bad_seed0.log"
    assert "320by240" in (tmp_path / record["console_log"]).read_text()
    assert json.loads((tmp_path / "records" / "bad_seed0.json").read_text()) == record
    assert not stale.exists()
    assert record["node_logs"] is None  # refused before any node started: no node log, nothing left


def test_a_flight_whose_task_starts_while_the_campaign_stops_is_not_run(tmp_path):
    (tmp_path / campaign_flight.STOP_MARKER).touch()
    record = fly(Flight("c", "test_turn", 0, (), ()), "/nowhere", str(tmp_path), 60.0)
    assert record["status"] == campaign_flight.NOT_RUN
    assert json.loads((tmp_path / "records" / "c_seed0.json").read_text()) == record
    assert not (tmp_path / "logs" / "c_seed0.log").exists()  # nothing was started


def row(cell: str, status: str = OK, **summary) -> dict:
    return {"cell": cell, "flight": f"{cell}_x", "status": status, "exit_code": 0 if status == OK else 2,
            "console_log": f"logs/{cell}.log", **summary}


def test_cell_statistics_and_the_report_by_number(tmp_path):
    good = [row("a", mission_complete=True, crashed=False, max_lateral_deviation_m=d, vision_frames=10,
                vision_rejected=r, attitude_error_median_deg=e, attitude_error_p99_deg=2 * e)
            for d, r, e in ((0.1, 0, 0.5), (0.2, 1, 0.7), (0.3, 0, 0.9), (0.4, 3, 1.1))]
    crashed = row("a", mission_complete=False, crashed=True, max_lateral_deviation_m=1.5, vision_frames=10,
                  vision_rejected=0, attitude_error_median_deg=float("nan"), attitude_error_p99_deg=None)
    lost = row("b", status=DIED)
    # a flight that timed out: its run's figures are listed apart, not counted
    late = row("a", status=TIMEOUT, mission_complete=False, crashed=False, max_lateral_deviation_m=9.0,
               vision_frames=100, vision_rejected=100, attitude_error_median_deg=9.0, attitude_error_p99_deg=99.0)
    assert cell_stats(good + [crashed, late]) == {**cell_stats(good + [crashed]), "flights": 6, "failed": 1,
                                                  "success_rate": pytest.approx(4 / 6)}
    s = cell_stats(good + [crashed])
    assert s["flights"] == 5 and s["failed"] == 0 and s["success_rate"] == pytest.approx(0.8)
    assert s["lateral_median_m"] == pytest.approx(0.3)
    assert s["lateral_p95_m"] == pytest.approx(0.4 + 0.8 * 1.1)  # numpy's linear interpolation
    assert s["vision_failure_rate"] == pytest.approx(4 / 50)
    assert s["attitude_median_deg"] == pytest.approx(0.8) and s["attitude_p99_max_deg"] == pytest.approx(2.2)
    b = cell_stats([lost])
    assert b["success_rate"] == 0 and b["failed"] == 1 and b["lateral_median_m"] is None
    md = report_md(good + [crashed, lost, late])
    assert "| a | 6 | 1 | 67% | 0.300 | 1.280 | 8.0% | 0.800 | 2.200 |" in md
    assert "| b | 1 | 1 | 0% | – | – | – | – | – |" in md
    assert "| b_x | died | 2 | [logs/b.log](logs/b.log) |" in md and md.count("[logs/a.log](logs/a.log)") == 6
    assert "| a_x | timeout | – | – | 9.000 | 100 | 100 | 9.000 |" in md
    write_tables(tmp_path, good + [crashed, lost])
    rows = json.loads((tmp_path / "campaign.json").read_text())  # strict JSON: NaN written as null
    assert rows[4]["attitude_error_median_deg"] is None and len(rows) == 6
    lines = (tmp_path / "campaign.csv").read_text().splitlines()
    assert len(lines) == 7 and lines[0].split(",")[:4] == ["cell", "flight", "status", "exit_code"]
    assert not any(math.isnan(v) for r in rows for v in r.values() if isinstance(v, float))
