"""The seed's control experiment (§5.1, Table 5.1, Figure 5.1): step responses of both gain sets.

From hover at (1, 0, 1.5) m, yaw 0, without noise: a 1 m step in x, y and z separately and a
1 rad step in yaw. For each: overshoot %, 10-90 % rise time, 2 % settling time, peak rotor speed.

    step_response [--json PATH] [--plot PATH.png] [--duration S] [--vehicle FILE]
"""
from __future__ import annotations

import argparse
import json
import sys

import numpy as np

from .params import DEFAULT_VEHICLE_FILE, GainSet, VehicleParams, load_gains, load_vehicle, node_defaults
from .sim import QuadrotorSim
from .state import YAW, X, Y, Z

AXES = ("x", "y", "z", "yaw")
GAIN_SETS = ("original", "improved")
START = (1.0, 0.0, 1.5, 0.0)
_STATE_INDEX = {"x": X, "y": Y, "z": Z, "yaw": YAW}
# Seed Table 5.1: overshoot % and response time s, original -> improved.
SEED_TABLE = {
    "original": {"x": (0.0, 4.85), "y": (6.71, 3.6), "z": (18.36, 5.55), "yaw": (37.45, 14.5)},
    "improved": {"x": (0.01, 2.9), "y": (0.07, 2.1), "z": (0.01, 3.45), "yaw": (0.81, 4.7)},
}
SAMPLE_STEPS = 10  # record every 10 ms


def simulate_step(vehicle: VehicleParams, gains: GainSet, axis: str, duration_s: float = 30.0):
    """Unit step on ``axis`` from hover; returns (t (s), response minus start, peak |omega|)."""
    sim = QuadrotorSim(vehicle, gains, start=START, dt_s=node_defaults()["physics_dt_s"])  # no noise
    target = list(START)
    target[_STATE_INDEX[axis]] += 1.0
    sim.set_setpoint(*target)
    n = int(round(duration_s / (sim.dt * SAMPLE_STEPS)))
    t = np.empty(n + 1)
    y = np.empty(n + 1)
    i = _STATE_INDEX[axis]
    t[0], y[0] = 0.0, 0.0
    for j in range(1, n + 1):
        sim.step(SAMPLE_STEPS)
        t[j] = sim.t_ns * 1e-9
        y[j] = sim.state[i] - START[i]
    return t, y, sim.peak_omega


def step_metrics(t: np.ndarray, y: np.ndarray, final: float = 1.0) -> dict:
    """Overshoot % of the step size, 10-90 % rise time, 2 % settling time (s)."""
    overshoot = max(0.0, (float(y.max()) - final) / final * 100.0)
    i10 = int(np.argmax(y >= 0.1 * final))
    i90 = int(np.argmax(y >= 0.9 * final))
    rise = float(t[i90] - t[i10]) if y[i90] >= 0.9 * final else float("nan")
    outside = np.nonzero(np.abs(y - final) > 0.02 * abs(final))[0]
    settle = float(t[outside[-1] + 1]) if len(outside) and outside[-1] + 1 < len(t) else (
        float("nan") if len(outside) else 0.0)
    return {"overshoot_pct": overshoot, "rise_time_s": rise, "settling_time_s": settle}


def run_experiment(vehicle_file: str = DEFAULT_VEHICLE_FILE, duration_s: float = 30.0):
    """Both gain sets, all axes: ({set: {axis: metrics}}, {set: {axis: (t, y)}})."""
    vehicle = load_vehicle(vehicle_file)
    results: dict = {}
    traces: dict = {}
    for name in GAIN_SETS:
        gains = load_gains(name, vehicle_file)
        results[name], traces[name] = {}, {}
        for axis in AXES:
            t, y, peak = simulate_step(vehicle, gains, axis, duration_s)
            results[name][axis] = dict(step_metrics(t, y), peak_rotor_speed=peak)
            traces[name][axis] = (t, y)
    return results, traces


def markdown_table(results: dict) -> str:
    """Our figures beside the seed's Table 5.1."""
    lines = [
        "| axis | gains | overshoot % (seed) | rise 10-90 % s (seed response time) | settling 2 % s "
        "| peak rotor speed rad/s |",
        "|---|---|---|---|---|---|",
    ]
    for axis in AXES:
        for name in GAIN_SETS:
            m = results[name][axis]
            so, tr = SEED_TABLE[name][axis]
            lines.append(
                f"| {axis} | {name} | {m['overshoot_pct']:.2f} ({so:g}) | {m['rise_time_s']:.2f} ({tr:g}) "
                f"| {m['settling_time_s']:.2f} | {m['peak_rotor_speed']:.1f} |"
            )
    return "\n".join(lines)


def plot(traces: dict, path: str) -> None:
    """Figure 5.1: original (red) vs improved (blue) response per axis."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    for ax, axis in zip(axes.flat, AXES):
        for name, colour in (("original", "tab:red"), ("improved", "tab:blue")):
            t, y = traces[name][axis]
            ax.plot(t, y, colour, label=name)
        ax.axhline(1.0, color="k", lw=0.5, ls="--")
        ax.set_title(f"{axis} step ({'rad' if axis == 'yaw' else 'm'})")
        ax.set_xlabel("t [s]")
        ax.grid(True)
        ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", metavar="PATH", help="write the metrics as JSON")
    ap.add_argument("--plot", metavar="PATH.png", help="draw original vs improved responses")
    ap.add_argument("--duration", type=float, default=30.0, help="simulated seconds per step (30)")
    ap.add_argument("--vehicle", default=DEFAULT_VEHICLE_FILE, help="vehicle/gains YAML (package config)")
    args = ap.parse_args(argv)
    results, traces = run_experiment(args.vehicle, args.duration)
    print(markdown_table(results))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)
    if args.plot:
        plot(traces, args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
