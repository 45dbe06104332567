# Intel RealSense T265, left fisheye (fisheye1), 848x800: a Kalibr pinhole-equi calibration
# published with OpenVINS (rpng/open_vins, config/rs_t265/kalibr_imucam_chain.yaml, cam0).
# Field of view: 163 deg across the image circle (Intel RealSense T265 datasheet, "FOV 163 +- 5 deg").
image_width: 848
image_height: 800
camera_name: t265_fisheye1
camera_matrix:
  rows: 3
  cols: 3
  data: [282.019963259348, 0.0, 415.9558137753508, 0.0, 280.7145153126385, 396.6613771975339, 0.0, 0.0, 1.0]
distortion_model: equidistant
distortion_coefficients:
  rows: 1
  cols: 4
  data: [-0.003269003229949738, 0.05405258144204682, -0.05159409563898941, 0.010749180190267004]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [282.019963259348, 0.0, 415.9558137753508, 0.0, 0.0, 280.7145153126385, 396.6613771975339, 0.0, 0.0, 0.0, 1.0, 0.0]
field_of_view_deg: 163.0
