"""The image sensor behind the lens (no ROS): vignetting, auto-exposure, shot and read noise,
8-bit quantisation; seeded per frame.

The render is taken as the scene's radiance: its 8-bit values are decoded to linear light with
the sRGB transfer curve POV-Ray 3.7 writes (approximated by the power 2.2). Then

1. vignetting: V(theta) = cos(theta / 2)^n of the pixel's ray angle;
2. auto-exposure: the exposure scales the linear image so that its mean over the lens's field
   collects ``ae_target`` of the full well (clamped to ``ae_min`` .. ``ae_max``): a frame-by-frame exposure
   control that follows the scene's brightness;
3. shot noise: electrons e = signal * full_well, plus sqrt(e) * N(0, 1) (the normal limit of the
   Poisson law, exact to well under a DN above ten electrons);
4. read noise: N(0, read_noise_dn^2) in DN of the linear 8-bit scale;
5. the 8-bit output: encoded back with the power 1/2.2 (a table in 1/256 DN steps), clipped to 0..255.

Motion blur is the camera's rotation over ``exposure_s`` at the body rates (sub-frame views of the
one render, averaged: ``lens_warp.LensWarp.apply_rotated``); the translation's blur is neglected
(0.5 m/s over 10 ms moves 5 mm, under 1.5 px at 1 m for f = 280 px).
"""
from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from fisheye_camera.share import read_yaml

GAMMA = 2.2
ENCODE_STEPS_PER_DN = 256
"""Resolution of the 8-bit encoding's table, in linear DN (finer than the read noise)."""
DECODE = ((np.arange(256) / 255.0) ** GAMMA).astype(np.float32)
"""8-bit value -> linear light (0..1)."""
ENCODE = np.rint(255.0 * (np.arange(255 * ENCODE_STEPS_PER_DN + 1) / (255.0 * ENCODE_STEPS_PER_DN))
                 ** (1.0 / GAMMA)).astype(np.uint8)
"""Linear DN in steps of 1 / ENCODE_STEPS_PER_DN -> 8-bit value."""


