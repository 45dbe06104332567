"""The estimator core: one fisheye image -> R_cam_world, with acceptance (seed §3).

`estimate_attitude` runs the stages in order (edges, great circles, vanishing
directions, ordering, joint refit) and judges the evidence: support, orthogonality,
fit, and the jump gate against the prediction (seed §3.2).
Pure NumPy/OpenCV, no ROS: the node, the `estimate` CLI and tuning tools call it.
"""
from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass, field

import cv2
import numpy as np

from fisheye_camera.camera import FisheyeModel

from .edges import detect_edges, to_gray
from .great_circles import extract_planes
from .params import VpParams
from .prediction import Prior
from .rotation import order_rotation, rotation_angle_deg
from .triads import best_triad
from .uncertainty import camera_to_world, isotropic, mahalanobis2, refit_covariance
from .vanishing import refine_rotation, refit_direction, three_directions

REJECT_REASONS: tuple[str, ...] = (
    "size_mismatch",
    "black_image",
    "few_planes",
    "no_directions",
    "weak_directions",
    "not_orthogonal",
    "poor_fit",
    "jump",
)
"""Every reason estimate_attitude can reject a frame for."""

AXIS_COLOURS_RGB: np.ndarray = np.array([[255, 40, 40], [40, 230, 40], [60, 120, 255], [150, 150, 150]], np.uint8)
"""Debug colours: world x (red), y (green), z (blue), unassigned (grey), as the seed's Fig. 3.4."""


@dataclass(frozen=True)
class VpResult:
    """Outcome of one frame. R_cam_world is set whenever a rotation was computed.

    For an accepted frame, `plane_normals` (N, 3) are the line projections' plane normals in
    the camera frame (sign arbitrary), `plane_labels` (N,) the world axis each is orthogonal
    to (0/1/2 = world x/y/z, -1 unassigned), `R_cam_world` the estimate and `cov_cam` its
    covariance about the camera's axes (rad^2, uncertainty.refit_covariance).
    """

    accepted: bool
    reason: str                                   # "accepted" or one of REJECT_REASONS
    R_cam_world: np.ndarray | None = None
    cov_cam: np.ndarray | None = None
    planes: int = 0
    planes_per_direction: tuple[int, int, int] = (0, 0, 0)  # world x, y, z
    plane_normals: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    plane_labels: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  # 0/1/2 world axis, -1
    plane_support: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  # (N,) inlier pixels
    plane_length_deg: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (N,) angular length of the arc
    edge_pixels: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), np.int32))  # (N, 2) u, v
    edge_plane: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  # (N,) plane or -1
    fit_rms_deg: float = math.nan
    orthogonality_deg: float = math.nan
    jump_deg: float = math.nan
    jump_chi2: float = math.nan                   # squared Mahalanobis distance to the prediction
    pixel_deg: float = 0.0                        # angle of one pixel at the image centre (1/f)
    ms: float = 0.0

    def as_prior(self) -> Prior | None:
        """The accepted estimate with its covariance about the world's axes (None if rejected)."""
        if not self.accepted:
            return None
        return Prior(self.R_cam_world, camera_to_world(self.cov_cam, self.R_cam_world))


def frame_rng(seed: int, stamp_ns: int) -> np.random.Generator:
    """Deterministic generator for one frame (same seed and stamp, same result)."""
    return np.random.default_rng([int(seed) & 0xFFFFFFFF, int(stamp_ns) & 0xFFFFFFFFFFFFFFFF])


PLANE_STAGE_FIELDS: frozenset[str] = frozenset({
    "blur_kernel", "canny_low", "canny_high", "canny_reference_level", "rim_margin_px", "min_component_pixels",
    "junction_angle_deg",
    "plane_hypotheses", "plane_score_points", "plane_inlier_deg", "gradient_tolerance_deg",
    "min_pair_separation_deg", "max_planes_per_component", "min_plane_pixels", "min_plane_length_deg",
    "min_image_level", "seed",
})
"""The VpParams fields `line_planes` depends on; the others only act in `attitude_from_planes`."""


def estimate_attitude(
    image: np.ndarray,
    model: FisheyeModel,
    R_cam_world_prior: np.ndarray,
    params: VpParams,
    rng: np.random.Generator,
    prior_cov: np.ndarray | None = None,
) -> VpResult:
    """R_cam_world of one grey or RGB fisheye image, labelled after the prior, gated by the
    prior's covariance (world axes, rad^2; None: `default_prior_sigma_deg` per axis)."""
    evidence = line_planes(image, model, params, rng)
    return attitude_from_planes(evidence, R_cam_world_prior, params, rng, prior_cov)


