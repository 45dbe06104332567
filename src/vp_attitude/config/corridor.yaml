# Defaults of the corridor pose's parameters (vp_attitude_node, prefix "corridor.";
# meaning: vp_attitude/corridor.py CorridorParams and the package README).
vp_attitude_node:
  ros__parameters:
    corridor:
      min_depression_deg: 2.0   # a line (or line end) closer than this to the horizon is not placed, degrees
      min_length_m: 1.0         # a junction's inliers span at least this along the line (floor tiles: 0.5 m), metres
      near_m: 3.0               # a side junction's inliers come within this of the camera along the corridor, metres
      line_sigma_deg: 0.15      # angular noise of a projection plane's normal, for the variances, degrees
      side_gate_m: 0.08         # a side junction agrees with the previous frames within this (the odometry drifts a few cm between frames), metres
      end_gate_ratio: 0.05      # an end-wall junction agrees with the previous frames within this share of its distance
      end_margin_m: 0.3         # a side junction ending this far before the end wall leaves an opening, metres
