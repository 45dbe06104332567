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
import signal
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from pathlib import Path

from tqdm import tqdm

from corridor_bringup import domain_pool
from corridor_bringup.campaign_engine import (
    POLL_S,
    STOP_GRACE_S,
    EngineLost,
    Refused,
    Stop,
    engine,
    lost_record,
    run_flights,
)
from corridor_bringup.campaign_flight import DIED, NOT_RUN, OK, STOP_MARKER, complete_summary, previous, processes_of
from corridor_bringup.campaign_report import write_results
from corridor_bringup.campaign_spec import Spec, load_spec

EXIT_OK, EXIT_ENGINE, EXIT_USAGE, EXIT_SIGNAL = 0, 1, 2, 128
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
