"""The machine's pool of ROS_DOMAIN_IDs: a run holds one domain for its whole life, so two
runs on one machine never share a ROS graph (no ROS import: locks and sockets only).

A domain is held by an exclusive `flock` on `<lock dir>/<domain>.lock`. The kernel drops
the lock when the last process holding the open file ends, so a killed run frees its domain
without clean-up; children given the lock's descriptor (`DomainLease.fd`) keep the domain
held as long as any of them lives. A free domain is one whose lock can be taken and where
no DDS participant is alive without the pool (a test or a node started by hand): such a
participant has bound one of the domain's RTPS unicast discovery ports.
"""
from __future__ import annotations

import errno
import fcntl
import os
import socket
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Self

LOCK_DIR = Path("/tmp/corridor_fisheye_domains")
DOMAINS = range(1, 102)
"""1..101: domain 0 is every ROS tool's default; above 101 the RTPS ports of a domain
reach Linux's ephemeral port range."""
PARTICIPANTS_PROBED = 32


class DomainBusy(RuntimeError):
    """The requested domain is held by another run, or no domain of the pool is free."""


@dataclass
class DomainLease:
    """A held domain: `env()` for the processes of the run, `fd` to hand to them."""

    domain: int
    fd: int

    def env(self, base: Mapping[str, str] | None = None) -> dict[str, str]:
        """`base` (the current environment by default) with this ROS_DOMAIN_ID."""
        return {**(os.environ if base is None else base), "ROS_DOMAIN_ID": str(self.domain)}

    def release(self) -> None:
        if self.fd >= 0:
            os.close(self.fd)
            self.fd = -1

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc: object) -> None:
        self.release()


def rtps_discovery_ports(domain: int, participants: int = PARTICIPANTS_PROBED) -> list[int]:
    """Metatraffic unicast ports of the first participants of `domain` (RTPS 2.2 §9.6.1.1:
    7400 + 250·domain + 10 + 2·participant)."""
    return [7400 + 250 * domain + 10 + 2 * p for p in range(participants)]


def has_participants(domain: int) -> bool:
    """Whether a DDS participant of this machine has bound one of the domain's discovery ports."""
    for port in rtps_discovery_ports(domain):
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            try:
                s.bind(("0.0.0.0", port))
            except OSError as e:
                if e.errno == errno.EADDRINUSE:
                    return True
                raise
    return False


def _try_lock(domain: int, lock_dir: Path) -> int | None:
    """The descriptor of the domain's lock file, locked; None when another process holds it."""
    lock_dir.mkdir(parents=True, exist_ok=True)
    fd = os.open(lock_dir / f"{domain}.lock", os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o666)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(fd)
        return None
    os.ftruncate(fd, 0)
    os.write(fd, f"{os.getpid()}\n".encode())
    return fd


def holder(domain: int, lock_dir: Path = LOCK_DIR) -> str:
    """The pid written by the domain's last holder ('' if none)."""
    try:
        return (lock_dir / f"{domain}.lock").read_text().strip()
    except FileNotFoundError:
        return ""


def acquire(requested: int | None = None, lock_dir: Path = LOCK_DIR, domains: Iterable[int] = DOMAINS) -> DomainLease:
    """Hold `requested`, or else the first free domain of `domains`; DomainBusy if it cannot be had.

    A requested domain is only checked against the pool's locks: the user may have a viewer
    or a tool of their own on it."""
    if requested is not None:
        fd = _try_lock(requested, lock_dir)
        if fd is None:
            raise DomainBusy(f"ROS_DOMAIN_ID {requested} is held by another run (pid {holder(requested, lock_dir)}); "
                             f"unset ROS_DOMAIN_ID to get a free one")
        return DomainLease(requested, fd)
    for domain in domains:
        fd = _try_lock(domain, lock_dir)
        if fd is None:
            continue
        if not has_participants(domain):
            return DomainLease(domain, fd)
        os.close(fd)
    raise DomainBusy(f"no free ROS domain in {lock_dir}: every one is held by a run or has DDS participants")


def requested_domain(env: Mapping[str, str] | None = None) -> int | None:
    """The ROS_DOMAIN_ID the user set (None when unset or empty); ValueError if not a domain."""
    value = (os.environ if env is None else env).get("ROS_DOMAIN_ID", "").strip()
    if not value:
        return None
    if not value.isdigit() or not 0 <= int(value) <= 232:
        raise ValueError(f"ROS_DOMAIN_ID={value!r} is not a ROS domain (0..232)")
    return int(value)


def main(argv: list[str] | None = None) -> int:
    """``python -m corridor_bringup.domain_pool CMD ...``: run CMD holding a domain of the pool
    (the requested ROS_DOMAIN_ID, or a free one), with ROS_DOMAIN_ID set to it. The test
    command runs pytest this way, so in-process tests never share a graph with a flight."""
    import sys

    argv = sys.argv[1:] if argv is None else argv
    if not argv:
        print("usage: python -m corridor_bringup.domain_pool CMD [ARGS...]", file=sys.stderr)
        return 2
    try:
        lease = acquire(requested_domain())
    except (DomainBusy, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    os.set_inheritable(lease.fd, True)  # held by CMD for its whole life
    os.execvpe(argv[0], argv, lease.env(os.environ))


if __name__ == "__main__":
    raise SystemExit(main())
