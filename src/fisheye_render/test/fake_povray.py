"""A stand-in for POV-Ray in fault tests: speaks Renderer's FIFO protocol but
writes a corrupt image (mode ``corrupt``), a wrong-size image (``wrong_size``),
or never reaches a barrier (``hang``). Mode from FAKE_POVRAY_MODE."""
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


def _barrier(name: str) -> None:
    with open(name, "rb"):
        pass


def main() -> None:
    mode = os.environ.get("FAKE_POVRAY_MODE", "corrupt")
    if mode == "hang":
        time.sleep(60)
        return
    frame = 1
    while True:
        _barrier("go.fifo")
        _barrier("ack.fifo")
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
