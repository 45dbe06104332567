"""Vehicle parameters (Corke's mdl_quadrotor, Annex A) and controller gain sets (Annex C).

Plain dataclasses loadable from YAML (config/quadrotor.yaml). SI units.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path

import yaml

CONFIG_DIR = Path(__file__).resolve().parent.parent / "config"
DEFAULT_VEHICLE_FILE = "quadrotor.yaml"


@dataclass(frozen=True)
class VehicleParams:
    """mdl_quadrotor: airframe, rotors and saturation (units in config/quadrotor.yaml)."""

    g: float = 9.81
    rho: float = 1.184
    M: float = 4.0
    Jxx: float = 0.082
    Jyy: float = 0.082
    Jzz: float = 0.149
    h: float = -0.007
    d: float = 0.315
    nb: int = 2
    r: float = 0.165
    c: float = 0.018
    Ct: float = 0.0048
    e: float = 0.0
    Mb: float = 0.005
    Mc: float = 0.010
    ec: float = 0.004
    theta_tip_deg: float = 6.8
    theta_root_deg: float = 14.6
    a: float = 5.5
    omega_min: float = 5.0
    omega_max: float = 1000.0
    motor_time_constant: float = 0.0
    flapping: bool = False

    @property
    def Cq(self) -> float:
        """Non-dimensional torque coefficient, Cq = Ct sqrt(Ct / 2)."""
        return self.Ct * math.sqrt(self.Ct / 2.0)

    @property
    def A(self) -> float:
        """Rotor disc area pi r^2, m^2."""
        return math.pi * self.r**2

    @property
    def b(self) -> float:
        """Thrust constant c_T = Ct rho A r^2 (eq. A.1): T = b w^2, N s^2."""
        return self.Ct * self.rho * self.A * self.r**2

    @property
    def k(self) -> float:
        """Drag-torque constant c_Q = Cq rho A r^3 (eq. A.2): Q = k w^2, N m s^2."""
        return self.Cq * self.rho * self.A * self.r**3

    @property
    def omega0(self) -> float:
        """Hover rotor speed sqrt(M g / (4 b)) (eq. C.4), rad/s."""
        return math.sqrt(self.M * self.g / (4.0 * self.b))

    @property
    def theta0(self) -> float:
        """Blade root angle, rad."""
        return math.radians(self.theta_root_deg)

    @property
    def theta1(self) -> float:
        """Blade twist angle (tip minus root), rad."""
        return math.radians(self.theta_tip_deg - self.theta_root_deg)

    @property
    def gamma(self) -> float:
        """Lock number rho a c r^4 / (Ib + Ic) of the flapping model."""
        ib = self.Mb * (self.r - self.ec) ** 2 / 4.0
        ic = self.Mc * self.ec**2 / 4.0
        return self.rho * self.a * self.c * self.r**4 / (ib + ic)


@dataclass(frozen=True)
class GainSet:
    """Cascaded PD gains of sl_quadrotor (eqs. C.3, C.5, C.7), ENU signs.

    P_z, P_yaw, P_att: rotor-speed rad/s per metre / per rad; P_xy: tilt rad per metre;
    D_*: derivative times in seconds; tilt_max: bound on the pitch and roll demands, rad.
    """

    P_z: float
    D_z: float
    P_yaw: float
    D_yaw: float
    P_xy: float
    D_xy: float
    P_att: float
    D_att: float
    tilt_max: float


@dataclass(frozen=True)
class NoiseParams:
    """Standard deviations of the Gaussian measurement noise (seed Fig. 4.3)."""

    position: float = 0.0   # m
    attitude: float = 0.0   # rad (each Euler angle)
    velocity: float = 0.0   # m/s
    rate: float = 0.0       # rad/s (each body rate)

    @property
    def enabled(self) -> bool:
        return any(s > 0.0 for s in (self.position, self.attitude, self.velocity, self.rate))


def resolve_config(path_or_name: str) -> Path:
    """A bare file name resolves to the package's config dir; anything else is a path."""
    p = Path(path_or_name)
    if p.parent == Path(".") and not p.exists():
        try:
            from ament_index_python.packages import get_package_share_directory

            share = Path(get_package_share_directory("quad_dynamics")) / "config" / p.name
            if share.exists():
                return share
        except (ImportError, LookupError, OSError):
            pass
        return CONFIG_DIR / p.name
    return p


def _read(path_or_name: str) -> dict:
    path = resolve_config(path_or_name)
    try:
        data = yaml.safe_load(path.read_text())
    except OSError as exc:
        raise ValueError(f"cannot read vehicle file {path}: {exc}") from exc
    if not isinstance(data, dict):
        raise ValueError(f"{path}: expected a mapping")
    return data


def _build(cls, data: dict, where: str):
    names = {f.name for f in fields(cls)}
    unknown = set(data) - names
    if unknown:
        raise ValueError(f"{where}: unknown keys {sorted(unknown)}")
    return cls(**data)


def load_vehicle(path_or_name: str = DEFAULT_VEHICLE_FILE) -> VehicleParams:
    """VehicleParams from the ``vehicle`` section of a YAML file."""
    return _build(VehicleParams, _read(path_or_name).get("vehicle", {}), f"{path_or_name}: vehicle")


def load_gains(name: str, path_or_name: str = DEFAULT_VEHICLE_FILE) -> GainSet:
    """GainSet ``name`` ('original' or 'improved') from the ``gains`` section of a YAML file."""
    sets = _read(path_or_name).get("gains", {})
    if name not in sets:
        raise ValueError(f"{path_or_name}: no gain set {name!r} (have {sorted(sets)})")
    return _build(GainSet, sets[name], f"{path_or_name}: gains.{name}")
