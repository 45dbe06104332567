"""Unit tests of each estimator stage on synthetic data."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from fisheye_camera.camera import FisheyeModel
from fisheye_camera.lenses import load_lens
from vp_attitude.edges import EdgePixels, circle_box, cross, detect_edges, lit_rings, norm
from vp_attitude.great_circles import extract_planes
from vp_attitude.params import VpParams
from vp_attitude.rotation import order_rotation, rotation_angle_deg
from vp_attitude.vanishing import dominant_direction, ransac_iterations, refine_rotation, three_directions

PARAMS = VpParams.load()


def angle_deg(a: np.ndarray, b: np.ndarray) -> float:
    """Angle between two lines (sign ignored)."""
    return float(np.degrees(np.arccos(min(1.0, abs(a @ b) / np.linalg.norm(a) / np.linalg.norm(b)))))


def normals_of(v: np.ndarray, count: int, noise_deg: float, rng: np.random.Generator) -> np.ndarray:
    """Unit normals of planes containing direction v, tilted by Gaussian noise."""
    v = v / np.linalg.norm(v)
    a = np.cross(v, [0.3, 0.5, 0.8])
    a /= np.linalg.norm(a)
    b = np.cross(v, a)
    phi = rng.uniform(0, np.pi, count)
    n = np.cos(phi)[:, None] * a + np.sin(phi)[:, None] * b
    n += np.radians(noise_deg) * rng.standard_normal(count)[:, None] * v
    return n / np.linalg.norm(n, axis=1, keepdims=True)


def test_ransac_iterations_eq_3_3() -> None:
    assert ransac_iterations(0.99, 0.5) == 17  # log(0.01)/log(0.75) = 16.008
    assert ransac_iterations(0.999, 0.2) == 170
    assert ransac_iterations(0.99, 1.0) == 1


def test_dominant_direction_with_outliers() -> None:
    rng = np.random.default_rng(3)
    v_true = np.array([0.2, -0.9, 0.4])
    outliers = rng.standard_normal((40, 3))
    normals = np.vstack([normals_of(v_true, 30, 0.3, rng), outliers / np.linalg.norm(outliers, axis=1, keepdims=True)])
    v, inl = dominant_direction(normals, 0.1, 0.999, 0.3, 2000, 3.0, rng)
    assert angle_deg(v, v_true) < 1.0  # loose votes (seed threshold) bias the plain SVD refit
    assert inl[:30].all()
    assert inl[30:].sum() <= 10  # random normals within 0.1 of v by chance (~10 % expected)


def test_three_orthogonal_directions() -> None:
    rng = np.random.default_rng(4)
    R = Rotation.random(random_state=5).as_matrix()
    normals = np.vstack(
        [normals_of(R[:, 0], 40, 0.2, rng), normals_of(R[:, 1], 25, 0.2, rng), normals_of(R[:, 2], 8, 0.2, rng)]
    )
    normals = np.vstack([normals, Rotation.random(15, random_state=6).apply([0, 0, 1])])
    D = three_directions(normals, 0.1, 0.999, 0.2, 2000, 3.0, rng)
    assert D is not None
    errors = sorted(min(angle_deg(D[:, i], R[:, j]) for j in range(3)) for i in range(3))
    assert errors[-1] < 1.0
    R_est, labels, _ = refine_rotation(normals, np.ones(len(normals)), order_rotation(D, R), 0.02)
    assert rotation_angle_deg(R_est, R) < 0.1
    # a plane containing two axes (normal near the third) may take either label
    assert (labels[:73] == np.repeat([0, 1, 2], [40, 25, 8])).sum() >= 71
    assert (labels[73:] >= 0).sum() <= 3  # random normals within 0.02 of an axis by chance


@pytest.mark.parametrize("seed", range(6))
def test_weighted_refit_trusts_long_lines_and_discounts_a_heavy_outlier(seed: int) -> None:
    """Per axis 10 long lines (weight 50, 0.02 deg noise) and 30 short ones (weight 1, 0.5 deg), plus
    the heaviest plane (weight 200) 0.8 deg off world x, inside the 0.02 threshold."""
    rng = np.random.default_rng(seed)
    R = Rotation.random(random_state=seed + 10).as_matrix()
    parts, weights = [], []
    for j in range(3):
        parts += [normals_of(R[:, j], 10, 0.02, rng), normals_of(R[:, j], 30, 0.5, rng)]
        weights += [np.full(10, 50.0), np.ones(30)]
    off = normals_of(R[:, 0], 1, 0.0, rng) + np.radians(0.8) * R[:, 0]
    normals = np.vstack(parts + [off / np.linalg.norm(off)])
    weights = np.concatenate(weights + [[200.0]])
    start = Rotation.from_rotvec(np.radians([0.5, -0.4, 0.3])).as_matrix() @ R
    plain, _, _ = refine_rotation(normals, np.ones(len(normals)), start, 0.02)
    weighted, labels, used = refine_rotation(normals, weights, start, 0.02)
    assert labels[-1] >= 0 and used[-1] < 20.0  # labelled, but its Cauchy weight is cut by 10x or more
    assert rotation_angle_deg(weighted, R) < 0.04
    assert rotation_angle_deg(weighted, R) < 0.5 * rotation_angle_deg(plain, R)


def great_circle_edges(normals: list[np.ndarray], per_circle: int, noise_deg: float, rng) -> EdgePixels:
    """One edge component per listed group of great circles (arcs of 60 deg)."""
    rays, pnorm, comp = [], [], []
    for c, group in enumerate(normals):
        for n in group:
            n = n / np.linalg.norm(n)
            a = np.cross(n, [0.0, 0.0, 1.0])
            a /= np.linalg.norm(a)
            b = np.cross(n, a)
            phi = np.linspace(-0.5, 0.5, per_circle)
            p = np.cos(phi)[:, None] * a + np.sin(phi)[:, None] * b
            p += np.radians(noise_deg) * rng.standard_normal((per_circle, 3))
            rays.append(p / np.linalg.norm(p, axis=1, keepdims=True))
            pnorm.append(np.tile(n, (per_circle, 1)))
            comp.append(np.full(per_circle, c))
    comp = np.concatenate(comp)
    return EdgePixels(
        pixels=np.zeros((len(comp), 2), np.int32),
        rays=np.vstack(rays),
        pixel_normals=np.vstack(pnorm),
        component=comp,
        starts=np.concatenate([[0], np.cumsum(np.bincount(comp))]),
    )


def test_great_circle_with_noise() -> None:
    rng = np.random.default_rng(7)
    n_true = np.array([0.3, 0.4, 0.2])
    edges = great_circle_edges([[n_true]], 300, 0.1, rng)
    planes = extract_planes(edges, PARAMS, rng)
    assert len(planes.normals) == 1
    assert angle_deg(planes.normals[0], n_true) < 0.1
    assert planes.support[0] >= 290
    assert 55.0 < planes.length_deg[0] < 58.0  # 1 rad arc, as measured from its mean direction


def test_component_joining_two_lines_gives_two_planes() -> None:
    rng = np.random.default_rng(8)
    n1, n2 = np.array([1.0, 0.2, 0.1]), np.array([0.1, 1.0, -0.3])
    planes = extract_planes(great_circle_edges([[n1, n2]], 200, 0.05, rng), PARAMS, rng)
    assert len(planes.normals) == 2
    assert sorted(min(angle_deg(p, n) for p in planes.normals) for n in (n1, n2))[-1] < 0.1


def test_order_rotation_signed_permutation() -> None:
    rng = np.random.default_rng(9)
    for seed in range(20):
        R = Rotation.random(random_state=seed).as_matrix()
        D = R[:, rng.permutation(3)] * rng.choice([-1.0, 1.0], 3)
        axis = Rotation.random(random_state=seed + 100).apply([1, 0, 0])
        prior = Rotation.from_rotvec(np.radians(30.0) * axis).as_matrix() @ R
        out = order_rotation(D, prior)
        assert rotation_angle_deg(out, R) < 1e-9
        assert abs(np.linalg.det(out) - 1.0) < 1e-12


def test_order_and_sign_tracked_through_90_degree_turn() -> None:
    rng = np.random.default_rng(10)
    R_cam_base = np.array([[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]).T
    R_est = None
    for yaw in np.radians(np.arange(0.0, 91.0, 3.0)):
        R_true = R_cam_base @ Rotation.from_euler("ZYX", [yaw, 0.05, -0.04]).as_matrix().T
        prior = R_true if R_est is None else R_est
        D = R_true[:, rng.permutation(3)] * rng.choice([-1.0, 1.0], 3)
        R_est = order_rotation(D + 0.002 * rng.standard_normal((3, 3)), prior)
        assert rotation_angle_deg(R_est, R_true) < 0.5
    # after the left turn the camera sees world +x on its right (x_cam = -y_base = +x_world)
    assert R_est[0, 0] > 0.99


def test_rim_is_masked() -> None:
    model = FisheyeModel.default()
    v, u = np.mgrid[0 : model.height, 0 : model.width]
    img = np.where(np.hypot(u - model.cx, v - model.cy) < 240, 200, 0).astype(np.uint8)
    edges = detect_edges(img, model, PARAMS)
    assert len(edges.rays) == 0


def test_a_lens_field_ending_inside_the_image_circle_leaves_no_rim_edges() -> None:
    """A T265's field (163 deg) ends inside its image circle (169 deg): the black surround's rim
    is dropped with its margin, the scene's edges inside the field are kept."""
    model = load_lens("t265").model
    v, u = np.mgrid[0 : model.height, 0 : model.width]
    rays = model.lift(np.column_stack([u.ravel(), v.ravel()]).astype(float))
    theta = np.degrees(np.arccos(rays[:, 2])).reshape(u.shape)
    img = np.where(theta < 81.5, 150, 0).astype(np.uint8)
    img[380:420, 100:700] = 60   # a dark bar across the middle
    edges = detect_edges(img, model, PARAMS)
    found = np.degrees(np.arccos(edges.rays[:, 2]))
    assert len(found) > 1000 and found.max() < 79.5
    assert ((edges.pixels[:, 1] >= 377) & (edges.pixels[:, 1] <= 423)).mean() > 0.95
    whole = img.copy()
    whole[theta >= 81.5] = 150
    box = circle_box(model)
    level = PARAMS.min_image_level / 2
    assert lit_rings(whole[box], model, level) > lit_rings(img[box], model, level)


