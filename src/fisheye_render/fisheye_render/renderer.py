"""A long-lived POV-Ray 3.7 process that renders one fisheye frame per pose.

POV-Ray's front end costs ~0.65 s of idle start-up per process, so one
process runs in animation mode across frames in a private temporary
directory. Frame N's SDL parses the scene geometry (right after the previous
image is written, while we wait for the next pose), then waits for its own
pose file ``pose<N>.inc``: it loops on ``file_exists()`` of that file, and
between checks sleeps in ``file_exists("wake.fifo")`` (opening a FIFO for
reading blocks in open(2) until a writer comes: no busy work). We write the
pose file atomically (rename), then open ``wake.fifo`` for writing and close it
at once, again every 50 ms until the frame's image is closed: each such open
lets a blocked POV-Ray through. The open is non-blocking and write-only, so it
fails unless POV-Ray waits in its open, and open and close run in libc without
releasing the GIL between them: a renderer stopped (SIGSTOP) all but never
holds a writer, which would leave POV-Ray spinning rather than asleep in
open(2). Correctness rests on the per-frame file name alone; the FIFO only
saves CPU. The image is taken the moment POV-Ray closes it (inotify
IN_CLOSE_WRITE), not when its front end gets round to the next frame.
"""
from __future__ import annotations

import collections
import ctypes
import os
import re
import select
import shutil
import struct
import subprocess
import tempfile
import threading
import time
import weakref
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from corridor_world.scene import Scene
from fisheye_camera.camera import FisheyeModel

from .dressing import INCLUDE_DIR
from .sdl import camera_sdl, lights_sdl, scene_sdl

POVRAY_PACKAGE = "povray"
_TRACE_RE = re.compile(r"Trace Time:.*\(([0-9.]+) seconds\)")
_LAST_FRAME = 99999999
_SETPRIV = shutil.which("setpriv")
"""util-linux setpriv: POV-Ray gets SIGKILL when the renderer's process dies (even by SIGKILL)."""


_LIBC_HOLDING_GIL = ctypes.PyDLL(None)
"""libc through ctypes.PyDLL: no other Python thread runs between two of its calls."""
_IN_CLOSE_WRITE = 0x00000008
_INOTIFY_EVENT = struct.Struct("iIII")


class _CloseWatch:
    """Names of files closed after writing in one directory (inotify, no polling)."""

    def __init__(self, directory: Path) -> None:
        libc = ctypes.CDLL(None, use_errno=True)
        self.fd = libc.inotify_init1(os.O_NONBLOCK | os.O_CLOEXEC)
        if self.fd < 0 or libc.inotify_add_watch(self.fd, str(directory).encode(), _IN_CLOSE_WRITE) < 0:
            raise OSError(ctypes.get_errno(), "inotify failed")
        self.closed: set[str] = set()

    def wait(self, name: str, deadline: float, proc: subprocess.Popen, tick: Callable[[], None]) -> None:
        """Block until ``name`` was closed after writing, calling ``tick`` every 50 ms at most;
        RenderError on timeout or exit."""
        while name not in self.closed:
            tick()
            if proc.poll() is not None:
                raise RenderError(f"POV-Ray exited with code {proc.returncode}")
            remaining = deadline - time.monotonic()
            if remaining <= 0.0:
                raise RenderError("timed out")
            if select.select([self.fd], [], [], min(0.05, remaining))[0]:
                self._drain()
        self.closed.discard(name)

    def _drain(self) -> None:
        data = os.read(self.fd, 65536)
        offset = 0
        while offset < len(data):
            _, _, _, length = _INOTIFY_EVENT.unpack_from(data, offset)
            start = offset + _INOTIFY_EVENT.size
            self.closed.add(data[start:start + length].rstrip(b"\0").decode())
            offset = start + length

    def close(self) -> None:
        os.close(self.fd)


class RenderError(RuntimeError):
    """A frame could not be rendered (POV-Ray failed, timed out or wrote a bad image)."""


