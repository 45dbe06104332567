"""Every package's imports are declared dependencies in its package.xml, and the structure
limits hold: no module over 300 lines, no function over 60 lines (tests aside)."""
import ast
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
PACKAGES = sorted(p.name for p in SRC.iterdir() if (p / "package.xml").exists())
KEYS = {"numpy": "python3-numpy", "scipy": "python3-scipy", "cv2": "python3-opencv", "yaml": "python3-yaml",
        "matplotlib": "python3-matplotlib", "rosbags": "python3-rosbags", "mcap": "python3-mcap",
        "foxglove": "python3-foxglove-sdk", "dask": "python3-dask", "distributed": "python3-distributed",
        "tqdm": "python3-tqdm", "websockets": "python3-websockets"}
LOCAL = set(sys.stdlib_module_names) | {"setuptools", "glob"}


def modules(pkg: str) -> list[Path]:
    return sorted((SRC / pkg / pkg).rglob("*.py"))


def imported(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def declared(pkg: str) -> set[str]:
    root = ET.parse(SRC / pkg / "package.xml").getroot()
    return {e.text.strip() for tag in ("depend", "exec_depend", "build_depend") for e in root.iter(tag)}


@pytest.mark.parametrize("pkg", PACKAGES)
def test_every_import_is_a_declared_dependency(pkg):
    deps = declared(pkg)
    missing = {}
    for path in modules(pkg):
        for name in imported(path) - LOCAL - {pkg}:
            key = KEYS.get(name, name)
            if key not in deps:
                missing.setdefault(key, []).append(path.name)
    assert not missing, f"{pkg}/package.xml lacks {missing}"


def test_the_vision_and_the_planner_do_not_need_the_renderer():
    for pkg in ("vp_attitude", "setpoint_planner"):
        users = [p.name for p in modules(pkg) if "fisheye_render" in imported(p)]
        assert not users and "fisheye_render" not in declared(pkg), (pkg, users)


@pytest.mark.parametrize("pkg", PACKAGES)
def test_modules_and_functions_stay_small(pkg):
    too_long = []
    for path in modules(pkg):
        text = path.read_text()
        if len(text.splitlines()) > 300:
            too_long.append(f"{path.name}: {len(text.splitlines())} lines")
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                length = node.end_lineno - node.lineno + 1
                if length > 60:
                    too_long.append(f"{path.name}:{node.name}: {length} lines")
    assert not too_long, too_long
