# Defaults of every vp_attitude_node parameter (also VpParams' defaults).
# All thresholds can be changed at run time with `ros2 param set`.
vp_attitude_node:
  ros__parameters:
    # 1. Edges (Canny on the grey image, inside the image circle).
    blur_kernel: 3                   # Gaussian blur before Canny, odd pixels (0 or 1: none)
    canny_low: 10.0                  # Canny hysteresis thresholds (L2 gradient)
    canny_high: 25.0
    canny_reference_level: 200.0     # thresholds hold at this 99th-percentile grey; darker images scale them down
    rim_margin_px: 8.0               # edges closer than this to the image circle's rim are dropped
    junction_angle_deg: 30.0         # an edge pixel next to one oriented this differently is a junction: cut
    min_component_pixels: 20         # smallest connected edge component kept
    # 2. Line projections (great circles) per component, sequential RANSAC on point pairs.
    plane_hypotheses: 16             # point-pair hypotheses per component and plane
    plane_score_points: 48           # points per component on which hypotheses are scored
    plane_inlier_deg: 0.35           # inlier: angular distance of a ray to the great circle
    gradient_tolerance_deg: 25.0     # inlier: edge gradient consistent with the great circle
    min_pair_separation_deg: 2.0     # point pairs closer than this give no hypothesis
    max_planes_per_component: 4
    min_plane_pixels: 20             # support of a kept plane
    min_plane_length_deg: 3.0        # angular length of a kept plane
    # 3. Vanishing directions from the plane normals (eq. 3.1-3.3).
    method: triads                   # triads: best orthogonal triad of several RANSAC directions; sequential: the seed's
    vp_threshold: 0.1                # inlier: |n . v| < threshold (the seed: 0.1-0.22)
    vp_confidence: 0.999             # p in eq. 3.3
    vp_inlier_ratio: 0.2             # w in eq. 3.3 (assumed share of inliers)
    vp_max_iterations: 2000
    min_normal_separation_deg: 3.0   # near-parallel normal pairs are discarded (eq. 3.1)
    triad_candidates: 5              # triads: directions taken by sequential RANSAC, each removing its voters
    refine_threshold: 0.02           # inlier |n . v| for the joint least-squares refit
    # 5. Acceptance.
    min_planes_per_direction: 3      # on each of the two best-supported directions
    max_orthogonality_error_deg: 5.0 # refits of the two best-supported directions vs 90 deg (if both have 2 x min planes)
    max_fit_rms_deg: 0.6             # RMS of asin(n . v) over the refit's inliers, under the refit's weights
    attitude_sigma_floor_px: 0.5     # added in quadrature to the refit's sigma per axis, in pixels at the centre (1/f rad each)
    gate_chi2: 16.27                 # jump gate: squared Mahalanobis distance to the prediction (3 dof, p = 0.999)
    default_prior_sigma_deg: 2.0     # per-axis sigma of /odom's attitude when it declares no covariance, or of no /odom
    reinit_after_rejections: 5       # consecutive rejections after which the prediction restarts from /odom
    min_image_level: 8               # an image whose brightest pixel is darker is "black"
    mount_rpy_deg: [180.0, 0.0, -90.0]  # camera mount R_base_cam, extrinsic xyz (the contract's, INTERFACES.md "Frames")
    seed: 0                          # RNG seed (per frame: seed and stamp), for determinism
