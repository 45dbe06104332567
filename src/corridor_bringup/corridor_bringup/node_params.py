"""Every ``--param NODE:NAME:=VALUE`` checked before any node starts (no rclpy).

A node declares the parameters of its package's config/<node>.yaml (every file there with a
``<node>: ros__parameters:`` section; nested keys as ``a.b``) with their types, and rclpy
refuses an override of another type once the node runs. So a name must be declared there, a
value must parse (as ROS parses it, YAML) to the default's type, and it must lie in the range
the node's own core checks (an enumeration, a period that divides the vision period, a
positive timeout). The run settings of fisheye_camera's config/run.yaml are sim.sh options,
never a --param.
"""
from __future__ import annotations

import difflib
import math
from collections.abc import Callable
from functools import cache
from pathlib import Path

import yaml

from fisheye_camera.share import run_defaults, share_dir

OPTION_OF_RUN_SETTING = {"scene": "--scene", "width": "--resolution", "height": "--resolution",
                         "vision_period_s": "--vision-period", "lens": "--lens", "sensor": "--sensor"}
"""Each run setting (run.yaml) and the sim.sh option that sets it."""
SET_BY_SIM = {"use_sim_time"}
"""rclpy's own parameter, which sim.sh sets for every node."""
POSITIVE_SUFFIXES = ("_hz", "_timeout_s", "dt_s", "period_s")
"""Rates, timeouts and periods: > 0 (a zero or negative one has no meaning)."""


def _flatten(values: dict, prefix: str = "") -> dict[str, object]:
    out: dict[str, object] = {}
    for key, value in values.items():
        if isinstance(value, dict):
            out.update(_flatten(value, f"{prefix}{key}."))
        else:
            out[f"{prefix}{key}"] = value
    return out


@cache
def declared(exe: str, package: str) -> dict[str, object]:
    """The parameters node `exe` declares, with their defaults (its package's config/*.yaml)."""
    out: dict[str, object] = {}
    for path in sorted(Path(share_dir(package), "config").glob("*.yaml")):
        data = yaml.safe_load(path.read_text())
        section = data.get(exe) if isinstance(data, dict) else None
        if isinstance(section, dict) and isinstance(section.get("ros__parameters"), dict):
            out.update(_flatten(section["ros__parameters"]))
    return out


def _kind(value: object) -> str:
    """The type of a declared value, in words ('a float', 'a list of integers')."""
    names = {bool: "boolean", int: "integer", float: "float", str: "string"}
    if isinstance(value, list) and value:
        return f"a list of {names.get(type(value[0]), 'value')}s"
    name = names.get(type(value), type(value).__name__)
    return f"an {name}" if name[0] in "aeiou" else f"a {name}"


def _coerce(default: object, value: object) -> object | None:
    """`value` as the default's type (an integer is a float where a float is declared); None
    when it is not of that type."""
    if isinstance(default, list):
        if not isinstance(value, list) or not value:
            return None
        items = [_coerce(default[0], v) for v in value]
        return None if any(i is None for i in items) else items
    if isinstance(default, float) and isinstance(value, int) and not isinstance(value, bool):
        return float(value)
    if type(value) is not type(default):
        return None
    return value if not isinstance(value, float) or math.isfinite(value) else None


def _as_type(default: object, text: str) -> object | None:
    """`text` parsed as ROS parses a -p value (YAML), as the default's type; None if it is not."""
    try:
        value = yaml.safe_load(text) if text.strip() else text
    except yaml.YAMLError:
        return None
    return _coerce(default, value)


def _ros_text(value: object) -> str:
    """A value as a -p override writes it (floats with their point, booleans lower case)."""
    if isinstance(value, list):
        return "[" + ", ".join(_ros_text(v) for v in value) + "]"
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value) if isinstance(value, float) else str(value)


def _vp_attitude(values: dict[str, object], vision_period_s: float) -> None:
    from vp_attitude.params import MOUNT_PARAMETER, VpParams

    VpParams.from_dict({k: v for k, v in values.items() if k != MOUNT_PARAMETER and "." not in k})


