"""The fisheye camera model (pure Python, no ROS), built from CameraInfo.

ROS's ``equidistant`` distortion model in full: the Kannala-Brandt model as OpenCV's
``cv2.fisheye`` and Kalibr's ``pinhole-equi`` define it. A ray at angle theta from the
optical axis lands at the distorted angle

    theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8)

along its azimuth, u = cx + fx theta_d cos(phi), v = cy + fy theta_d sin(phi), pixel centres at
integer coordinates (ROS convention). With D = 0 and fx = fy it is the seed's exact equidistant
fisheye r = f theta (§3.1), computed by the same formulas as before. The image circle is the
largest ellipse theta_d = const centred on (cx, cy) that fits in the image (docs/INTERFACES.md).
The mount on the vehicle is in ``mount.py``.
"""
from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np

LIFT_NEWTON_STEPS = 8
"""Newton steps of `lift` on theta_d(theta) = rho at most, started at theta = rho; they stop once no
angle moves by more than LIFT_TOLERANCE_RAD (the profiles out to 100 deg: 4 to 6 steps)."""
LIFT_TOLERANCE_RAD = 1e-14

_MONOTONIC_SAMPLES = 4096


@dataclass(frozen=True)
class FisheyeModel:
    """Kannala-Brandt fisheye: pixel (cx + fx theta_d cos phi, cy + fy theta_d sin phi)."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    d: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        problem = self._problem()
        if problem is not None:
            raise ValueError(problem)

    def _problem(self) -> str | None:
        """Why the vision cannot use this camera, or None."""
        if self.width <= 0 or self.height <= 0:
            return f"image size must be positive, got {self.width}x{self.height}"
        values = (self.fx, self.fy, self.cx, self.cy, *self.d)
        if not all(math.isfinite(v) for v in values):
            return (f"K and D must be finite, got fx {self.fx}, fy {self.fy}, cx {self.cx}, cy {self.cy}, "
                    f"D {list(self.d)}")
        if self.fx <= 0.0 or self.fy <= 0.0:
            return f"focal lengths must be positive, got fx {self.fx}, fy {self.fy}"
        if self.rho_max <= 0.0:
            return f"principal point ({self.cx}, {self.cy}) lies outside the {self.width}x{self.height} image"
        theta = np.linspace(0.0, math.pi, _MONOTONIC_SAMPLES)
        inside = np.concatenate([[True], self.theta_d(theta[:-1]) < self.rho_max])
        slope = self.theta_d_slope(theta)
        if not (slope[inside] > 0.0).all():
            bad = math.degrees(theta[inside][np.argmax(slope[inside] <= 0.0)])
            return (f"distortion D {list(self.d)} makes theta_d(theta) non-monotonic at {bad:.1f} deg, "
                    f"inside the image circle")
        if self.theta_d(np.array([math.pi]))[0] < self.rho_max:
            return f"distortion D {list(self.d)} maps 180 deg inside the image circle"
        return None

    @classmethod
    def ideal(cls, width: int, height: int, f: float, cx: float, cy: float) -> FisheyeModel:
        """The exact equidistant fisheye r = f theta (D = 0, fx = fy = f)."""
        return cls(int(width), int(height), float(f), float(f), float(cx), float(cy))

    @classmethod
    def default(cls, width: int = 640, height: int = 480, fov_deg: float = 185.0) -> FisheyeModel:
        """Image circle inscribed in the shorter side, f = (min(W, H)/2) / (fov/2 in rad),
        centred on the image: (cx, cy) = ((W - 1)/2, (H - 1)/2) with integer pixel centres."""
        f = (min(width, height) / 2.0) / math.radians(fov_deg / 2.0)
        return cls.ideal(width, height, f, (width - 1) / 2.0, (height - 1) / 2.0)

    @classmethod
    def from_camera_info(
        cls, width: int, height: int, K: Sequence[float], distortion_model: str, D: Sequence[float]
    ) -> FisheyeModel:
        """Build from sensor_msgs/CameraInfo fields: distortion_model ``equidistant``, D = k1..k4
        (empty: zeros; further entries must be zero), zero skew. ValueError of one line otherwise."""
        if distortion_model != "equidistant":
            raise ValueError(f"distortion_model must be 'equidistant' (Kannala-Brandt), not {distortion_model!r}")
        d = [float(v) for v in D]
        if len(d) > 4 and any(v != 0.0 for v in d[4:]):
            raise ValueError(f"equidistant D has four coefficients k1..k4, got {d}")
        d = (d + [0.0] * 4)[:4]
        k = np.asarray(K, dtype=float).reshape(3, 3)
        if k[0, 1] != 0.0:
            raise ValueError(f"K must have zero skew, got {k[0, 1]}")
        return cls(int(width), int(height), float(k[0, 0]), float(k[1, 1]), float(k[0, 2]), float(k[1, 2]), tuple(d))

    @classmethod
    def from_calibration(cls, data: Mapping) -> FisheyeModel:
        """Build from a camera_calibration_parsers YAML (what ROS's calibrator writes), a Kalibr
        camchain (its first camera), or one Kalibr camera entry (``camera_model: pinhole``,
        ``distortion_model: equidistant``, ``intrinsics: [fu, fv, pu, pv]``, ``resolution: [W, H]``)."""
        if not isinstance(data, Mapping):
            raise ValueError(f"a calibration must be a mapping, got {type(data).__name__}")
        if "camera_matrix" in data:
            try:
                return cls.from_camera_info(
                    data["image_width"], data["image_height"], data["camera_matrix"]["data"],
                    data.get("distortion_model", "equidistant"), data["distortion_coefficients"]["data"])
            except (KeyError, TypeError) as exc:
                raise ValueError(f"calibration YAML lacks {exc}") from None
        cams = sorted(k for k in data if str(k).startswith("cam"))
        if "intrinsics" not in data and cams:
            return cls.from_calibration(data[cams[0]])
        try:
            model, dist = data["camera_model"], data["distortion_model"]
            fu, fv, pu, pv = (float(v) for v in data["intrinsics"])
            width, height = (int(v) for v in data["resolution"])
            coeffs = data["distortion_coeffs"]
        except (KeyError, TypeError, ValueError) as exc:
            raise ValueError(f"not a camera_calibration_parsers or Kalibr calibration: {exc}") from None
        if (model, dist) != ("pinhole", "equidistant"):
            raise ValueError(f"Kalibr camera must be pinhole-equi, not {model}-{dist}")
        return cls.from_camera_info(width, height, [fu, 0.0, pu, 0.0, fv, pv, 0.0, 0.0, 1.0], "equidistant", coeffs)

    @property
    def is_ideal(self) -> bool:
        """D = 0 and fx = fy: the exact equidistant fisheye."""
        return self.fx == self.fy and not any(self.d)

    @property
    def f(self) -> float:
        """Focal length at the image centre (the geometric mean of fx and fy)."""
        return self.fx if self.fx == self.fy else math.sqrt(self.fx * self.fy)

    @property
    def f_min(self) -> float:
        """The smaller focal length: pixels per radian of theta_d, at least, in any direction."""
        return min(self.fx, self.fy)

    @cached_property
    def circle_radius_px(self) -> float:
        """The image circle's semi-axis along u, pixels (along v: times fy / fx); min(W, H)/2 for the
        seed's centred camera."""
        if self.cx == (self.width - 1) / 2.0 and self.cy == (self.height - 1) / 2.0 and self.fx == self.fy:
            return min(self.width, self.height) / 2.0
        return self.fx * min((self.cx + 0.5) / self.fx, (self.width - 0.5 - self.cx) / self.fx,
                             (self.cy + 0.5) / self.fy, (self.height - 0.5 - self.cy) / self.fy)

    @property
    def rho_max(self) -> float:
        """theta_d of the image circle: the largest centred ellipse theta_d = const inside the image
        (pixel edges at -0.5 and W - 0.5); min(W, H)/(2 f) for the seed's camera."""
        return self.circle_radius_px / self.fx

    @cached_property
    def theta_max(self) -> float:
        """The ray angle at the image circle (half the field of view)."""
        return float(self._theta_of(np.array([self.rho_max]))[0])

    @property
    def fov_rad(self) -> float:
        """Full field of view of the image circle."""
        return 2.0 * self.theta_max

    def theta_d(self, theta: np.ndarray) -> np.ndarray:
        """theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8)."""
        if not any(self.d):
            return theta
        k1, k2, k3, k4 = self.d
        t2 = theta * theta
        return theta * (1.0 + t2 * (k1 + t2 * (k2 + t2 * (k3 + t2 * k4))))

    def theta_d_slope(self, theta: np.ndarray) -> np.ndarray:
        """d theta_d / d theta."""
        k1, k2, k3, k4 = self.d
        t2 = theta * theta
        return 1.0 + t2 * (3.0 * k1 + t2 * (5.0 * k2 + t2 * (7.0 * k3 + t2 * 9.0 * k4)))

    def _theta_of(self, rho: np.ndarray) -> np.ndarray:
        """Invert theta_d(theta) = rho by Newton's method (theta_d is monotonic in the image circle)."""
        if not any(self.d):
            return rho
        theta = rho.copy()
        for _ in range(LIFT_NEWTON_STEPS):
            step = (self.theta_d(theta) - rho) / self.theta_d_slope(theta)
            theta -= step
            if not np.abs(step).max(initial=0.0) > LIFT_TOLERANCE_RAD:
                break
        return theta

    def project(self, rays: np.ndarray) -> np.ndarray:
        """(N, 3) camera-frame rays (any length) -> (N, 2) pixels; valid beyond 90 deg."""
        rays = np.asarray(rays, dtype=float).reshape(-1, 3)
        rho = np.hypot(rays[:, 0], rays[:, 1])
        theta = self.theta_d(np.arctan2(rho, rays[:, 2]))
        with np.errstate(divide="ignore", invalid="ignore"):
            su = np.where(rho > 0.0, self.fx * theta / rho, 0.0)
            sv = su if self.fx == self.fy else np.where(rho > 0.0, self.fy * theta / rho, 0.0)
        return np.column_stack([self.cx + su * rays[:, 0], self.cy + sv * rays[:, 1]])

    def lift(self, pixels: np.ndarray) -> np.ndarray:
        """(N, 2) pixels -> (N, 3) unit camera-frame rays; valid beyond 90 deg."""
        pixels = np.asarray(pixels, dtype=float).reshape(-1, 2)
        du, dv = pixels[:, 0] - self.cx, pixels[:, 1] - self.cy
        if self.is_ideal:
            r = np.hypot(du, dv)
            theta = r / self.fx
            with np.errstate(divide="ignore", invalid="ignore"):
                s = np.where(r > 0.0, np.sin(theta) / r, 0.0)
            return np.column_stack([s * du, s * dv, np.cos(theta)])
        x, y = du / self.fx, dv / self.fy
        rho = np.hypot(x, y)
        theta = self._theta_of(rho)
        with np.errstate(divide="ignore", invalid="ignore"):
            s = np.where(rho > 0.0, np.sin(theta) / rho, 1.0)
        return np.column_stack([s * x, s * y, np.cos(theta)])

    def normalized_radius(self, pixels: np.ndarray) -> np.ndarray:
        """theta_d of each (N, 2) pixel: hypot((u - cx)/fx, (v - cy)/fy)."""
        pixels = np.asarray(pixels, dtype=float).reshape(-1, 2)
        return np.hypot((pixels[:, 0] - self.cx) / self.fx, (pixels[:, 1] - self.cy) / self.fy)

    def in_circle(self, pixels: np.ndarray, margin_px: float = 0.0) -> np.ndarray:
        """True for pixels inside the image circle (theta <= fov/2), at least margin_px from its
        rim when margin_px > 0 (measured along the smaller focal length: a lower bound)."""
        pixels = np.asarray(pixels, dtype=float).reshape(-1, 2)
        if self.is_ideal:
            r = np.hypot(pixels[:, 0] - self.cx, pixels[:, 1] - self.cy)
            radius = self.circle_radius_px
            return r <= radius if margin_px <= 0.0 else r < radius - margin_px
        rho = self.normalized_radius(pixels)
        return rho <= self.rho_max if margin_px <= 0.0 else rho < self.rho_max - margin_px / self.f_min

    def camera_info_fields(self) -> dict:
        """width, height, distortion_model, d, k, r, p as sensor_msgs/CameraInfo wants them."""
        fx, fy, cx, cy = self.fx, self.fy, self.cx, self.cy
        return {
            "width": self.width,
            "height": self.height,
            "distortion_model": "equidistant",
            "d": [float(v) for v in self.d],
            "k": [fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0],
            "r": [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            "p": [fx, 0.0, cx, 0.0, 0.0, fy, cy, 0.0, 0.0, 0.0, 1.0, 0.0],
        }

    def calibration_yaml(self, camera_name: str = "fisheye") -> dict:
        """The camera_calibration_parsers YAML layout of this model (`from_calibration` reads it back)."""
        info = self.camera_info_fields()

        def matrix(rows: int, cols: int, data: list[float]) -> dict:
            return {"rows": rows, "cols": cols, "data": [float(v) for v in data]}

        return {
            "image_width": self.width,
            "image_height": self.height,
            "camera_name": camera_name,
            "camera_matrix": matrix(3, 3, info["k"]),
            "distortion_model": info["distortion_model"],
            "distortion_coefficients": matrix(1, 4, info["d"]),
            "rectification_matrix": matrix(3, 3, info["r"]),
            "projection_matrix": matrix(3, 4, info["p"]),
        }
