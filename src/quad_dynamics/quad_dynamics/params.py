"""Vehicle parameters (Corke's mdl_quadrotor, Annex A), controller gain sets (Annex C) and the
navigation profiles (sensor errors and filter gains).

Every value lives only in config/quadrotor.yaml (installed to the package's share directory):
these dataclasses name and type the fields, the loaders read them. SI units.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields
from pathlib import Path

from fisheye_camera.share import read_yaml, share_dir

PACKAGE = "quad_dynamics"
NODE_NAME = "dynamics_node"
DEFAULT_VEHICLE_FILE = "quadrotor.yaml"
NAVIGATIONS = ("inertial", "fused")
"""dynamics_node's ``navigation`` values: the profile's own filters, or the fused ESKF (fusion.py)."""


@dataclass(frozen=True)
class VehicleParams:
    """mdl_quadrotor: airframe, rotors and saturation (meaning and units: config/quadrotor.yaml)."""

    g: float
    rho: float
    M: float
    Jxx: float
    Jyy: float
    Jzz: float
    h: float
    d: float
    nb: int
    r: float
    c: float
    Ct: float
    e: float
    Mb: float
    Mc: float
    ec: float
    theta_tip_deg: float
    theta_root_deg: float
    a: float
    omega_min: float
    omega_max: float
    motor_time_constant: float
    flapping: bool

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
class WhiteNoise:
    """Profile model 'white': the true state plus Gaussian noise (the seed's Fig. 4.3), sigmas."""

    position_m: float
    attitude_rad: float
    velocity_mps: float
    rate_radps: float


@dataclass(frozen=True)
class InertialSensors:
    """Profile model 'inertial': IMU, optical-flow and rangefinder errors (units in the YAML)."""

    gyro_noise_density: float
    gyro_bias_walk: float
    gyro_turn_on_bias: float
    accel_noise_density: float
    accel_turn_on_bias: float
    flow_noise_density: float
    flow_scale_error: float
    flow_bias: float
    range_noise_density: float


@dataclass(frozen=True)
class FilterGains:
    """Gains of the navigation filter (navigation.py; units in the YAML)."""

    attitude_kp: float
    attitude_ki: float
    velocity_aiding: float
    velocity_bandwidth: float
    height_bandwidth: float


@dataclass(frozen=True)
class FusionSettings:
    """Settings of the fused navigation's ESKF (fusion.py; units in the YAML): what the sensors'
    datasheet does not give."""

    accel_bias_walk: float
    flow_scale_walk: float
    flow_bias_walk: float
    initial_position_m: float
    initial_velocity_mps: float
    initial_yaw_rad: float
    vision_attitude_scale: float
    vision_tilt_scale: float
    vision_corridor_scale: float
    vision_end_wall_scale: float
    gate_chi2: list[float]
    end_wall_reset_sightings: int
    end_wall_missed_sightings: int
    end_wall_sure_m: list[float]
    history_s: float


def resolve_config(path_or_name: str) -> Path:
    """A bare file name resolves to the package's installed config dir; anything else is a path."""
    p = Path(path_or_name)
    if p.parent == Path(".") and not p.exists():
        return share_dir(PACKAGE) / "config" / p.name
    return p


def _read(path_or_name: str) -> dict:
    path = resolve_config(path_or_name)
    data = read_yaml(path, "vehicle file")
    if not isinstance(data, dict):
        raise ValueError(f"{path}: expected a mapping")
    return data


def _build(cls, data: dict, where: str):
    names = {f.name for f in fields(cls)}
    if set(data) != names:
        raise ValueError(f"{where}: unknown keys {sorted(set(data) - names)}, missing {sorted(names - set(data))}")
    return cls(**data)


def _section(path_or_name: str, section: str, name: str) -> dict:
    sets = _read(path_or_name).get(section, {})
    if name not in sets:
        raise ValueError(f"{path_or_name}: no {section} entry {name!r} (have {sorted(sets)})")
    return dict(sets[name])


def node_defaults() -> dict:
    """dynamics_node's parameter defaults (config/dynamics_node.yaml), for the core's CLIs."""
    return _read(f"{NODE_NAME}.yaml")[NODE_NAME]["ros__parameters"]


def load_vehicle(path_or_name: str = DEFAULT_VEHICLE_FILE) -> VehicleParams:
    """VehicleParams from the ``vehicle`` section of a YAML file."""
    return _build(VehicleParams, _read(path_or_name).get("vehicle", {}), f"{path_or_name}: vehicle")


def load_gains(name: str, path_or_name: str = DEFAULT_VEHICLE_FILE) -> GainSet:
    """GainSet ``name`` ('original' or 'improved') from the ``gains`` section of a YAML file."""
    return _build(GainSet, _section(path_or_name, "gains", name), f"{path_or_name}: gains.{name}")


def load_profile(name: str, path_or_name: str = DEFAULT_VEHICLE_FILE) -> WhiteNoise | InertialSensors:
    """Noise profile ``name`` ('ideal', 'mems', 'degraded') from ``noise_profiles``."""
    data = _section(path_or_name, "noise_profiles", name)
    model = data.pop("model", None)
    classes = {"white": WhiteNoise, "inertial": InertialSensors}
    if model not in classes:
        raise ValueError(f"{path_or_name}: noise_profiles.{name}.model must be one of {sorted(classes)}")
    return _build(classes[model], data, f"{path_or_name}: noise_profiles.{name}")


def load_filter(path_or_name: str = DEFAULT_VEHICLE_FILE) -> FilterGains:
    """FilterGains from the ``navigation_filter`` section of a YAML file."""
    return _build(FilterGains, _read(path_or_name).get("navigation_filter", {}), f"{path_or_name}: navigation_filter")


def load_fusion(path_or_name: str = DEFAULT_VEHICLE_FILE) -> FusionSettings:
    """FusionSettings from the ``fused_filter`` section of a YAML file."""
    return _build(FusionSettings, _read(path_or_name).get("fused_filter", {}), f"{path_or_name}: fused_filter")
