"""A render through a real lens (one remap of POV-Ray's exact equidistant fisheye): markers at
known rays land where the lens's CameraInfo model projects them (< 0.5 px), beyond 90 deg too."""
import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation
from test_projection import _centroids, _render_markers

from fisheye_camera.lenses import load_lens
from fisheye_render.lens_warp import LensWarp, source_model


def _rays(max_deg: float) -> np.ndarray:
    rays = [[0.0, 0.0, 1.0]]
    for theta_deg in np.linspace(12.0, max_deg, 6):
        for k in range(8):   # beyond 50 deg at multiples of 45 deg: the corners among them
            theta, phi = math.radians(theta_deg), 2 * math.pi * (k + 0.5 * (theta_deg > 50)) / 8 + math.pi / 8
            rays.append([math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta)])
    return np.array(rays)


@pytest.mark.parametrize("name, max_deg", [("t265", 79.0), ("tumvi", 93.0)])
def test_warped_markers_land_where_the_lens_model_says(tmp_path, name, max_deg):
    lens = load_lens(name)
    warp = LensWarp(lens, source_model(lens))
    rays = _rays(max_deg)
    px = lens.model.project(rays)
    rays = rays[(px.min(axis=1) > 8) & (px[:, 0] < lens.model.width - 8) & (px[:, 1] < lens.model.height - 8)]
    assert (np.degrees(np.arccos(rays[:, 2])) > 90.0).sum() >= (4 if max_deg > 90 else 0)
    R_world_base = Rotation.from_euler("xyz", [4.0, -7.0, 33.0], degrees=True).as_matrix()
    source = _render_markers(tmp_path, warp.source, R_world_base, np.array([3.0, 0.4, 1.5]), rays)
    image = warp.apply(source)
    assert image.shape == (lens.model.height, lens.model.width)
    found = _centroids(image)
    expected = lens.model.project(rays)
    assert len(found) == len(rays)
    err = np.linalg.norm(found[:, None, :] - expected[None], axis=-1).min(axis=0)
    assert err.max() < 0.5, f"max marker error {err.max():.3f} px"


def test_the_source_render_magnifies_no_lens_pixel():
    for name in ("t265", "tumvi", "uzhfpv"):
        lens = load_lens(name)
        src = source_model(lens)
        theta = np.radians(np.linspace(0.5, lens.field_deg / 2.0, 400))
        m = lens.model
        radial = max(m.fx, m.fy) * m.theta_d_slope(theta)
        tangential = max(m.fx, m.fy) * m.theta_d(theta) / theta
        assert (src.f >= radial - 1e-9).all() and (src.f >= tangential - 1e-9).all()
        assert src.f < 1.15 * radial.max()
        assert src.fov_rad == pytest.approx(math.radians(lens.field_deg), rel=1e-9)
    t265 = load_lens("t265")
    warp = LensWarp(t265, source_model(t265))
    assert not warp.inside[0, 0] and warp.inside[400, 424]
    assert np.degrees(warp.theta[warp.inside].max()) <= 81.5 + 1e-4
