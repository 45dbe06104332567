# UZH-FPV drone racing dataset, indoor forward, left camera (Snapdragon Flight, 640x480;
# J. Delmerico et al., ICRA 2019): its Kalibr pinhole-equi calibration, as republished by
# OpenVINS (rpng/open_vins, config/uzhfpv_indoor/kalibr_imucam_chain.yaml, cam0).
# Field of view: the image's corners (no image circle inside the sensor).
image_width: 640
image_height: 480
camera_name: uzhfpv_cam0
camera_matrix:
  rows: 3
  cols: 3
  data: [278.66723066149086, 0.0, 319.75221200593535, 0.0, 278.48991409740296, 241.96858910358173, 0.0, 0.0, 1.0]
distortion_model: equidistant
distortion_coefficients:
  rows: 1
  cols: 4
  data: [-0.013721808247486035, 0.020727425669427896, -0.012786476702685545, 0.0025242267320687625]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [278.66723066149086, 0.0, 319.75221200593535, 0.0, 0.0, 278.48991409740296, 241.96858910358173, 0.0, 0.0, 0.0, 1.0, 0.0]
