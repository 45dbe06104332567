"""render_frame CLI: one PNG and its CameraInfo in the camera_calibration_parsers layout."""

import cv2
import yaml

from fisheye_camera.camera import FisheyeModel
from fisheye_render.render_frame import main


def test_writes_the_image_and_its_camera_info(tmp_path):
    png, info = tmp_path / "out" / "f.png", tmp_path / "f.yaml"
    code = main(["--xyz", "2", "0", "1.5", "--rpy", "2", "-3", "10", "-o", str(png), "--camera-info", str(info),
                 "--scene", "test_turn", "--width", "160", "--height", "120"])
    assert code == 0
    image = cv2.imread(str(png), cv2.IMREAD_COLOR)
    assert image.shape == (120, 160, 3) and image[60, 80].sum() > 0 and image[0, 0].sum() == 0
    cal = yaml.safe_load(info.read_text())
    assert (cal["image_width"], cal["image_height"], cal["distortion_model"]) == (160, 120, "equidistant")
    assert cal["distortion_coefficients"] == {"rows": 1, "cols": 4, "data": [0.0] * 4}
    model = FisheyeModel.from_camera_info(160, 120, cal["camera_matrix"]["data"], "equidistant",
                                          cal["distortion_coefficients"]["data"])
    assert model == FisheyeModel.default(160, 120, 185.0)
    assert len(cal["projection_matrix"]["data"]) == 12 and len(cal["rectification_matrix"]["data"]) == 9


def test_bad_scene_is_a_clear_error(tmp_path, capsys):
    code = main(["--xyz", "0", "0", "1", "--rpy", "0", "0", "0", "-o", str(tmp_path / "f.png"),
                 "--camera-info", str(tmp_path / "f.yaml"), "--scene", str(tmp_path / "missing.yaml")])
    assert code == 2 and "scene file not found" in capsys.readouterr().err
    assert not (tmp_path / "f.png").exists()
