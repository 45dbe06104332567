"""The campaign command behind scripts/campaign.sh: every flight of a spec's grid as its own
sim.sh run, in parallel on a Dask distributed cluster (a local one by default), with a
progress bar; then campaign.csv, campaign.json, report.md and the plots.

    campaign.sh SPEC.yaml [--workers N] [--address ADDR] [--out DIR]

Faults (README, "Campaigns"): a flight whose worker is lost is `died` (its supervisor stops
with its worker); a scheduler that would retry it is refused (exit 2), since a retry could
share the flight's folder with a run still alive; a lost scheduler ends the campaign with
exit 1, the flights it never started `not_run`; a Ctrl-C (SIGINT) or SIGTERM stops the
flights in flight, which write their summaries (`interrupted`), and exits 128 + N. The
results are written for what is done in every case, from the records on disk, and the same
command again flies what is not.
"""
from __future__ import annotations

import argparse
import json
import logging
import os
import signal
import sys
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
from tqdm import tqdm

from corridor_bringup import domain_pool
from corridor_bringup.campaign_flight import (
    DIED,
    NOT_RUN,
    OK,
    STOP_MARKER,
    complete_summary,
    fly,
    interrupt_flights,
    previous,
    processes_of,
    read_record,
    write_record,
)
from corridor_bringup.campaign_report import write_results
from corridor_bringup.campaign_spec import Flight, Spec, load_spec

EXIT_OK, EXIT_ENGINE, EXIT_USAGE, EXIT_SIGNAL = 0, 1, 2, 128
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


@contextmanager
def caller_domain_reserved() -> Iterator[None]:
    """Hold the caller's own ROS_DOMAIN_ID (when set and free) while the campaign runs, so
    that the pool gives it to no flight (a held one is skipped by the pool anyway)."""
    lease = None
    with suppress(domain_pool.DomainBusy, ValueError):
        if (requested := domain_pool.requested_domain()) is not None:
            lease = domain_pool.acquire(requested)
    try:
        yield
    finally:
        if lease is not None:
            lease.release()


def wait_gone(names: list[str], seconds: float) -> None:
    """Until no process of the flights `names` is left on this machine (at most `seconds`)."""
    deadline = time.monotonic() + seconds
    while processes_of(names) and time.monotonic() < deadline:
        time.sleep(POLL_S)


def fly_all(spec: Spec, out: Path, root: Path, address: str | None, workers: int | None,
            stop: Stop) -> tuple[dict[str, dict], str | None]:
    """Every flight's record (the earlier run's for a finished flight, else a new run's, else
    `died` for one started without an outcome, `not_run` for one never started), and the
    engine's failure if it failed."""
    flights = spec.flights()
    records = {f.name: r for f in flights if (r := previous(out, f)) is not None}
    todo = [f for f in flights if f.name not in records]
    for d in ("flights", "logs", "records"):
        (out / d).mkdir(parents=True, exist_ok=True)
    (out / STOP_MARKER).unlink(missing_ok=True)
    for f in todo:  # an outcome or a console log on disk is this run's
        (out / "records" / f"{f.name}.json").unlink(missing_ok=True)
        (out / "logs" / f"{f.name}.log").unlink(missing_ok=True)
    failed, failure = 0, None
    bar = tqdm(total=len(flights), initial=len(records), unit="flight", desc=f"[campaign] {spec.name}",
               dynamic_ncols=True, mininterval=1.0 if sys.stderr.isatty() else 10.0)
    bar.set_postfix(done=len(records), failed=failed)
    if todo:
        with caller_domain_reserved(), engine(address, workers) as (client, window):
            try:
                for flight, record in run_flights(client, todo, window, root, out, spec.timeout_s, stop):
                    records[flight.name] = record
                    failed += record["status"] != OK
                    bar.set_postfix(done=len(records), failed=failed, refresh=False)
                    bar.update()
                    if record["status"] != OK:
                        bar.write(f"[campaign] {flight.name}: {record['status']} (exit {record['exit_code']}), "
                                  f"log {out / (record.get('console_log') or 'logs')}")
            except EngineLost as e:
                failure = str(e)
                wait_gone([f.name for f in todo if f.name not in records], STOP_GRACE_S)
    bar.close()
    for f in todo:
        if f.name not in records:
            started = (out / "logs" / f"{f.name}.log").is_file()
            records[f.name] = lost_record(out, f, DIED if started else NOT_RUN,
                                          "started, no outcome" if started else "never started")
    (out / STOP_MARKER).unlink(missing_ok=True)
    return records, failure


def rows(spec: Spec, out: Path, records: dict[str, dict]) -> list[dict]:
    """One row per flight, in grid order: the grid values, the outcome, all of summary.json."""
    table = []
    for flight in spec.flights():
        summary = complete_summary(out / "flights" / flight.name) or {}
        table.append({**flight.grid(), **records[flight.name], **summary})
    return table


def main(argv: list[str] | None = None) -> int:
    stop = Stop()
    signal.signal(signal.SIGINT, stop)
    signal.signal(signal.SIGTERM, stop)
    parser = argparse.ArgumentParser(prog="campaign.sh", description="Fly every flight of a campaign spec.")
    parser.add_argument("spec", type=Path, help="the campaign's YAML spec")
    parser.add_argument("--workers", type=int, default=None,
                        help="flights at once (the local cluster's worker processes); default: the CPU count, "
                             "with --address: the cluster's threads")
    parser.add_argument("--address", default=None,
                        help="scheduler address of an existing Dask cluster (tls://... with Dask's TLS configuration)")
    parser.add_argument("--out", type=Path, default=None, help="results folder (default bags/campaigns/<spec name>)")
    parser.add_argument("--root", type=Path, required=True, help=argparse.SUPPRESS)  # campaign.sh: the checkout
    args = parser.parse_args(argv)
    if args.workers is not None and args.workers < 1:
        parser.error("--workers must be at least 1")
    try:
        spec = load_spec(args.spec)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_USAGE
    out = (args.out or args.root / "bags" / "campaigns" / spec.name).resolve()
    out.mkdir(parents=True, exist_ok=True)
    (out / "spec.yaml").write_text(args.spec.read_text())
    print(f"[campaign] {spec.name}: {len(spec.flights())} flights, results in {out}", flush=True)
    try:
        records, failure = fly_all(spec, out, args.root.resolve(), args.address, args.workers, stop)
    except Refused as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except (OSError, TimeoutError) as e:
        print(f"error: the engine failed: {e}", file=sys.stderr)
        return EXIT_ENGINE
    table = rows(spec, out, records)
    written = write_results(out, table)
    failed = sum(r["status"] != OK for r in table)
    print(json.dumps({"flights": len(table), "ok": len(table) - failed, "failed": failed}))
    print(f"[campaign] {', '.join(p.name for p in written)} in {out}")
    left = sum(previous(out, f) is None for f in spec.flights())  # what the same command would fly
    if failure is not None:
        print(f"error: the engine failed: {failure}; {left} flights unfinished, the same command flies "
              "them", file=sys.stderr)
        return EXIT_ENGINE
    if stop.signum is not None:
        print(f"[campaign] {signal.Signals(stop.signum).name}: stopped; {left} flights unfinished, the same "
              "command flies them", file=sys.stderr)
        return EXIT_SIGNAL + stop.signum
    return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
