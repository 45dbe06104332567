"""The machine's ROS domain pool: parallel runs get different domains, a held domain is
refused, a killed holder frees its domain, and two supervisors never share one."""
import os
import re
import signal
import socket
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from corridor_bringup import domain_pool
from corridor_bringup.domain_pool import (
    DomainBusy,
    acquire,
    has_participants,
    requested_domain,
    rtps_discovery_ports,
)

HOLDER = textwrap.dedent("""
    import sys, time
    from pathlib import Path
    from corridor_bringup.domain_pool import acquire
    requested = None if sys.argv[2] == "auto" else int(sys.argv[2])
    lease = acquire(requested, lock_dir=Path(sys.argv[1]), domains=range(90, 96))
    print(lease.domain, flush=True)
    sys.stdin.readline()
""")


def holder(lock_dir: Path, requested: str = "auto") -> tuple[subprocess.Popen, int]:
    """A process holding a domain until its stdin closes; (process, its domain)."""
    proc = subprocess.Popen([sys.executable, "-c", HOLDER, str(lock_dir), requested], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    assert line.strip().isdigit(), f"holder failed: {line!r}"
    return proc, int(line)


def free_domains(n: int) -> list[int]:
    """n domains of 90..95 without DDS participants on this machine right now."""
    free = [d for d in range(90, 96) if not has_participants(d)]
    if len(free) < n:
        pytest.skip(f"domains 90..95 are in use on this machine: {free} free")
    return free[:n]


def test_two_parallel_acquisitions_get_different_domains(tmp_path):
    free_domains(2)
    procs = [subprocess.Popen([sys.executable, "-c", HOLDER, str(tmp_path), "auto"], stdin=subprocess.PIPE,
                              stdout=subprocess.PIPE, text=True) for _ in range(3)]
    domains = [int(p.stdout.readline()) for p in procs]
    for p in procs:
        p.communicate("\n", timeout=10)
    assert len(set(domains)) == 3, domains
    assert all(90 <= d <= 95 for d in domains)


def test_a_held_domain_is_refused_with_its_holder(tmp_path):
    proc, domain = holder(tmp_path)
    try:
        with pytest.raises(DomainBusy, match=rf"ROS_DOMAIN_ID {domain} is held by another run \(pid {proc.pid}\)"):
            acquire(domain, lock_dir=tmp_path)
        with acquire(lock_dir=tmp_path, domains=range(90, 96)) as other:
            assert other.domain != domain
    finally:
        proc.communicate("\n", timeout=10)
    with acquire(domain, lock_dir=tmp_path) as lease:  # released with its holder's end
        assert lease.domain == domain


def test_a_killed_holder_frees_its_domain(tmp_path):
    proc, domain = holder(tmp_path)
    with pytest.raises(DomainBusy):
        acquire(domain, lock_dir=tmp_path)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=10)
    with acquire(domain, lock_dir=tmp_path) as lease:
        assert lease.domain == domain and lease.env({})["ROS_DOMAIN_ID"] == str(domain)


def test_a_child_given_the_lock_keeps_the_domain_held(tmp_path):
    lease = acquire(free_domains(1)[0], lock_dir=tmp_path)
    child = subprocess.Popen([sys.executable, "-c", "import sys; sys.stdin.readline()"], stdin=subprocess.PIPE,
                             pass_fds=(lease.fd,), text=True)
    lease.release()
    with pytest.raises(DomainBusy):
        acquire(lease.domain, lock_dir=tmp_path)
    child.communicate("\n", timeout=10)
    acquire(lease.domain, lock_dir=tmp_path).release()


def test_a_domain_with_a_participant_outside_the_pool_is_skipped(tmp_path):
    first, second = free_domains(2)
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("0.0.0.0", rtps_discovery_ports(first)[3]))  # as a 4th participant of `first` would
        assert has_participants(first)
        with acquire(lock_dir=tmp_path, domains=[first, second]) as lease:
            assert lease.domain == second
        with acquire(first, lock_dir=tmp_path) as lease:  # asked for by name: the user's own tools may be there
            assert lease.domain == first
    with acquire(lock_dir=tmp_path, domains=[second]), pytest.raises(DomainBusy, match="no free ROS domain"):
        acquire(lock_dir=tmp_path, domains=[second])


def test_discovery_ports_follow_the_rtps_mapping():
    assert rtps_discovery_ports(57, 2) == [21660, 21662]
    assert rtps_discovery_ports(0, 1) == [7410]


def test_requested_domain_reads_ros_domain_id():
    assert requested_domain({}) is None and requested_domain({"ROS_DOMAIN_ID": " "}) is None
    assert requested_domain({"ROS_DOMAIN_ID": "16"}) == 16
    for bad in ("abc", "-1", "233"):
        with pytest.raises(ValueError, match="not a ROS domain"):
            requested_domain({"ROS_DOMAIN_ID": bad})


FAKE_NODE = """#!/bin/sh
# run_node.sh stand-in: note (supervisor pid, domain, lock descriptor held?) then wait for
# every node of both supervisors (10) or 30 s.
held=$(ls -l /proc/$$/fd | grep -c corridor_fisheye_domains)
echo "$PPID $ROS_DOMAIN_ID $held" > "$NOTES/$$"
i=0
while [ "$(ls "$NOTES" | wc -l)" -lt 10 ] && [ $i -lt 300 ]; do sleep 0.1; i=$((i+1)); done
"""


def supervisor(tmp_path: Path, run_node: Path, name: str, env: dict) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "corridor_bringup.mission", "--run-node", str(run_node),
                             "--out", str(tmp_path), "--name", name, "--startup-timeout", "1"],
                            env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def test_two_concurrent_supervisors_get_different_domains_and_a_held_one_is_refused(tmp_path):
    notes = tmp_path / "notes"
    notes.mkdir()
    run_node = tmp_path / "run_node.sh"
    run_node.write_text(FAKE_NODE)
    run_node.chmod(0o755)
    env = {k: v for k, v in os.environ.items() if k != "ROS_DOMAIN_ID"} | {"NOTES": str(notes)}
    procs = [supervisor(tmp_path, run_node, f"run{i}", env) for i in range(2)]
    outs = [p.communicate(timeout=120)[0] for p in procs]
    rows = [(f.read_text().split()) for f in notes.iterdir()]
    by_supervisor: dict[str, set[str]] = {}
    for ppid, domain, held in rows:
        by_supervisor.setdefault(ppid, set()).add(domain)
        assert held == "1", f"node of supervisor {ppid} does not hold the domain's lock"
    assert len(rows) == 10, outs
    assert sorted(by_supervisor) == sorted(str(p.pid) for p in procs), outs
    assert all(len(d) == 1 for d in by_supervisor.values()), by_supervisor
    assert len(set.union(*by_supervisor.values())) == 2, by_supervisor
    for p, out in zip(procs, outs):  # the fake nodes wrote no bag: exit 3, each with its domain in the log
        assert p.returncode == 3 and re.search(r"ROS domain \d+", out), out

    with domain_pool.acquire(lock_dir=domain_pool.LOCK_DIR) as lease:
        refused = supervisor(tmp_path, run_node, "refused", env | {"ROS_DOMAIN_ID": str(lease.domain)})
        out = refused.communicate(timeout=60)[0]
    assert refused.returncode == 2
    assert out.strip() == (f"sim.sh: error: ROS_DOMAIN_ID {lease.domain} is held by another run (pid {os.getpid()}); "
                           "unset ROS_DOMAIN_ID to get a free one"), out
    assert not (tmp_path / "refused").exists() and not (tmp_path / "refused-logs").exists()
