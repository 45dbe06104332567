"""./scripts/campaign.sh end to end: a 2-flight campaign through Dask's local cluster at
320x240 (160x120 gives the vision no accepted frame on test_turn), then the same spec
resumed; and a flight whose engine fails is recorded while the others go on."""
import json
import os
import subprocess
from pathlib import Path

import dask
import pytest
from distributed import Client, LocalCluster

from corridor_bringup import campaign, campaign_engine, domain_pool
from corridor_bringup.campaign_flight import DIED, OK
from corridor_bringup.campaign_spec import parse_spec

CAMPAIGN = str(Path(__file__).resolve().parents[1] / "scripts" / "campaign.sh")
SPEC = "name: ci\nscenes: [test_turn]\nseeds: [0, 1]\nresolution: 320x240\nduration: 4\ntimeout_s: 240\n"


def test_a_two_flight_campaign_on_the_local_cluster_then_resumed(tmp_path):
    (tmp_path / "ci.yaml").write_text(SPEC)
    out = tmp_path / "out"
    cmd = [CAMPAIGN, str(tmp_path / "ci.yaml"), "--workers", "2", "--out", str(out)]
    run = subprocess.run(cmd, check=False, capture_output=True, text=True, timeout=240)
    assert run.returncode == 0, run.stdout + run.stderr
    rows = json.loads((out / "campaign.json").read_text())
    assert [(r["flight"], r["grid.seed"], r["grid.scene"], r["grid.resolution"], r["grid.duration"])
            for r in rows] == [("test_turn_seed0", 0, "test_turn", "320x240", "4"),
                               ("test_turn_seed1", 1, "test_turn", "320x240", "4")]
    for r, seed in zip(rows, (0, 1)):
        assert (r["status"], r["exit_code"], r["seed"], r["interrupted"]) == (OK, 0, seed, False)
        assert r["sim_time_s"] == pytest.approx(4.0, abs=0.011)
        assert r["vision_frames"] == 5 and r["recorded_counts"]["/fisheye/image_raw"] == 5
        assert r["vision_rejected"] <= 1 and 2.0 < r["distance_flown_m"] < 6.0
        assert (out / "flights" / r["flight"] / "summary.json").is_file()
        assert (out / r["console_log"]).read_text().count("[sim] started") == 5
    # the two flights overlapped: each its own domain, neither the caller's (held by the campaign)
    domains = {r["ros_domain_id"] for r in rows}
    assert len(domains) == 2 and int(os.environ["ROS_DOMAIN_ID"]) not in domains, domains
    csv_lines = (out / "campaign.csv").read_text().splitlines()
    assert len(csv_lines) == 3 and csv_lines[0].startswith("cell,grid.scene,grid.seed,grid.resolution,grid.duration")
    assert "| test_turn | 2 | 0 | 0% |" in (out / "report.md").read_text()  # 4 s: no mission completes
    for png in ("success_rate.png", "lateral_deviation.png", "attitude_error.png"):
        assert (out / png).stat().st_size > 5000, png
    assert '"flights": 2, "ok": 2, "failed": 0' in run.stdout

    mcap = out / "flights" / "test_turn_seed0" / "test_turn_seed0.mcap"
    before = mcap.stat().st_mtime_ns
    again = subprocess.run(cmd, check=False, capture_output=True, text=True, timeout=120)
    assert again.returncode == 0, again.stdout + again.stderr
    assert mcap.stat().st_mtime_ns == before  # not flown again
    assert json.loads((out / "campaign.json").read_text()) == rows
    assert "2/2" in again.stderr


def test_a_flight_whose_worker_fails_is_recorded_and_the_others_go_on(tmp_path, monkeypatch):
    spec = parse_spec({"scenes": ["test_turn"], "seeds": [0, 1, 2]}, "x", tmp_path)

    def fly(flight, root, out, timeout_s):
        if flight.seed == 1:
            raise RuntimeError("worker lost")
        return {"flight": flight.name, "status": OK, "exit_code": 0}

    monkeypatch.setattr(campaign_engine, "fly", fly)
    (tmp_path / "records").mkdir()
    with Client(processes=False, n_workers=1, threads_per_worker=1, dashboard_address=None) as client:
        ended = dict(campaign_engine.run_flights(client, spec.flights(), 1, tmp_path, tmp_path, 10.0,
                                                 campaign_engine.Stop()))
    assert [ended[f]["status"] for f in spec.flights()] == [OK, DIED, OK]
    assert ended[spec.flights()[1]]["error"] == "RuntimeError: worker lost"
    # the campaign's own record of it, as campaign.csv will say
    assert json.loads((tmp_path / "records" / "test_turn_seed1.json").read_text()) == ended[spec.flights()[1]]


def test_the_campaign_holds_its_callers_domain_so_no_flight_gets_it(monkeypatch):
    with domain_pool.acquire() as probe:  # a domain free right now
        mine = probe.domain
    monkeypatch.setenv("ROS_DOMAIN_ID", str(mine))
    with campaign.caller_domain_reserved():
        with pytest.raises(domain_pool.DomainBusy, match=f"pid {os.getpid()}"):
            domain_pool.acquire(mine)
        with domain_pool.acquire() as flight:
            assert flight.domain != mine
    domain_pool.acquire(mine).release()


def test_a_scheduler_that_retries_a_lost_flight_is_refused():
    with LocalCluster(n_workers=1, processes=False, dashboard_address=None) as cluster:  # dask's default: 3 retries
        with pytest.raises(campaign_engine.Refused, match="allowed-failures 3"):
            with campaign_engine.engine(cluster.scheduler_address, None):
                pass


def test_an_existing_cluster_takes_as_many_flights_as_it_has_threads():
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}), \
            LocalCluster(n_workers=1, threads_per_worker=3, processes=False, dashboard_address=None) as cluster:
        with campaign_engine.engine(cluster.scheduler_address, None) as (client, window):
            assert window == 3 and client.submit(sum, [1, 2]).result() == 3
        with campaign_engine.engine(cluster.scheduler_address, 2) as (_, window):
            assert window == 2