def line_planes(image: np.ndarray, model: FisheyeModel, params: VpParams, rng: np.random.Generator) -> VpResult:
    """Edges and projection planes (seed §3.1): the part independent of the prior and of the
    vanishing-point thresholds, so a tuner can compute it once per frame. The thresholds are
    scaled to the image's focal length (`VpParams.at_focal`) here and in `attitude_from_planes`. Reason
    "size_mismatch" / "black_image", or "planes" for evidence `attitude_from_planes` goes on with."""
    t0 = time.perf_counter()
    params = params.at_focal(model.f)
    gray = to_gray(image)
    if gray.shape != (model.height, model.width):
        return VpResult(accepted=False, reason="size_mismatch", ms=1e3 * (time.perf_counter() - t0))
    if int(gray.max()) < params.min_image_level:
        return VpResult(accepted=False, reason="black_image", ms=1e3 * (time.perf_counter() - t0))
    edges = detect_edges(gray, model, params)
    planes = extract_planes(edges, params, rng)
    normals = planes.normals
    return VpResult(
        accepted=False,
        reason="planes",
        planes=len(normals),
        plane_normals=normals,
        plane_labels=np.full(len(normals), -1, np.int64),
        plane_support=planes.support,
        plane_length_deg=planes.length_deg,
        edge_pixels=edges.pixels,
        edge_plane=planes.point_plane,
        pixel_deg=math.degrees(1.0 / model.f),
        ms=1e3 * (time.perf_counter() - t0),
    )


def attitude_from_planes(
    evidence: VpResult,
    R_cam_world_prior: np.ndarray,
    params: VpParams,
    rng: np.random.Generator,
    prior_cov: np.ndarray | None = None,
) -> VpResult:
    """Vanishing directions, ordering, joint refit and acceptance (seed §3.2) on `line_planes`' output."""
    t0 = time.perf_counter()
    if evidence.reason != "planes":
        return evidence
    params = params.at_focal(1.0 / math.radians(evidence.pixel_deg))
    cov_prior = isotropic(params.default_prior_sigma_deg) if prior_cov is None else prior_cov

    def done(reason: str, **kw) -> VpResult:
        ms = evidence.ms + 1e3 * (time.perf_counter() - t0)
        return dataclasses.replace(evidence, accepted=reason == "accepted", reason=reason, ms=ms, **kw)

    normals = evidence.plane_normals
    if len(normals) < 2 * params.min_planes_per_direction:
        return done("few_planes")
    floor_deg = params.attitude_sigma_floor_px * evidence.pixel_deg
    R = _directions(normals, R_cam_world_prior, cov_prior + isotropic(floor_deg), params, rng)
    if R is None:
        return done("no_directions")
    R, _, _ = refine_rotation(normals, np.ones(len(normals)), R, params.vp_threshold, iterations=2)
    weights = refit_weights(evidence.plane_support, evidence.plane_length_deg)
    R, labels, weights = refine_rotation(normals, weights, R, params.refine_threshold)
    found = _fit_figures(normals, weights, labels, R, R_cam_world_prior, cov_prior, params, floor_deg)
    if sorted(found["planes_per_direction"])[1] < params.min_planes_per_direction:
        return done("weak_directions", **found)
    if found["orthogonality_deg"] > params.max_orthogonality_error_deg:
        return done("not_orthogonal", **found)
    if not found["fit_rms_deg"] <= params.max_fit_rms_deg or found["cov_cam"] is None:
        return done("poor_fit", **found)
    if not found["jump_chi2"] <= params.gate_chi2:
        return done("jump", **found)
    return done("accepted", **found)


def refit_weights(support: np.ndarray, length_deg: np.ndarray) -> np.ndarray:
    """Weights of the planes in the joint refit: support (pixels) times arc length (rad).

    A plane fitted to N pixels along an arc of length L has an offset error of variance
    ~ sigma^2 / N and a tilt about the arc's middle of variance ~ 12 sigma^2 / (N L^2); which of
    the two reaches n . v depends on where v lies on the circle. The seed's refit (§3.2 step 7)
    weighs every plane alike; of N, N L and N L^2, N L gave the lowest median and p99 error on the
    stress renders (0.10 / 0.07 / 0.07 deg median, 0.28 / 0.24 / 0.37 deg p99, against 0.15 / 0.42;
    offline, with the prior at the truth plus 7 deg, before the Cauchy reweighting)."""
    return support * np.radians(length_deg)


