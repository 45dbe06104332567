"""A campaign's spec file and its grid: scenes × seeds × settings, each flight one sim.sh run
(pure Python, no ROS).

Every key but `scenes`, `seeds`, `name` and `timeout_s` is an axis: a value is a constant of
the campaign, a list of values is crossed with the other axes. A cell is one combination of
scene and axis values; its flights are its seeds.

Every flight of the grid is checked as sim.sh checks its command line (run_options) before
anything starts. The spec is read as YAML 1.1 without its hexadecimal, octal and
sexagesimal integers, so that a resolution such as `0x0` stays the string it looks like.
"""
from __future__ import annotations

import itertools
import re
from dataclasses import dataclass
from pathlib import Path

import yaml

from corridor_bringup.run_options import UsageError, parse
from corridor_world.scene import load_scene, scene_path

OPTIONS = {"resolution": "--resolution", "duration": "--duration", "vision_period": "--vision-period",
           "lens": "--lens", "sensor": "--sensor"}
"""Spec keys that are sim.sh options (their defaults are sim.sh's)."""
KEYS = {"name", "scenes", "seeds", "params", "timeout_s", *OPTIONS}
DEFAULT_TIMEOUT_S = 900.0
"""Wall seconds a flight may take before it is stopped and recorded as a timeout."""
_PARAM = re.compile(r"^([A-Za-z_]\w*):([A-Za-z_][\w.]*)$")
_INT = "tag:yaml.org,2002:int"


class SpecLoader(yaml.SafeLoader):
    """YAML's safe loader whose integers are decimal only (`0x0` is a string, not 0)."""


SpecLoader.yaml_implicit_resolvers = {
    first: [(tag, rx) for tag, rx in resolvers if tag != _INT]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()}
SpecLoader.add_implicit_resolver(_INT, re.compile(r"^[-+]?(0|[1-9][0-9_]*)$"), list("-+0123456789"))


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


def _check_param(key: str) -> None:
    if not _PARAM.match(key):
        raise ValueError(f"params: {key!r}: expected NODE:NAME")


def check_flights(flights: list[Flight]) -> None:
    """Each flight's command line as sim.sh checks it (every option, every combination); ValueError
    naming the first flight sim.sh would refuse."""
    for flight in flights:
        try:
            parse(["--run-node", "run_node.sh", *flight.mission_args()])
        except UsageError as e:
            raise ValueError(f"flight {flight.name}: {e}") from None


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
    spec = Spec(name, scenes, parse_seeds(data["seeds"]), tuple(axes), float(timeout))
    check_flights(spec.flights())
    return spec


def load_spec(path: Path) -> Spec:
    """The spec in a YAML file (its name: the `name` key, else the file's stem)."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise ValueError(f"cannot read the spec {path}: {exc.strerror or exc}") from None
    try:
        data = yaml.load(text, Loader=SpecLoader)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        raise ValueError(f"the spec {path}: not valid YAML: {getattr(exc, 'problem', None) or exc}{where}"
                         .replace("\n", " ")) from None
    return parse_spec(data, path.stem, path.resolve().parent)
