# TUM VI dataset, cam0, 512x512 (D. Schubert et al., "The TUM VI Benchmark for Evaluating
# Visual-Inertial Odometry", IROS 2018): its Kalibr pinhole-equi calibration, as republished by
# OpenVINS (rpng/open_vins, config/tum_vi/kalibr_imucam_chain.yaml, cam0).
# Field of view: 190 deg across the image circle (about 195 deg quoted for the lens).
image_width: 512
image_height: 512
camera_name: tumvi_cam0
camera_matrix:
  rows: 3
  cols: 3
  data: [190.97847715128717, 0.0, 254.93170605935475, 0.0, 190.9733070521226, 256.8974428996504, 0.0, 0.0, 1.0]
distortion_model: equidistant
distortion_coefficients:
  rows: 1
  cols: 4
  data: [0.0034823894022493434, 0.0007150348452162257, -0.0020532361418706202, 0.00020293673591811182]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [190.97847715128717, 0.0, 254.93170605935475, 0.0, 0.0, 190.9733070521226, 256.8974428996504, 0.0, 0.0, 0.0, 1.0, 0.0]
field_of_view_deg: 190.0