def _directions(
    normals: np.ndarray, R_prior: np.ndarray, cov_gate: np.ndarray, params: VpParams, rng: np.random.Generator
) -> np.ndarray | None:
    """R_cam_world seed from the vanishing directions: the best triad, or the seed's sequential scheme."""
    if params.method == "triads":
        return best_triad(normals, R_prior, cov_gate, params, rng)
    directions = three_directions(
        normals,
        params.vp_threshold,
        params.vp_confidence,
        params.vp_inlier_ratio,
        params.vp_max_iterations,
        params.min_normal_separation_deg,
        rng,
    )
    return None if directions is None else order_rotation(directions, R_prior)


def _fit_figures(
    normals: np.ndarray, weights: np.ndarray, labels: np.ndarray, R: np.ndarray, R_prior: np.ndarray,
    cov_prior: np.ndarray, params: VpParams, floor_deg: float,
) -> dict:
    """The refit's labels, support, residual, orthogonality, covariance and jump, as VpResult fields."""
    used = labels >= 0
    residual = np.einsum("ij,ij->i", normals[used], R[:, labels[used]].T)
    cov_cam = refit_covariance(normals, weights, labels, R, floor_deg)
    cov_jump = cov_prior + (isotropic(floor_deg) if cov_cam is None else camera_to_world(cov_cam, R))
    return dict(
        R_cam_world=R,
        cov_cam=cov_cam,
        plane_labels=labels,
        planes_per_direction=tuple(int(c) for c in np.bincount(labels[used], minlength=3)),
        fit_rms_deg=_weighted_rms_deg(np.arcsin(np.abs(residual)), weights[used]),
        orthogonality_deg=_orthogonality_error_deg(normals, labels, R, params.min_planes_per_direction),
        jump_deg=rotation_angle_deg(R, R_prior),
        jump_chi2=mahalanobis2(R, R_prior, cov_jump),
    )


def _weighted_rms_deg(angles: np.ndarray, weights: np.ndarray) -> float:
    """RMS of the angles (rad) under the refit's weights, in degrees (NaN without weight): the fit
    figure of the residuals the weighted refit minimises."""
    total = float(weights.sum())
    return math.degrees(math.sqrt(float(weights @ (angles * angles)) / total)) if total > 0.0 else math.nan


def _orthogonality_error_deg(normals: np.ndarray, labels: np.ndarray, R: np.ndarray, min_planes: int) -> float:
    """|angle - 90 deg| between independent SVD refits of the two best-supported directions, or NaN
    (not judged) unless both have at least 2 * min_planes planes: a refit from a few planes is too
    poorly conditioned to judge (the joint refit still uses them)."""
    counts = np.bincount(labels[labels >= 0], minlength=3)
    best = [j for j in np.argsort(-counts, kind="stable")[:2] if counts[j] >= 2 * max(2, min_planes)]
    if len(best) < 2:
        return math.nan
    a, b = (refit_direction(normals[labels == j]) for j in best)
    return abs(90.0 - math.degrees(math.acos(min(1.0, abs(float(a @ b))))))


def draw_debug(image: np.ndarray, model: FisheyeModel, result: VpResult) -> np.ndarray:
    """RGB debug image: line projections in the colour of their direction (seed Figs. 3.3/3.4).

    Pixels of planes assigned to world x/y/z are red/green/blue, of unassigned planes grey;
    the vanishing points of the estimate (both signs) are circled in their axis colour.
    """
    gray = to_gray(image)
    out = cv2.cvtColor((gray // 2).astype(np.uint8), cv2.COLOR_GRAY2RGB)
    on_plane = result.edge_plane >= 0
    if on_plane.any() and len(result.plane_labels):
        label = result.plane_labels[result.edge_plane[on_plane]]
        u, v = result.edge_pixels[on_plane, 0], result.edge_pixels[on_plane, 1]
        if out.shape[:2] == (model.height, model.width):
            out[v, u] = AXIS_COLOURS_RGB[np.where(label >= 0, label, 3)]
    if result.R_cam_world is not None:
        for j in range(3):
            for sign in (1.0, -1.0):
                ray = sign * result.R_cam_world[:, j]
                if math.acos(np.clip(ray[2], -1.0, 1.0)) <= model.fov_rad / 2.0:
                    u, v = model.project(ray[None, :])[0]
                    colour = tuple(int(c) for c in AXIS_COLOURS_RGB[j])
                    cv2.circle(out, (int(round(u)), int(round(v))), 7, colour, 2)
    return out
