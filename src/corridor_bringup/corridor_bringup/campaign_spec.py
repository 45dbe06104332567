"""A campaign's spec file and its grid: scenes × seeds × settings, each flight one sim.sh run
(pure Python, no ROS).

Every key but `scenes`, `seeds`, `name` and `timeout_s` is an axis: a value is a constant of
the campaign, a list of values is crossed with the other axes. A cell is one combination of
scene and axis values; its flights are its seeds.
"""
from __future__ import annotations

import itertools
import re
from dataclasses import dataclass
from pathlib import Path

import yaml
from ament_index_python.packages import get_packages_with_prefixes

from corridor_world.scene import load_scene, scene_path
from fisheye_camera.lenses import IDEAL, load_lens
from fisheye_camera.share import read_yaml
from fisheye_render.sensor import load_sensor

OPTIONS = {"resolution": "--resolution", "duration": "--duration", "vision_period": "--vision-period",
           "lens": "--lens", "sensor": "--sensor"}
"""Spec keys that are sim.sh options (their defaults are sim.sh's)."""
KEYS = {"name", "scenes", "seeds", "params", "timeout_s", *OPTIONS}
DEFAULT_TIMEOUT_S = 900.0
"""Wall seconds a flight may take before it is stopped and recorded as a timeout."""
_PARAM = re.compile(r"^([A-Za-z_]\w*):([A-Za-z_][\w.]*)$")
_RESOLUTION = re.compile(r"^[1-9]\d*x[1-9]\d*$")


@dataclass(frozen=True)
class Flight:
    """One run of the grid: its cell, seed and the values of every axis."""

    cell: str
    scene: str
    seed: int
    options: tuple[tuple[str, str], ...]   # (spec key, value) of the sim.sh options
    params: tuple[tuple[str, str], ...]    # (NODE:NAME, value)

    @property
    def name(self) -> str:
        return f"{self.cell}_seed{self.seed}"

    def grid(self) -> dict[str, object]:
        """The grid values of this flight, as row columns."""
        return {"cell": self.cell, "grid.scene": self.scene, "grid.seed": self.seed,
                **{f"grid.{k}": v for k, v in self.options + self.params}}

    def mission_args(self) -> list[str]:
        """The supervisor's arguments for this flight (besides --out, --name, --run-node)."""
        args = ["--scene", self.scene, "--seed", str(self.seed)]
        for key, value in self.options:
            args += [OPTIONS[key], value]
        for key, value in self.params:
            args += ["--param", f"{key}:={value}"]
        return args


@dataclass(frozen=True)
class Spec:
    name: str
    scenes: tuple[str, ...]
    seeds: tuple[int, ...]
    axes: tuple[tuple[str, tuple[str, ...]], ...]   # (spec key or NODE:NAME, values), in spec order
    timeout_s: float

    def flights(self) -> list[Flight]:
        """The cross product, cell by cell (scenes outermost, seeds innermost)."""
        varying = {key for key, values in self.axes if len(values) > 1}
        short = _short_names([k for k, _ in self.axes if k in varying])
        out = []
        for scene in self.scenes:
            for combo in itertools.product(*(values for _, values in self.axes)):
                pairs = tuple(zip((k for k, _ in self.axes), combo))
                label = "".join(f"_{short[k]}={v}" for k, v in pairs if k in varying)
                cell = _slug(Path(scene).stem + label)
                options = tuple((k, v) for k, v in pairs if k in OPTIONS)
                params = tuple((k, v) for k, v in pairs if k not in OPTIONS)
                out.extend(Flight(cell, scene, seed, options, params) for seed in self.seeds)
        return out


def _short_names(keys: list[str]) -> dict[str, str]:
    """NAME for NODE:NAME (NODE.NAME when two nodes share the NAME), the key otherwise."""
    names = [k.split(":")[-1] for k in keys]
    return {k: (n if names.count(n) == 1 else k.replace(":", ".")) for k, n in zip(keys, names)}


def _slug(text: str) -> str:
    return re.sub(r"[^A-Za-z0-9._=+-]", "-", text)


