"""Markers at known world points land where the CameraInfo model puts them (< 0.5 px),
across the whole image circle including rays beyond 90 deg; this also measures
POV-Ray's principal point ((W-1)/2, (H-1)/2)."""
import math
import subprocess

import cv2
import numpy as np
from scipy.spatial.transform import Rotation

from fisheye_camera.camera import FisheyeModel
from fisheye_camera.mount import R_world_cam, p_world_cam
from fisheye_render.sdl import camera_sdl, pov

MARKER_DISTANCE = 2.0
MARKER_ANGLE = math.radians(0.9)


def _marker_rays() -> np.ndarray:
    rays = [[0.0, 0.0, 1.0]]
    for theta_deg in (15.0, 35.0, 55.0, 75.0, 88.0, 91.0):
        for k in range(8):
            theta, phi = math.radians(theta_deg), 2 * math.pi * (k + 0.5 * (theta_deg > 50)) / 8
            rays.append([math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta)])
    return np.array(rays)


def _render_markers(tmp_path, model, R_world_base, p_world_base, rays) -> np.ndarray:
    R_wc = R_world_cam(R_world_base)
    points = p_world_cam(R_world_base, p_world_base) + MARKER_DISTANCE * rays @ R_wc.T
    radius = MARKER_DISTANCE * math.tan(MARKER_ANGLE)
    spheres = "".join(
        f"sphere {{ {pov(p)}, {radius:.6f} pigment {{ rgb 1 }} finish {{ ambient 0 diffuse 0 emission 1 }} }}\n"
        for p in points
    )
    sdl = "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\nbackground { rgb 0 }\n" + spheres
    (tmp_path / "markers.pov").write_text(sdl + camera_sdl(model, R_world_base, p_world_base))
    subprocess.run(
        ["povray", "-D", "+A0.0", "+R4", f"+W{model.width}", f"+H{model.height}", "File_Gamma=1.0",
         "+Omarkers.png", "markers.pov"],
        cwd=tmp_path, check=True, capture_output=True, timeout=60,
    )
    return cv2.imread(str(tmp_path / "markers.png"), cv2.IMREAD_GRAYSCALE)


def _centroids(gray: np.ndarray) -> np.ndarray:
    n, labels = cv2.connectedComponents((gray > 8).astype(np.uint8))
    v, u = np.mgrid[0:gray.shape[0], 0:gray.shape[1]]
    w = gray.astype(float)
    out = []
    for i in range(1, n):
        m = labels == i
        out.append([(u[m] * w[m]).sum() / w[m].sum(), (v[m] * w[m]).sum() / w[m].sum()])
    return np.array(out)


def test_markers_match_camera_info_within_half_a_pixel(tmp_path):
    model = FisheyeModel.default(640, 480, 185.0)
    rays = _marker_rays()
    R_world_base = Rotation.from_euler("xyz", [4.0, -7.0, 33.0], degrees=True).as_matrix()
    gray = _render_markers(tmp_path, model, R_world_base, np.array([3.0, 0.4, 1.5]), rays)
    found = _centroids(gray)
    expected = model.project(rays)
    assert len(found) == len(rays)
    err = np.linalg.norm(found[:, None, :] - expected[None], axis=-1).min(axis=0)
    beyond_90 = np.degrees(np.arccos(rays[:, 2])) > 90.0
    assert beyond_90.sum() == 8
    assert err.max() < 0.5, f"max marker error {err.max():.3f} px"
    assert err[beyond_90].max() < 0.5
    centred = FisheyeModel.ideal(model.width, model.height, model.f, model.width / 2.0, model.height / 2.0)
    err_centred = np.linalg.norm(found[:, None, :] - centred.project(rays)[None], axis=-1).min(axis=0)
    assert err_centred.max() > 0.5, "POV-Ray's centre is ((W-1)/2, (H-1)/2), not (W/2, H/2)"
