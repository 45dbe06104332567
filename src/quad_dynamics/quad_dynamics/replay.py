"""navigation_replay: the fused navigation's filter on a recorded flight, as dynamics_node ran it.

    navigation_replay BAG [--set NAME=V1,V2,...]... [--drop-vision START:END] [--json PATH]

Without ``--set`` it replays the flight with its own settings (the vehicle file's
``fused_filter``, the noise profile and ``vision_latency_s`` of the bag's simulator status) and
checks the replayed /odom against the recorded one, bit for bit: exit 0 if every message is
the same, 1 if not. With ``--set`` it sweeps a grid of settings (fields of ``fused_filter``, or
the profile's sensor densities as the filter assumes them) and scores each against the bag's
ground truth (navigation_errors.py), one line per setting. ``--drop-vision START:END`` (sim
seconds) replays a vision outage: no vision measurement stamped in [START, END) is fused, and
the report says how the covariance grew, whether the first frame after the gap was accepted,
and the errors 5 s after it (at that vision instant, and their RMS over the 5 s from there)
against their RMS over the 5 s before it and over the same 5 s in the flight itself. The
vision's measurements are the recorded ones: a replay does not close the loop.
"""
from __future__ import annotations

import argparse
import dataclasses
import itertools
import json
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fisheye_camera import contract
from fisheye_camera.mount import T_BASE_CAM

from .bag_streams import NavigationLog, OdomRecord, read_navigation
from .fusion import NavigationFilter, start_filter
from .model import body_velocity, quaternion
from .navigation_errors import navigation_errors
from .params import FusionSettings, InertialSensors, load_fusion, load_profile, load_vehicle, node_defaults
from .state import EULER, POSITION

T_CAM = tuple(float(v) for v in T_BASE_CAM)


def record(nav: NavigationFilter) -> OdomRecord:
    """What dynamics_node publishes on /odom for the filter's present state."""
    state, pose, twist = nav.odometry()
    x, y, z, w = quaternion(*state[EULER])
    v = body_velocity(state)
    return OdomRecord(tuple(state[POSITION]), (x, y, z, w), (float(v[0]), float(v[1]), float(v[2]), *state[9:12]),
                      pose, twist)


@dataclass
class Replay:
    """A replay's /odom by stamp, its map at every vision instant, and its filter at the end."""

    odom: dict[int, OdomRecord]
    maps: list[tuple[int, dict[str, float]]]
    nav: NavigationFilter


def replay(log: NavigationLog, settings: FusionSettings, spec: InertialSensors, latency_ns: int,
           g: float) -> Replay:
    """Run the filter over the log's periods, the vision queued after the period of its stamp,
    as online (module docstring)."""
    px, py, pz, qw, qx, qy, qz = (float(v) for v in log.simulator["filter_start"].split())
    period_ns = log.samples[1].t_ns - log.samples[0].t_ns
    t0 = log.samples[0].t_ns - period_ns
    nav = NavigationFilter(start_filter(settings, spec, (px, py, pz), (qw, qx, qy, qz), g), spec, settings,
                           period_ns, latency_ns, T_CAM, t0)
    vision = iter(log.vision)
    pending = next(vision, None)
    out, maps = {t0: record(nav)}, []
    for sample in [None, *log.samples]:
        if sample is not None:
            nav.period(sample)
            out[sample.t_ns] = record(nav)
        if pending is not None and pending.t_ns <= nav.t_ns:
            maps.append((nav.t_ns, nav.landmarks()))
        while pending is not None and pending.t_ns <= nav.t_ns:
            nav.vision(pending)
            pending = next(vision, None)
    return Replay(out, maps, nav)


def outage(log: NavigationLog, odom: dict[int, OdomRecord], nav: NavigationFilter, start_s: float,
           end_s: float) -> dict:
    """How a replay with no vision in [start_s, end_s) fared (module docstring)."""
    e = navigation_errors(log, odom)
    v = e.at_vision

    def sigma(t_s: float) -> tuple[float, float]:
        i = int(np.searchsorted(e.t, t_s - 1e-6))
        r = odom[round(e.t[i] * 1e9)]
        return float(np.sqrt(r.pose_cov[5, 5])), float(np.sqrt(r.pose_cov[1, 1]))

    before = v & (e.t >= start_s - 5.0) & (e.t < start_s)
    later = v & (e.t >= end_s + 5.0) & (e.t < end_s + 10.0)  # like for like with `before`: an RMS over 5 s
    after_t = e.t[v & (e.t >= end_s + 5.0)]
    after = (e.t == after_t[0]) if len(after_t) else np.zeros_like(v)
    first = min((t for t, _, _ in nav.vision_log if t >= end_s * 1e9), default=None)
    flown = navigation_errors(log)
    flown_later = flown.at_vision & (flown.t >= end_s + 5.0) & (flown.t < end_s + 10.0)
    return {"sigma_yaw_deg_start_end": [float(np.degrees(sigma(start_s)[0])), float(np.degrees(sigma(end_s)[0]))],
            "sigma_y_m_start_end": [sigma(start_s)[1], sigma(end_s)[1]],
            "first_after_s": None if first is None else first * 1e-9,
            "first_after_accepted": [k for t, k, ok in nav.vision_log if t == first and ok],
            "yaw_rms_before_deg": rms(e.yaw_deg, before),
            "yaw_5s_after_deg": float(np.abs(e.yaw_deg[after]).max()) if after.any() else None,
            "lateral_rms_before_m": rms(e.lateral_m, before),
            "lateral_5s_after_m": float(np.abs(e.lateral_m[after]).max()) if after.any() else None,
            "yaw_rms_5_10s_after_deg": rms(e.yaw_deg, later),
            "lateral_rms_5_10s_after_m": rms(e.lateral_m, later),
            # the same 5 s in the flight itself (its /odom, no outage): what the filter holds there anyway
            "yaw_rms_5_10s_without_deg": rms(flown.yaw_deg, flown_later),
            "lateral_rms_5_10s_without_m": rms(flown.lateral_m, flown_later)}


