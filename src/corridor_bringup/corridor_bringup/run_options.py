"""The run supervisor's command line, checked before anything starts (no ROS).

Every user error (a bad option value, a bad scene file, a bad --param) becomes one
line and exit code 2 (``UsageError``), so no node starts on input it cannot fly and
no traceback reaches the console.
"""
from __future__ import annotations

import argparse
import math
from dataclasses import dataclass
from pathlib import Path

from corridor_bringup import node_params
from corridor_world.scene import Scene, load_scene
from fisheye_camera.lenses import IDEAL, load_lens, profile_names
from fisheye_camera.share import run_defaults
from fisheye_render.sensor import CLEAN, load_sensor

NODES = (("recorder_node", "corridor_bringup"), ("planner_node", "setpoint_planner"),
         ("vp_attitude_node", "vp_attitude"), ("render_node", "fisheye_render"), ("dynamics_node", "quad_dynamics"))
"""(executable, package) in start order: the recorder first; the simulator (the clock and
the lockstep) last."""
FOXGLOVE = ("foxglove_node", "corridor_bringup")
"""The live view (``--foxglove``): started right after the recorder, well before t_0."""

PHYSICS_STEP_NS = 1_000_000
"""The vision period must be a whole number of physics steps (quad_dynamics, 1 ms)."""

MIN_SIZE, MAX_SIZE = 32, 4096


class UsageError(ValueError):
    """A user error: one line, exit code 2, nothing started."""


@dataclass(frozen=True)
class RunOptions:
    """A checked run: what sim.sh hands to every node."""

    scene_name: str
    scene: Scene
    seed: int
    duration_s: float
    vision_period_s: float
    width: int
    height: int
    out: Path
    name: str
    params: dict[str, dict[str, str]]
    startup_timeout_s: float
    run_node: str
    foxglove: bool = False
    lens: str = IDEAL
    sensor: str = CLEAN
    flight_tmpdir: Path | None = None
    """A campaign flight's own temporary folder: the run ends when its parent (the engine's
    worker) is gone, and removes this folder at its end."""

    def nodes(self) -> tuple[tuple[str, str], ...]:
        """NODES, and with --foxglove the live view after the recorder."""
        return NODES[:1] + (FOXGLOVE,) + NODES[1:] if self.foxglove else NODES


def parse_resolution(text: str) -> tuple[int, int]:
    """'WxH' -> (W, H); the image circle fits the height, so W >= H."""
    parts = text.lower().split("x")
    if len(parts) != 2 or not all(p.isdigit() for p in parts):
        raise UsageError(f"--resolution {text!r}: expected WxH in pixels, e.g. 640x480")
    width, height = int(parts[0]), int(parts[1])
    if not (MIN_SIZE <= height <= width <= MAX_SIZE):
        raise UsageError(f"--resolution {text!r}: need {MIN_SIZE} <= height <= width <= {MAX_SIZE} "
                         "(the image circle is inscribed in the height)")
    return width, height


def parse_params(items: list[str]) -> dict[str, dict[str, str]]:
    """NODE:NAME:=VALUE overrides, by node."""
    names = [n for n, _ in (*NODES, FOXGLOVE)]
    out: dict[str, dict[str, str]] = {}
    for item in items:
        exe, _, rest = item.partition(":")
        name, sep, value = rest.partition(":=")
        if not sep or not name or exe not in names:
            raise UsageError(f"--param {item!r}: expected NODE:NAME:=VALUE, NODE one of {', '.join(names)}")
        out.setdefault(exe, {})[name] = value
    return out


def check_params(params: dict[str, dict[str, str]], vision_period_s: float) -> dict[str, dict[str, str]]:
    """Every node's overrides checked against its declared parameters (node_params), as ROS will
    read them; the nodes without overrides are checked too (their periods against the vision period)."""
    try:
        checked = {exe: node_params.check(exe, pkg, params.get(exe, {}), vision_period_s)
                   for exe, pkg in (*NODES, FOXGLOVE)}
    except ValueError as exc:
        raise UsageError(str(exc)) from None

    def value(exe: str, package: str, name: str) -> str:
        return str(checked[exe].get(name, node_params.declared(exe, package)[name]))

    if (value("planner_node", "setpoint_planner", "corridor_source") == "navigation"
            and value("dynamics_node", "quad_dynamics", "navigation") != "fused"):
        raise UsageError("planner_node:corridor_source:=navigation needs dynamics_node:navigation:=fused "
                         "(only the fused navigation publishes /navigation/corridor)")
    return {exe: values for exe, values in checked.items() if values}


def _positive(value: float, option: str) -> float:
    if not (math.isfinite(value) and value > 0.0):
        raise UsageError(f"{option} {value}: must be a positive number of seconds")
    return value