class PovrayMissing(RuntimeError):
    """The POV-Ray executable is not installed."""


@dataclass(frozen=True)
class RenderQuality:
    """POV-Ray render settings (+Q, +A, +WT)."""

    quality: int = 9
    antialias: bool = False
    antialias_threshold: float = 0.3
    threads: int = 2

    def flags(self) -> list[str]:
        aa = [f"+A{self.antialias_threshold}"] if self.antialias else ["-A"]
        return [f"+Q{self.quality}", f"+WT{self.threads}"] + aa


def find_povray(executable: str = "povray") -> str:
    """Absolute path of the POV-Ray executable, or PovrayMissing naming the package."""
    path = shutil.which(executable)
    if path is None:
        raise PovrayMissing(
            f"POV-Ray executable {executable!r} not found: install the Debian package "
            f"'{POVRAY_PACKAGE}' (sudo apt-get install {POVRAY_PACKAGE})"
        )
    return path


def _kill(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        proc.kill()
        proc.wait()


def _cleanup(live: list[subprocess.Popen], directory: Path) -> None:
    """Kill the POV-Ray processes still running and remove the private directory."""
    for proc in live:
        _kill(proc)
    live.clear()
    shutil.rmtree(directory, ignore_errors=True)


class Renderer:
    """Render fisheye frames of ``scene`` with ``model`` through one POV-Ray process.

    ``render(R_world_base, p_world_base)`` returns the (H, W, 3) uint8 RGB image;
    ``last_trace_s`` is POV-Ray's own trace time of that frame (NaN if it never
    printed one). Not thread-safe.
    """

    def __init__(
        self,
        scene: Scene,
        model: FisheyeModel,
        quality: RenderQuality = RenderQuality(),
        timeout_s: float = 10.0,
        povray: str = "povray",
    ) -> None:
        if model.width < model.height:
            raise ValueError("the fisheye image circle is inscribed in the height: width must be >= height")
        self.scene, self.model, self.quality, self.timeout_s = scene, model, quality, timeout_s
        self.executable = find_povray(povray)
        self._dir = Path(tempfile.mkdtemp(prefix="fisheye_render_"))
        if scene.include_sdl is not None:
            (self._dir / INCLUDE_DIR).mkdir()
            shutil.copy(scene.include_sdl, self._dir / INCLUDE_DIR / scene.include_sdl.name)
        (self._dir / "scene.pov").write_text(self._frame_sdl())
        self._watch = _CloseWatch(self._dir)
        self._live: list[subprocess.Popen] = []
        self._finalizer = weakref.finalize(self, _cleanup, self._live, self._dir)
        self._proc: subprocess.Popen | None = None
        self._log: collections.deque[str] = collections.deque(maxlen=40)
        self._traces: list[float] = []
        self._cond = threading.Condition()
        self._frame = 0
        self._start()

    def _frame_sdl(self) -> str:
        wait = (
            '#declare PoseFile = concat("pose", str(frame_number, 0, 0), ".inc");\n'
            '#while (!file_exists(PoseFile))\n  #if (file_exists("wake.fifo")) #end\n#end\n'
            "#include PoseFile\n"
        )
        return scene_sdl(self.scene) + wait + lights_sdl()

    def _start(self) -> None:
        fifo = self._dir / "wake.fifo"
        if not fifo.exists():
            os.mkfifo(fifo)
        self._fifo = bytes(fifo)
        for old in [*self._dir.glob("frame*.ppm"), *self._dir.glob("pose*.inc")]:
            old.unlink()
        args = [
            self.executable, "-D",
            f"+W{self.model.width}", f"+H{self.model.height}", "+FP",
            "+KFI1", f"+KFF{_LAST_FRAME}", "+Oframe.ppm", *self.quality.flags(), "scene.pov",
        ]
        if _SETPRIV is not None:
            args = [_SETPRIV, "--pdeathsig", "KILL", "--", *args]
        self._proc = subprocess.Popen(
            args, cwd=self._dir, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
            text=True, errors="replace",
        )
        self._live.append(self._proc)
        self._traces = []
        self._frame = 0
        self._watch.closed.clear()
        threading.Thread(target=self._read_output, args=(self._proc,), daemon=True).start()

    def _read_output(self, proc: subprocess.Popen) -> None:
        for line in proc.stdout:
            with self._cond:
                self._log.append(line.rstrip())
                m = _TRACE_RE.search(line)
                if m and proc is self._proc:
                    self._traces.append(float(m.group(1)))
                    self._cond.notify_all()

    def _reason(self, what: str) -> str:
        errors = [line.strip() for line in self._log if "rror" in line]
        return f"{what}: {' '.join(errors[:2])}" if errors else what

    def render(self, R_world_base: np.ndarray, p_world_base: np.ndarray) -> np.ndarray:
        """Render base_link at (R_world_base, p_world_base); RenderError on any failure
        (the process is then stopped and restarted on the next call)."""
        if self._proc is None or self._proc.poll() is not None:
            self._start()
        proc = self._proc
        deadline = time.monotonic() + self.timeout_s
        self._frame += 1
        pose = self._dir / f"pose{self._frame}.inc"
        try:
            pose.with_suffix(".tmp").write_text(camera_sdl(self.model, R_world_base, p_world_base))
            pose.with_suffix(".tmp").replace(pose)
            name = f"frame{self._frame:0{len(str(_LAST_FRAME))}d}.ppm"
            self._watch.wait(name, deadline, proc, self._wake_povray)
            pose.unlink()
            return self._read_image(self._dir / name)
        except RenderError as exc:
            self.stop()
            raise RenderError(self._reason(str(exc))) from None

    def _wake_povray(self) -> None:
        """Open and close the wake FIFO: a POV-Ray blocked in its open(2) of it goes on."""
        fd = _LIBC_HOLDING_GIL.open(self._fifo, os.O_WRONLY | os.O_NONBLOCK | os.O_CLOEXEC)
        if fd >= 0:
            _LIBC_HOLDING_GIL.close(fd)

    @property
    def last_trace_s(self) -> float:
        """POV-Ray's trace time of the last frame (waits up to 1 s for its statistics)."""
        with self._cond:
            self._cond.wait_for(lambda: len(self._traces) >= self._frame, timeout=1.0)
            return self._traces[self._frame - 1] if 0 < self._frame <= len(self._traces) else float("nan")

    def _read_image(self, path: Path) -> np.ndarray:
        image = cv2.imread(str(path), cv2.IMREAD_COLOR)
        if path.exists():
            path.unlink()
        if image is None:
            raise RenderError(f"unreadable output image {path.name}")
        if image.shape != (self.model.height, self.model.width, 3):
            raise RenderError(f"output image is {image.shape[1]}x{image.shape[0]}, "
                              f"expected {self.model.width}x{self.model.height}")
        return np.ascontiguousarray(image[:, :, ::-1])

    def stop(self) -> None:
        """Stop the POV-Ray process (a later render starts a new one)."""
        proc, self._proc = self._proc, None
        if proc is not None:
            _kill(proc)
            self._live.remove(proc)

    def close(self) -> None:
        """Stop POV-Ray and remove the private directory (also done at garbage
        collection or interpreter exit, so an exception never leaves POV-Ray waiting)."""
        self.stop()
        self._watch.close()
        self._finalizer()

    def __enter__(self) -> Renderer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def render_with_retry(renderer: Renderer, R_world_base: np.ndarray, p_world_base: np.ndarray) -> tuple[np.ndarray, int]:
    """Render once, retry once on RenderError; returns (image, failed attempts)."""
    try:
        return renderer.render(R_world_base, p_world_base), 0
    except RenderError:
        return renderer.render(R_world_base, p_world_base), 1
