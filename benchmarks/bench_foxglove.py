"""Does the live Foxglove view slow the lockstep? sim.sh with --foxglove and a client attached
against sim.sh without it, alternating, on the same scene and seed.

    python benchmarks/bench_foxglove.py [--pairs 2] [--scene test_turn] [--resolution 320x240]

The figure is summary.json's wall_time_s / render_time_s (the wall time of the run per second
of POV-Ray time: the renderer is the lockstep's bottleneck, so the ratio is steadier than the
wall time on a shared machine), and beside it the CPU seconds of the whole run (every node,
sim.sh's set-up included: getrusage of the reaped children), which load on the machine does
not inflate. The client subscribes to every advertised channel and reads every message, as the
Foxglove app with the layout open does; its own CPU is not counted. Prints one line per run,
then the medians with and without the view.
"""
from __future__ import annotations

import argparse
import asyncio
import json
import resource
import socket
import statistics
import subprocess
import tempfile
import threading
import time
from pathlib import Path

import websockets

REPO = Path(__file__).resolve().parents[1]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


async def drain(url: str, stop: threading.Event, counts: dict) -> None:
    """Connect (retrying until the server is up), subscribe to everything, read until stopped."""
    while not stop.is_set():
        try:
            async with websockets.connect(url, subprotocols=["foxglove.sdk.v1"], proxy=None, max_size=None) as ws:
                while not stop.is_set():
                    try:
                        frame = await asyncio.wait_for(ws.recv(), 0.5)
                    except TimeoutError:
                        continue
                    if isinstance(frame, str) and json.loads(frame)["op"] == "advertise":
                        channels = json.loads(frame)["channels"]
                        await ws.send(json.dumps({"op": "subscribe", "subscriptions": [
                            {"id": c["id"], "channelId": c["id"]} for c in channels]}))
                        counts["channels"] = counts.get("channels", 0) + len(channels)
                    elif isinstance(frame, bytes):
                        counts["messages"] = counts.get("messages", 0) + 1
                        counts["bytes"] = counts.get("bytes", 0) + len(frame)
        except (OSError, websockets.exceptions.ConnectionClosed):
            await asyncio.sleep(0.2)


def run(args: argparse.Namespace, out: Path, name: str, foxglove: bool) -> dict:
    cmd = [str(REPO / "scripts" / "sim.sh"), "--scene", args.scene, "--resolution", args.resolution,
           "--seed", str(args.seed), "--out", str(out), "--name", name]
    counts: dict = {}
    stop = threading.Event()
    client = None
    if foxglove:
        port = free_port()
        cmd += ["--foxglove", "--param", f"foxglove_node:port:={port}"]
        client = threading.Thread(target=lambda: asyncio.run(drain(f"ws://127.0.0.1:{port}", stop, counts)))
        client.start()
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=900, check=False)
    finally:
        stop.set()
        if client is not None:
            client.join()
    if proc.returncode != 0:
        raise SystemExit(f"{name}: sim.sh exit {proc.returncode}\n{proc.stdout[-2000:]}\n{proc.stderr[-2000:]}")
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu_s = after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime
    summary = json.loads((out / name / "summary.json").read_text())
    return {"name": name, "foxglove": foxglove, "wall_s": summary["wall_time_s"],
            "render_s": summary["render_time_s"], "ratio": summary["wall_time_s"] / summary["render_time_s"],
            "cpu_s": cpu_s, "frames": summary["vision_frames"], **counts}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=2)
    parser.add_argument("--scene", default="test_turn")
    parser.add_argument("--resolution", default="320x240")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    out = Path(tempfile.mkdtemp(prefix="bench-foxglove-"))
    rows = []
    for k in range(args.pairs):
        for foxglove in (False, True) if k % 2 == 0 else (True, False):
            row = run(args, out, f"{k}-{'fox' if foxglove else 'plain'}", foxglove)
            rows.append(row)
            print(json.dumps({**row, "at": time.strftime("%H:%M:%S")}), flush=True)
    for foxglove in (False, True):
        ratios = [r["ratio"] for r in rows if r["foxglove"] is foxglove]
        cpu = [r["cpu_s"] for r in rows if r["foxglove"] is foxglove]
        print(f"{'with the view and a client' if foxglove else 'without the view':28s} "
              f"wall/render median {statistics.median(ratios):.3f} ({', '.join(f'{v:.3f}' for v in ratios)}); "
              f"CPU s median {statistics.median(cpu):.2f} ({', '.join(f'{v:.2f}' for v in cpu)})")
    print(f"run folders in {out}")


if __name__ == "__main__":
    main()
