"""The Dask side of a campaign: the cluster (a local one, or a scheduler that retries no task),
the flights placed on it, and each flight's outcome whatever becomes of its worker or of the
scheduler (no ROS import here)."""
from __future__ import annotations

import logging
import os
import signal
import time
import uuid
from collections.abc import Iterator
from concurrent.futures import CancelledError
from contextlib import contextmanager, suppress
from itertools import islice
from pathlib import Path

import dask
from distributed import Client, Future, LocalCluster
from distributed.scheduler import KilledWorker

from corridor_bringup.campaign_flight import DIED, STOP_MARKER, fly, interrupt_flights, read_record, write_record
from corridor_bringup.campaign_spec import Flight

STOP_GRACE_S = 120.0
"""Wall seconds the flights in flight get to end after a Ctrl-C or the loss of the scheduler."""
POLL_S = 0.2
INTERRUPT_EVERY_S = 2.0
"""While the campaign stops: how often the supervisors of the flights in flight are looked for
on every worker (one may start after the last look)."""


class EngineLost(RuntimeError):
    """The scheduler is gone: no flight has an outcome from it any more."""


class Refused(ValueError):
    """A cluster the campaign will not use (one line, exit 2)."""


class Stop:
    """The campaign's SIGINT and SIGTERM handler: the first signal, read by the flight loop."""

    def __init__(self) -> None:
        self.signum: int | None = None

    def __call__(self, signum: int, frame: object) -> None:
        self.signum = self.signum or signum


def _allowed_failures(dask_scheduler) -> int:
    return dask_scheduler.allowed_failures


@contextmanager
def engine(address: str | None, workers: int | None) -> Iterator[tuple[Client, int]]:
    """(client, flights at once): the cluster at `address` (`workers`, else all its threads,
    at once; TLS as Dask's configuration says, `distributed.comm.tls.*`), refused unless its
    scheduler retries no task (`allowed-failures` 0); or a local one of `workers` (else the
    CPU count) single-threaded worker processes started here, with that setting, which ignore
    SIGINT (a Ctrl-C on the terminal is the campaign's to handle)."""
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
        if address:
            try:
                client = Client(address)
            except TypeError as e:  # distributed's word for a tls:// address without a TLS configuration
                raise Refused(f"--address {address}: {e}") from None
            with client:
                failures = client.run_on_scheduler(_allowed_failures)
                if failures != 0:
                    raise Refused(f"the scheduler at {address} retries a task whose worker is lost (allowed-failures "
                                  f"{failures}): a retried flight could share its folder with a run still alive; "
                                  "start it with DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES=0")
                yield client, workers or max(1, sum(client.nthreads().values()))
        else:
            workers = workers or os.cpu_count() or 1
            handler = signal.signal(signal.SIGINT, signal.SIG_IGN)  # inherited by the worker processes
            try:
                cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                       dashboard_address=None, silence_logs=logging.WARNING)
            finally:
                signal.signal(signal.SIGINT, handler)
            with cluster, Client(cluster) as client:
                yield client, workers


def lost_record(out: Path, flight: Flight, status: str, error: str) -> dict:
    """The record of a flight that has none of its own (its worker or the engine lost, or never
    started); the flight's own record if its worker wrote one after all. Written either way."""
    record = read_record(out, flight.name)
    if record is None:
        console = out / "logs" / f"{flight.name}.log"
        record = {"flight": flight.name, "status": status, "exit_code": None, "error": error,
                  "console_log": str(console.relative_to(out)) if console.is_file() else None}
        write_record(out, record)
    return record


def outcome(client: Client, future: Future, flight: Flight, out: Path) -> dict:
    """A finished future's record; EngineLost when the scheduler is gone."""
    try:
        return future.result()
    except CancelledError as e:
        if client.status != "running":
            raise EngineLost(f"lost the scheduler ({client.status}): {e}") from None
        return lost_record(out, flight, DIED, f"cancelled: {e}")
    except KilledWorker as e:
        return lost_record(out, flight, DIED, f"its worker was lost: {e}")
    except Exception as e:  # the flight's task failed on its worker
        return lost_record(out, flight, DIED, f"{type(e).__name__}: {e}")


def run_flights(client: Client, flights: list[Flight], window: int, root: Path, out: Path,
                timeout_s: float, stop: Stop) -> Iterator[tuple[Flight, dict]]:
    """(flight, record) as flights end, at most `window` of them in flight at once. Once `stop`
    has a signal, nothing more starts and the flights in flight are interrupted (their
    supervisors, on every worker), for up to `STOP_GRACE_S`. EngineLost if the scheduler goes."""
    todo = iter(flights)
    running: dict[Future, Flight] = {}

    def submit(flight: Flight) -> None:
        # a key of its own: another campaign on a shared scheduler may fly a flight of this name
        running[client.submit(fly, flight, str(root), str(out), timeout_s, key=f"flight-{flight.name}-"
                              f"{uuid.uuid4().hex}", pure=False)] = flight

    for flight in islice(todo, window):
        submit(flight)
    stopped_at = looked_at = None
    while running:
        if stop.signum is not None:
            now = time.monotonic()
            if stopped_at is None:
                stopped_at = now
                (out / STOP_MARKER).touch()  # a flight whose task starts now does not fly
            if now - stopped_at > STOP_GRACE_S:
                return
            if looked_at is None or now - looked_at > INTERRUPT_EVERY_S:
                looked_at = now
                with suppress(OSError, CancelledError, TimeoutError):  # the scheduler gone too: outcome() says so
                    client.run(interrupt_flights, [f.name for f in running.values()], on_error="ignore")
        done = [f for f in running if f.done()]
        if not done:
            time.sleep(POLL_S)
            continue
        for future in done:
            flight = running.pop(future)
            record = outcome(client, future, flight, out)
            future.release()
            yield flight, record
            if stop.signum is None and (nxt := next(todo, None)) is not None:
                submit(nxt)