@dataclass(frozen=True)
class SensorModel:
    """Sensor settings; `clean` is None (the render as it is)."""

    full_well_e: float          # electrons at saturation
    read_noise_dn: float        # read noise, DN (rms) of the linear 8-bit scale
    vignetting_power: float     # n in V(theta) = cos(theta / 2)^n
    ae_target: float            # mean signal the auto-exposure aims at, share of the full well
    ae_min: float               # exposure range the auto-exposure may take, against the render's own
    ae_max: float
    exposure_s: float           # exposure time for the motion blur, s (0: none)
    blur_min_px: float = 0.5    # a rotation moving the image less than this over the exposure is no blur
    blur_samples: int = 5       # sub-frame views averaged for the blur

    def __post_init__(self) -> None:
        for name in ("full_well_e", "ae_target", "ae_min", "ae_max"):
            if not getattr(self, name) > 0.0:
                raise ValueError(f"sensor {name} must be positive, got {getattr(self, name)}")
        for name in ("read_noise_dn", "vignetting_power", "exposure_s", "blur_min_px"):
            if not getattr(self, name) >= 0.0:
                raise ValueError(f"sensor {name} must be >= 0, got {getattr(self, name)}")
        if self.ae_min > self.ae_max or self.ae_target > 1.0:
            raise ValueError(f"sensor ae_min <= ae_max and ae_target <= 1 are required, got {self.ae_min}, "
                             f"{self.ae_max}, {self.ae_target}")
        if self.blur_samples < 2:
            raise ValueError(f"sensor blur_samples must be >= 2, got {self.blur_samples}")

    def vignetting(self, theta: np.ndarray) -> np.ndarray:
        """V(theta), 1 on the optical axis."""
        return np.cos(theta / 2.0) ** self.vignetting_power

    def exposure(self, signal: np.ndarray, inside: np.ndarray) -> float:
        """The auto-exposure's factor on the linear ``signal``: its mean over ``inside`` to ae_target."""
        mean = float(signal[inside].mean()) if inside.any() else 0.0
        return self.ae_max if mean <= 0.0 else min(self.ae_max, max(self.ae_min, self.ae_target / mean))

    def read_out(self, electrons: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        """Linear DN (float32, 255 at the full well) of the collected ``electrons``, with shot and read noise."""
        electrons = electrons + np.sqrt(electrons) * rng.standard_normal(electrons.shape, dtype=np.float32)
        dn = electrons * np.float32(255.0 / self.full_well_e)
        return dn + rng.standard_normal(dn.shape, dtype=np.float32) * np.float32(self.read_noise_dn)

    def expose(self, image: np.ndarray, vignette: np.ndarray, inside: np.ndarray,
               rng: np.random.Generator) -> np.ndarray:
        """The 8-bit image the sensor reads out of ``image`` (uint8, (H, W) or (H, W, C));
        ``vignette`` (H, W) float32 its `vignetting` at each pixel's ray, ``inside`` the pixels the
        lens lights."""
        signal = DECODE.take(image) * (vignette[:, :, None] if image.ndim == 3 else vignette)
        electrons = signal * np.float32(self.exposure(signal, inside) * self.full_well_e)
        steps = self.read_out(electrons, rng) * np.float32(ENCODE_STEPS_PER_DN)
        out = ENCODE.take(np.clip(steps, 0, len(ENCODE) - 1).astype(np.int32))
        out[~inside] = 0
        return out

    def blur_rotations(self, omega_cam: np.ndarray, f_px: float) -> np.ndarray | None:
        """(K, 3) rotation vectors of the camera over the exposure against mid-exposure at body rate
        ``omega_cam`` (rad/s, camera frame), or None when the image would move less than ``blur_min_px``."""
        angle = float(np.linalg.norm(omega_cam)) * self.exposure_s
        if angle * f_px < self.blur_min_px:
            return None
        times = (np.arange(self.blur_samples) + 0.5) / self.blur_samples - 0.5
        return np.outer(times * self.exposure_s, omega_cam)


CLEAN = "clean"

PROFILES: dict[str, dict] = {
    "realistic": {
        "full_well_e": 31600.0,
        "read_noise_dn": 0.45,
        "vignetting_power": 4.0,
        "ae_target": 0.18,
        "ae_min": 0.05,
        "ae_max": 8.0,
        "exposure_s": 0.01,
    },
}
"""Named sensors. realistic: the Aptina MT9V034 (the EuRoC MAV and many MAV cameras' global-shutter
sensor; ON Semiconductor MT9V034 datasheet: SNR_max 45 dB, so a full well of 10^4.5 = 31 600 e-,
and a linear dynamic range of 55 dB, so a read noise of 31 600 / 10^2.75 = 56 e- = 0.45 DN at
8 bits); vignetting falling to 0.25 at 90 deg, the order of the rim fall-off of TUM VI's published
photometric calibration (Schubert et al., IROS 2018); auto-exposure to 18 % of the full well
(mid-grey); 10 ms exposure, an indoor exposure time at 20 Hz."""


def load_sensor(setting: str) -> SensorModel | None:
    """The sensor of a run's ``sensor`` setting: ``clean`` (None), a profile name, or a YAML file
    of SensorModel's fields (its missing fields from ``realistic``). ValueError of one line otherwise."""
    if setting == CLEAN:
        return None
    if setting in PROFILES:
        return SensorModel(**PROFILES[setting])
    if not setting.endswith((".yaml", ".yml")):
        raise ValueError(f"sensor {setting!r} is neither 'clean', a profile ({', '.join(PROFILES)}) "
                         f"nor a .yaml file of its values")
    data = read_yaml(setting, "sensor settings")
    known = {f.name for f in fields(SensorModel)}
    if not isinstance(data, dict) or set(data) - known:
        extra = sorted(set(data) - known) if isinstance(data, dict) else data
        raise ValueError(f"sensor settings {setting}: unknown fields {extra}; known: {sorted(known)}")
    try:
        values = {k: (int(v) if k == "blur_samples" else float(v)) for k, v in data.items()}
    except (TypeError, ValueError):
        raise ValueError(f"sensor settings {setting}: every value must be a number") from None
    return SensorModel(**(PROFILES["realistic"] | values))


def frame_rng(seed: int, stamp_ns: int) -> np.random.Generator:
    """The noise generator of one frame: the same seed and stamp give the same noise."""
    return np.random.default_rng([int(seed) & 0xFFFFFFFF, int(stamp_ns) & 0xFFFFFFFFFFFFFFFF])

