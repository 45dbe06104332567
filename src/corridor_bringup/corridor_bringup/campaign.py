"""The campaign command behind scripts/campaign.sh: every flight of a spec's grid as its own
sim.sh run, in parallel on a Dask distributed cluster (a local one by default), with a
progress bar; then campaign.csv, campaign.json, report.md and the plots.

    campaign.sh SPEC.yaml [--workers N] [--address ADDR] [--out DIR]
"""
from __future__ import annotations

import argparse
import json
import logging
import os
import sys
import uuid
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from itertools import islice
from pathlib import Path

import dask
import yaml
from distributed import Client, LocalCluster, as_completed
from tqdm import tqdm

from corridor_bringup import domain_pool
from corridor_bringup.campaign_flight import DIED, OK, complete_summary, fly, previous
from corridor_bringup.campaign_report import write_results
from corridor_bringup.campaign_spec import Flight, Spec, load_spec

EXIT_OK, EXIT_ENGINE, EXIT_USAGE = 0, 1, 2


@contextmanager
def engine(address: str | None, workers: int | None) -> Iterator[tuple[Client, int]]:
    """(client, flights at once): the cluster at `address` (`workers`, else all its threads,
    at once), or a local one of `workers` (else the CPU count) single-threaded worker
    processes started here, whose scheduler fails a flight at once when its worker is lost
    (no retry: the flight's processes may still be running)."""
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
        if address:
            with Client(address) as client:
                yield client, workers or max(1, sum(client.nthreads().values()))
        else:
            workers = workers or os.cpu_count() or 1
            with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                              silence_logs=logging.WARNING) as cluster, Client(cluster) as client:
                yield client, workers


def run_flights(client: Client, flights: list[Flight], window: int, root: Path, out: Path,
                timeout_s: float) -> Iterator[tuple[Flight, dict]]:
    """(flight, record) as flights end, at most `window` of them in flight at once."""
    todo = iter(flights)
    by_key: dict[str, Flight] = {}

    def submit(flight: Flight):
        # a key of its own: another campaign on a shared scheduler may fly a flight of this name
        future = client.submit(fly, flight, str(root), str(out), timeout_s,
                               key=f"flight-{flight.name}-{uuid.uuid4().hex}")
        by_key[future.key] = flight
        return future

    pending = as_completed([submit(f) for f in islice(todo, window)])
    for future in pending:
        flight = by_key.pop(future.key)
        try:
            record = future.result()
        except Exception as e:  # the worker died or the engine failed: the flight has no outcome
            record = {"flight": flight.name, "status": DIED, "exit_code": None, "error": f"{type(e).__name__}: {e}"}
        future.release()
        yield flight, record
        nxt = next(todo, None)
        if nxt is not None:
            pending.add(submit(nxt))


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


def fly_all(spec: Spec, out: Path, root: Path, address: str | None, workers: int | None) -> dict[str, dict]:
    """Every flight's record: the earlier run's for a finished flight, else a new run's."""
    flights = spec.flights()
    records = {f.name: r for f in flights if (r := previous(out, f)) is not None}
    todo = [f for f in flights if f.name not in records]
    failed = 0
    bar = tqdm(total=len(flights), initial=len(records), unit="flight", desc=f"[campaign] {spec.name}",
               dynamic_ncols=True, mininterval=1.0 if sys.stderr.isatty() else 10.0)
    bar.set_postfix(done=len(records), failed=failed)
    if todo:
        with caller_domain_reserved(), engine(address, workers) as (client, window):
            for flight, record in run_flights(client, todo, window, root, out, spec.timeout_s):
                records[flight.name] = record
                failed += record["status"] != OK
                bar.set_postfix(done=len(records), failed=failed, refresh=False)
                bar.update()
                if record["status"] != OK:
                    bar.write(f"[campaign] {flight.name}: {record['status']} (exit {record['exit_code']}), "
                              f"log {out / record.get('console_log', '')}")
    bar.close()
    return records


def rows(spec: Spec, out: Path, records: dict[str, dict]) -> list[dict]:
    """One row per flight, in grid order: the grid values, the outcome, all of summary.json."""
    table = []
    for flight in spec.flights():
        summary = complete_summary(out / "flights" / flight.name) or {}
        table.append({**flight.grid(), **records[flight.name], **summary})
    return table


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="campaign.sh", description="Fly every flight of a campaign spec.")
    parser.add_argument("spec", type=Path, help="the campaign's YAML spec")
    parser.add_argument("--workers", type=int, default=None,
                        help="flights at once (the local cluster's worker processes); default: the CPU count, "
                             "with --address: the cluster's threads")
    parser.add_argument("--address", default=None, help="scheduler address of an existing Dask cluster")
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
    (out / "spec.yaml").write_text(yaml.safe_dump(yaml.safe_load(args.spec.read_text()), sort_keys=False))
    print(f"[campaign] {spec.name}: {len(spec.flights())} flights, results in {out}", flush=True)
    try:
        records = fly_all(spec, out, args.root.resolve(), args.address, args.workers)
    except OSError as e:
        print(f"error: the engine failed: {e}", file=sys.stderr)
        return EXIT_ENGINE
    table = rows(spec, out, records)
    written = write_results(out, table)
    failed = sum(r["status"] != OK for r in table)
    print(json.dumps({"flights": len(table), "ok": len(table) - failed, "failed": failed}))
    print(f"[campaign] {', '.join(p.name for p in written)} in {out}")
    return EXIT_OK


if __name__ == "__main__":
    sys.exit(main())