def test_edge_pixels_are_full_image_pixels_with_their_rays() -> None:
    """Only the image circle's box is processed, yet pixels are the full image's and rays their lifts."""
    model = FisheyeModel.default()
    v, u = np.mgrid[0 : model.height, 0 : model.width]
    img = np.where(np.hypot(u - model.cx, v - model.cy) < 240, 200, 0).astype(np.uint8)
    img[140:340, 118:124] = 40   # a dark bar near the box's left side (the box starts at u = 75)
    img[140:340, 500:506] = 40   # and one on the right
    edges = detect_edges(img, model, PARAMS)
    for lo, hi in ((115, 127), (497, 509)):
        on_bar = (edges.pixels[:, 0] >= lo) & (edges.pixels[:, 0] <= hi)
        assert on_bar.sum() >= 300  # both long sides of each bar, about 190 rows each
    assert np.all((edges.pixels[:, 0] >= 115) & (edges.pixels[:, 0] <= 509))
    np.testing.assert_allclose(edges.rays, model.lift(edges.pixels.astype(float)), atol=1e-6)


def test_cross_and_norm_match_numpy() -> None:
    rng = np.random.default_rng(3)
    a, b = rng.standard_normal((5, 1, 3)), rng.standard_normal((4, 3))
    np.testing.assert_array_equal(cross(a, b), np.cross(a, b))
    np.testing.assert_allclose(norm(a), np.linalg.norm(a, axis=-1), rtol=1e-15)


def test_params_reject_unknown_and_missing() -> None:
    with pytest.raises(ValueError, match="unknown"):
        VpParams.from_dict({"bogus": 1})
    p = PARAMS.replace(vp_threshold="0.15")
    assert p.vp_threshold == 0.15 and isinstance(p.min_plane_pixels, int)
