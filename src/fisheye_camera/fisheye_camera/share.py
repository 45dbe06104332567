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
