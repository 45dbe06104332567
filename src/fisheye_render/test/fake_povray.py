"""A stand-in for POV-Ray in fault tests: speaks Renderer's pose-file protocol but
writes a corrupt image (mode ``corrupt``), a wrong-size image (``wrong_size``),
or never renders (``hang``). Mode from FAKE_POVRAY_MODE."""
import os
import stat
import sys
import time
from pathlib import Path

import cv2
import numpy as np


def fake_povray(tmp_path: Path, mode: str, monkeypatch) -> str:
    """An executable wrapper running this script in ``mode`` (for Renderer's ``povray``)."""
    script = tmp_path / "povray_fake"
    script.write_text(f'#!/bin/sh\nexec "{sys.executable}" "{Path(__file__).resolve()}" "$@"\n')
    script.chmod(script.stat().st_mode | stat.S_IEXEC)
    monkeypatch.setenv("FAKE_POVRAY_MODE", mode)
    return str(script)


def _wait_pose(frame: int) -> None:
    """Renderer's protocol: sleep on wake.fifo until pose<frame>.inc exists."""
    while not os.path.exists(f"pose{frame}.inc"):
        with open("wake.fifo", "rb"):
            pass


def main() -> None:
    mode = os.environ.get("FAKE_POVRAY_MODE", "corrupt")
    if mode == "hang":
        time.sleep(60)
        return
    frame = 1
    while True:
        _wait_pose(frame)
        path = f"frame{frame:08d}.ppm"
        if mode == "wrong_size":
            cv2.imwrite(path, np.zeros((10, 12, 3), np.uint8))
        else:
            with open(path, "wb") as f:
                f.write(b"P6\n640 480\n255\nnot really an image")
        print("  Trace Time:       0 hours  0 minutes  0 seconds (0.001 seconds)", flush=True)
        frame += 1


if __name__ == "__main__":
    main()
