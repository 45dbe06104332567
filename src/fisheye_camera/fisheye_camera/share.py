"""Where a package's installed data is, and the run's shared settings (no rclpy)."""
from __future__ import annotations

import importlib.util
from pathlib import Path

import yaml
from ament_index_python.packages import PackageNotFoundError, get_package_share_directory


def share_dir(package: str) -> Path:
    """The package's installed share directory; its source directory when not installed."""
    try:
        return Path(get_package_share_directory(package))
    except (PackageNotFoundError, LookupError, ValueError):
        spec = importlib.util.find_spec(package)
        if spec is None or spec.origin is None:
            raise
        return Path(spec.origin).resolve().parent.parent


def run_defaults() -> dict:
    """The run's shared settings (scene, width, height, vision_period_s): their only defaults,
    in fisheye_camera's config/run.yaml."""
    return yaml.safe_load((share_dir("fisheye_camera") / "config" / "run.yaml").read_text())["run"]


def read_yaml(path: Path, what: str) -> object:
    """A YAML file's data; every fault a ValueError of one line naming ``what`` and the file
    (missing or unreadable, or not YAML, with the line and column)."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise ValueError(f"cannot read {what} {path}: {exc.strerror or exc}") from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        raise ValueError(f"{what} {path}: not valid YAML: {getattr(exc, 'problem', None) or exc}{where}"
                         .replace("\n", " ")) from None