def camera_size(lens: str, sensor: str, resolution: str | None) -> tuple[int, int]:
    """The image size of the run's camera: --resolution for the ideal lens, a real lens's own
    (--resolution must then be left out or agree). UsageError for an unusable lens or sensor."""
    try:
        load_sensor(sensor)
    except ValueError as exc:
        raise UsageError(f"--sensor: {' '.join(str(exc).split())}") from None
    try:
        model = None if lens == IDEAL else load_lens(lens).model
    except ValueError as exc:
        raise UsageError(f"--lens: {' '.join(str(exc).split())}") from None
    if model is None:
        return parse_resolution(resolution if resolution is not None else f"{run_defaults()['width']}x"
                                f"{run_defaults()['height']}")
    if resolution is not None and parse_resolution(resolution) != (model.width, model.height):
        raise UsageError(f"--resolution {resolution}: the lens {lens} images {model.width}x{model.height}")
    return model.width, model.height


def check(args: argparse.Namespace) -> RunOptions:
    """The parsed command line as RunOptions, or UsageError naming the first bad value."""
    width, height = camera_size(args.lens, args.sensor, args.resolution)
    if not 0 <= args.seed < 2**32:
        raise UsageError(f"--seed {args.seed}: must be in 0 .. 2^32 - 1")
    duration = _positive(args.duration, "--duration")
    period = _positive(args.vision_period, "--vision-period")
    if round(period * 1e9) % PHYSICS_STEP_NS:
        raise UsageError(f"--vision-period {period}: must be a whole number of 1 ms physics steps")
    if period > duration:
        raise UsageError(f"--vision-period {period} is longer than --duration {duration}: no vision instant")
    _positive(args.startup_timeout, "--startup-timeout")
    try:
        scene = load_scene(args.scene)
    except ValueError as exc:
        raise UsageError(f"--scene {args.scene}: {' '.join(str(exc).split())}") from exc
    name = args.name or ""
    if "/" in name:
        raise UsageError(f"--name {name!r}: a folder name, without '/'")
    return RunOptions(scene_name=args.scene, scene=scene, seed=args.seed, duration_s=duration,
                      vision_period_s=period, width=width, height=height, out=Path(args.out), name=name,
                      params=check_params(parse_params(args.param), period), startup_timeout_s=args.startup_timeout,
                      run_node=args.run_node, foxglove=args.foxglove, lens=args.lens, sensor=args.sensor,
                      flight_tmpdir=Path(args.flight_tmpdir) if args.flight_tmpdir else None)


class _Parser(argparse.ArgumentParser):
    """argparse whose errors are UsageError (one line), not usage text and SystemExit."""

    def error(self, message: str) -> None:
        raise UsageError(message)


def parser() -> argparse.ArgumentParser:
    run = run_defaults()
    p = _Parser(prog="sim.sh", description="Fly the corridor mission and record it.",
                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("--scene", default=run["scene"], help="scene name or path (corridor_world scene file)")
    p.add_argument("--seed", type=int, default=0, help="seed of the simulator's sensor noise")
    p.add_argument("--duration", type=float, default=150.0, help="sim seconds at most, as the seed")
    p.add_argument("--vision-period", type=float, default=run["vision_period_s"],
                   help="sim seconds between vision instants")
    p.add_argument("--resolution", default=None,
                   help=f"fisheye image WxH, W >= H, of the ideal lens (default {run['width']}x{run['height']})")
    p.add_argument("--lens", default=run["lens"],
                   help=f"ideal, a lens profile ({', '.join(profile_names())}) or a calibration .yaml")
    p.add_argument("--sensor", default=run["sensor"], help="clean, realistic, or a .yaml of the sensor's values")
    p.add_argument("--out", default="bags", help="folder of the run folders")
    p.add_argument("--name", default="", help="run folder name; empty: <date>-<time>_<scene>_seed<N>")
    p.add_argument("--param", action="append", default=[], metavar="NODE:NAME:=VALUE",
                   help="override one node parameter, e.g. planner_node:step_m:=0.5 (repeatable)")
    p.add_argument("--foxglove", action="store_true", help="serve the run live to the Foxglove app (foxglove_node)")
    p.add_argument("--startup-timeout", type=float, default=60.0, help="wall seconds for the nodes to come up")
    p.add_argument("--run-node", required=True, help=argparse.SUPPRESS)  # sim.sh passes scripts/run_node.sh
    p.add_argument("--flight-tmpdir", default=None, help=argparse.SUPPRESS)  # campaign_flight: RunOptions.flight_tmpdir
    return p


def parse(argv: list[str] | None) -> RunOptions:
    """sim.sh's arguments, checked; UsageError on the first bad one."""
    return check(parser().parse_args(argv))