def _value(v: object) -> str:
    """An axis value as the command line writes it (YAML booleans as ROS writes them)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float, str)):
        return str(v)
    raise ValueError(f"axis value {v!r}: expected a number, a string or a boolean")


def _values(key: str, v: object) -> tuple[str, ...]:
    values = tuple(_value(x) for x in (v if isinstance(v, list) else [v]))
    if not values or len(set(values)) != len(values):
        raise ValueError(f"{key}: expected a value or a list of distinct values, got {v!r}")
    return values


def parse_seeds(v: object) -> tuple[int, ...]:
    """A list of seeds, or {from: A, to: B} (both included)."""
    if isinstance(v, dict) and set(v) == {"from", "to"}:
        v = list(range(v["from"], v["to"] + 1)) if all(isinstance(x, int) for x in v.values()) else None
    elif isinstance(v, int) and not isinstance(v, bool):
        v = [v]
    if not isinstance(v, list) or not v or len(set(v)) != len(v) or not all(
            isinstance(s, int) and not isinstance(s, bool) and s >= 0 for s in v):
        raise ValueError(f"seeds: expected distinct integers >= 0 or {{from: A, to: B}}, got {v!r}")
    return tuple(v)


def _check_option(key: str, value: str) -> None:
    if key == "resolution":
        if not _RESOLUTION.match(value.lower()):
            raise ValueError(f"resolution {value!r}: expected WxH, e.g. 320x240")
        return
    if key in ("lens", "sensor"):
        try:
            if key == "sensor":
                load_sensor(value)
            elif value != IDEAL:
                load_lens(value)
        except ValueError as exc:
            raise ValueError(f"{key}: {exc}") from None
        return
    try:
        ok = float(value) > 0
    except ValueError:
        ok = False
    if not ok:
        raise ValueError(f"{key} {value!r}: expected seconds > 0")


def node_parameters(exe: str) -> set[str]:
    """The parameters of node `exe` in its package's installed config/<exe>.yaml."""
    for package, prefix in get_packages_with_prefixes().items():
        path = Path(prefix, "share", package, "config", f"{exe}.yaml")
        if path.is_file():
            return set(yaml.safe_load(path.read_text())[exe]["ros__parameters"])
    raise ValueError(f"params: no node {exe!r} (no installed config/{exe}.yaml)")


def _check_param(key: str) -> None:
    m = _PARAM.match(key)
    if not m:
        raise ValueError(f"params: {key!r}: expected NODE:NAME")
    if m[2] not in node_parameters(m[1]):
        raise ValueError(f"params: {m[1]} has no parameter {m[2]!r}")


def _scene(entry: object, base: Path) -> str:
    """A scene name, or a path (relative to the spec file's folder) made absolute; checked by loading it."""
    if not isinstance(entry, str) or not entry:
        raise ValueError(f"scenes: {entry!r} is not a scene name or path")
    if scene_path(entry) == Path(entry) and not Path(entry).is_absolute():
        entry = str((base / entry).resolve())
    load_scene(entry)
    return entry


def parse_spec(data: object, default_name: str, base: Path) -> Spec:
    """The spec of a campaign from its YAML data; ValueError with what is wrong."""
    if not isinstance(data, dict):
        raise ValueError("the spec must be a YAML mapping")
    unknown = set(data) - KEYS
    if unknown:
        raise ValueError(f"unknown spec keys {sorted(unknown)}; expected some of {sorted(KEYS)}")
    for key in ("scenes", "seeds"):
        if key not in data:
            raise ValueError(f"the spec has no {key!r}")
    scenes = data["scenes"] if isinstance(data["scenes"], list) else [data["scenes"]]
    scenes = tuple(_scene(s, base) for s in scenes)
    if not scenes or len({Path(s).stem for s in scenes}) != len(scenes):
        raise ValueError(f"scenes: expected distinct scene names, got {list(scenes)}")
    axes = [(k, _values(k, data[k])) for k in OPTIONS if k in data]
    for key, values in axes:
        for v in values:
            _check_option(key, v)
    params = data.get("params") or {}
    if not isinstance(params, dict):
        raise ValueError("params: expected a mapping NODE:NAME -> values")
    for key, values in params.items():
        _check_param(str(key))
        axes.append((str(key), _values(str(key), values)))
    timeout = data.get("timeout_s", DEFAULT_TIMEOUT_S)
    if isinstance(timeout, bool) or not isinstance(timeout, (int, float)) or timeout <= 0:
        raise ValueError(f"timeout_s: expected seconds > 0, got {timeout!r}")
    name = str(data.get("name") or default_name)
    if _slug(name) != name:
        raise ValueError(f"name {name!r}: letters, digits and ._=+- only")
    return Spec(name, scenes, parse_seeds(data["seeds"]), tuple(axes), float(timeout))


def load_spec(path: Path) -> Spec:
    """The spec in a YAML file (its name: the `name` key, else the file's stem)."""
    path = Path(path)
    data = read_yaml(path, "the spec")
    return parse_spec(data, path.stem, path.resolve().parent)
