#!/usr/bin/env python3
"""Physics+navigation+control steps per second of quad_dynamics at the default step, on one core.

One step = sensor sample and navigation filter update (or the white noise of 'ideal'),
cascaded PD control, mixer, one RK4 step of the rigid body (the work dynamics_node does per
physics_dt), with the node's default configuration (noise profile: --profile, default the
node's; --navigation fused: the flight computer's ESKF, flight_computer.py, at the node's
odometry period). Best of --repeats runs of --steps steps each, in wall time and in this
process's CPU time (less sensitive to a shared machine's load). Last line:
``steps_per_second N`` (wall).

    python benchmarks/bench_dynamics.py [--steps 20000] [--repeats 3] [--profile mems] [--navigation inertial|fused]
"""
from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src" / "quad_dynamics"))
sys.path.insert(0, str(ROOT / "src" / "fisheye_camera"))

from fisheye_camera.mount import T_BASE_CAM  # noqa: E402
from quad_dynamics.flight_computer import FusionOptions  # noqa: E402
from quad_dynamics.params import (  # noqa: E402
    load_filter,
    load_fusion,
    load_gains,
    load_profile,
    load_vehicle,
    node_defaults,
)
from quad_dynamics.sim import QuadrotorSim  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--repeats", type=int, default=3)
    p = node_defaults()
    ap.add_argument("--profile", default=p["noise_profile"], help="noise profile (default: the node's)")
    ap.add_argument("--navigation", default=p["navigation"], choices=("inertial", "fused"))
    args = ap.parse_args()
    fusion = None
    if args.navigation == "fused":
        period_steps = round(1.0 / p["odom_rate_hz"] / p["physics_dt_s"])
        fusion = FusionOptions(load_fusion(p["vehicle_file"]), period_steps, 0, tuple(float(v) for v in T_BASE_CAM))
    vehicle = load_vehicle(p["vehicle_file"])
    gains = load_gains(p["gains"], p["vehicle_file"])
    profile, filter_gains = load_profile(args.profile, p["vehicle_file"]), load_filter(p["vehicle_file"])
    best = best_cpu = float("inf")
    for i in range(args.repeats):
        sim = QuadrotorSim(vehicle, gains, start=tuple(p["start_pose"]), dt_s=p["physics_dt_s"], profile=profile,
                           filter_gains=filter_gains, fusion=fusion, seed=i)
        sim.set_setpoint(5.0, 0.5, 1.8, 0.3)  # manoeuvring, not just hovering
        t0, c0 = time.perf_counter(), time.process_time()
        sim.step(args.steps)
        elapsed, cpu = time.perf_counter() - t0, time.process_time() - c0
        best, best_cpu = min(best, elapsed), min(best_cpu, cpu)
        print(f"run {i}: {args.steps / elapsed:.0f} steps/s wall, {args.steps / cpu:.0f} per CPU second")
    print(f"dt {p['physics_dt_s']} s, gains {p['gains']}, noise profile {args.profile}, navigation {args.navigation}, "
          f"flapping {vehicle.flapping}, "
          f"real-time factor at 1 kHz: {args.steps / best * p['physics_dt_s']:.1f}x")
    print(f"cpu_steps_per_second {args.steps / best_cpu:.0f}")
    print(f"steps_per_second {args.steps / best:.0f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