def _planner(values: dict[str, object], vision_period_s: float) -> None:
    from setpoint_planner.node import SOURCES  # the planner's enumerations live in its node module
    from setpoint_planner.safety import SafetyParams

    for name, allowed in SOURCES.items():
        if values[name] not in allowed:
            raise ValueError(f"{name} must be one of {', '.join(allowed)}, not {values[name]!r}")
    SafetyParams(values["wall_margin_m"], values["vision_timeout_s"], values["landing_rate_mps"],
                 values["max_fallbacks"])


def _render(values: dict[str, object], vision_period_s: float) -> None:
    from fisheye_render.camera_sim import ENCODINGS

    if values["encoding"] not in ENCODINGS:
        raise ValueError(f"encoding must be one of {', '.join(ENCODINGS)}, not {values['encoding']!r}")
    if not 0 <= values["quality"] <= 11 or values["threads"] < 1:
        raise ValueError("quality must be in 0..11 (POV-Ray +Q) and threads at least 1")


def _dynamics(values: dict[str, object], vision_period_s: float) -> None:
    from quad_dynamics.params import NAVIGATIONS, InertialSensors, load_gains, load_profile, load_vehicle

    vehicle = str(values["vehicle_file"])
    load_vehicle(vehicle)
    load_gains(str(values["gains"]), vehicle)
    profile = load_profile(str(values["noise_profile"]), vehicle)
    if values["navigation"] not in NAVIGATIONS:
        raise ValueError(f"navigation must be {' or '.join(NAVIGATIONS)}, not {values['navigation']!r}")
    if values["navigation"] == "fused" and not isinstance(profile, InertialSensors):
        raise ValueError(f"navigation fused needs an inertial noise profile (its sensors), "
                         f"not {values['noise_profile']!r}")
    if values["vision_latency_s"] < 0.0:
        raise ValueError("vision_latency_s must be >= 0")
    step, odom, clock, vision = (round(x * 1e9) for x in (values["physics_dt_s"], 1.0 / values["odom_rate_hz"],
                                                          1.0 / values["clock_rate_hz"], vision_period_s))
    if odom % step or vision % odom or clock % odom:
        raise ValueError("the odometry period must be a multiple of physics_dt_s, and the vision period and the "
                         "clock period multiples of the odometry period")


CORE_CHECKS: dict[str, Callable[[dict[str, object], float], None]] = {
    "vp_attitude_node": _vp_attitude, "planner_node": _planner, "render_node": _render, "dynamics_node": _dynamics}
"""Per node, its core's own check of a full set of values (ValueError naming the fault)."""


def check(exe: str, package: str, overrides: dict[str, str], vision_period_s: float) -> dict[str, str]:
    """The overrides of node `exe`, each as ROS will read it, and the node's core check of its
    values with them; ValueError with one line naming the first that the node would refuse or ignore."""
    defaults = declared(exe, package)
    values = dict(defaults)
    out = {}
    for name, text in overrides.items():
        where = f"{exe}:{name}"
        if name in OPTION_OF_RUN_SETTING and name in run_defaults():
            raise ValueError(f"{where} is a run setting: set it with {OPTION_OF_RUN_SETTING[name]}")
        if name in SET_BY_SIM:
            raise ValueError(f"{where} is set by sim.sh for every node")
        if name not in defaults:
            near = difflib.get_close_matches(name, defaults, n=1)
            hint = f"did you mean {near[0]!r}?" if near else f"see {package}'s config/{exe}.yaml"
            raise ValueError(f"{exe} has no parameter {name!r} ({hint})")
        value = _as_type(defaults[name], text)
        if value is None:
            raise ValueError(f"{where}:={text}: expected {_kind(defaults[name])} "
                             f"(the default is {_ros_text(defaults[name])})")
        if isinstance(value, float) and name.endswith(POSITIVE_SUFFIXES) and value <= 0.0:
            raise ValueError(f"{where}:={text}: must be > 0")
        values[name] = value
        out[name] = _ros_text(value)
    if exe in CORE_CHECKS:
        try:
            CORE_CHECKS[exe](values, vision_period_s)
        except (ValueError, TypeError, KeyError, ZeroDivisionError) as exc:
            raise ValueError(f"{exe}: {' '.join(str(exc).split())}") from None
    return out