def rms(values: np.ndarray, mask: np.ndarray) -> float | None:
    """The RMS of the masked values; None if the mask is empty."""
    return float(np.sqrt(np.mean(values[mask] ** 2))) if mask.any() else None


def flight_settings(log: NavigationLog) -> tuple[FusionSettings, InertialSensors, int]:
    """The settings the flight ran with (vehicle file default, the status's profile and latency)."""
    sim = log.simulator
    if "filter_start" not in sim:
        raise ValueError(f"the flight flew on '{sim.get('navigation', 'inertial')}' navigation: no fused filter "
                         "to replay")
    vehicle_file = node_defaults()["vehicle_file"]
    spec = load_profile(sim.get("noise_profile", node_defaults()["noise_profile"]), vehicle_file)
    if not isinstance(spec, InertialSensors):
        raise ValueError(f"profile {sim.get('noise_profile')!r} has no sensors to fuse")
    latency = contract.period_ns(float(sim.get("vision_latency_s", "0.0")))
    return load_fusion(vehicle_file), spec, latency


def grid(sets: list[str], settings: FusionSettings, spec: InertialSensors):
    """Every combination of the --set values, as (label, settings, spec)."""
    axes = []
    for item in sets:
        name, _, values = item.partition("=")
        target = "settings" if name in {f.name for f in dataclasses.fields(FusionSettings)} else "spec"
        if target == "spec" and name not in {f.name for f in dataclasses.fields(InertialSensors)}:
            raise ValueError(f"--set {name}: not a fused_filter setting nor a sensor density")
        axes.append([(target, name, float(v)) for v in values.split(",")])
    for combo in itertools.product(*axes):
        s, p = settings, spec
        for target, name, value in combo:
            if target == "settings":
                s = dataclasses.replace(s, **{name: value})
            else:
                p = dataclasses.replace(p, **{name: value})
        yield " ".join(f"{n}={v:g}" for _, n, v in combo), s, p


def check(bag: Path, log: NavigationLog, flight: tuple, g: float) -> dict:
    """Replay with the flight's own settings; how many /odom messages differ from the bag's."""
    odom = replay(log, *flight, g).odom
    common = sorted(set(odom) & set(log.odom))
    differ = [t for t in common if not odom[t].same(log.odom[t])]
    print(f"{bag}: {len(common)} /odom messages replayed, {len(differ)} differ"
          + (f" (first at {differ[0] * 1e-9:.3f} s)" if differ else ": bit for bit the same"))
    return {"setting": "flight", "replayed": len(common), "differ": len(differ),
            **navigation_errors(log, odom).summary()}


def sweep(log: NavigationLog, sets: list[str], flight: tuple, g: float) -> list[dict]:
    """One replay per setting of the grid, scored against the ground truth."""
    settings, spec, latency = flight
    results = []
    for label, s, p in grid(sets, settings, spec):
        r = {"setting": label, **navigation_errors(log, replay(log, s, p, latency, g).odom).summary()}
        results.append(r)
        print(f"{label}: yaw max {r['odom_yaw_error_max_deg']:.3f} deg, lateral p95 "
              f"{r['odom_lateral_error_p95_m']:.4f} m, NEES yaw {r['nees_yaw_mean']:.2f} "
              f"({r['nees_yaw_inside']:.0%} inside), lateral {r['nees_lateral_mean']:.2f} "
              f"({r['nees_lateral_inside']:.0%} inside)", flush=True)
    return results


def drop_vision(log: NavigationLog, window: str, flight: tuple, g: float) -> dict:
    """Replay with no vision in the window START:END (s); the outage's report."""
    start_s, end_s = (float(v) for v in window.split(":"))
    kept = [m for m in log.vision if not start_s * 1e9 <= m.t_ns < end_s * 1e9]
    r = replay(dataclasses.replace(log, vision=kept), *flight, g)
    result = {"setting": f"vision dropped {start_s:g}-{end_s:g} s", **outage(log, r.odom, r.nav, start_s, end_s)}
    print(json.dumps(result, indent=1))
    return result


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="navigation_replay", description=__doc__.splitlines()[0])
    ap.add_argument("bag", type=Path)
    ap.add_argument("--set", action="append", default=[], metavar="NAME=V1,V2,...")
    ap.add_argument("--drop-vision", metavar="START:END", help="no vision fused in [START, END) s")
    ap.add_argument("--json", type=Path)
    args = ap.parse_args(argv)
    try:
        log = read_navigation(args.bag)
        flight = flight_settings(log)
        g = load_vehicle(node_defaults()["vehicle_file"]).g
        if args.drop_vision:
            results = [drop_vision(log, args.drop_vision, flight, g)]
        elif args.set:
            results = sweep(log, args.set, flight, g)
        else:
            results = [check(args.bag, log, flight, g)]
    except (OSError, ValueError, KeyError) as e:
        print(f"navigation_replay: error: {e}", file=sys.stderr)
        return 2
    if args.json:
        args.json.write_text(json.dumps(results, indent=1))
    return 1 if results[0].get("differ") else 0


if __name__ == "__main__":
    sys.exit(main())
