# Peter Corke's mdl_quadrotor (Robotics Toolbox) and the cascaded-PD gain sets of sl_quadrotor.
# SI units throughout. Read by quad_dynamics.params.load_vehicle / load_gains.
vehicle:
  g: 9.81          # gravity, m/s^2
  rho: 1.184       # air density, kg/m^3
  M: 4.0           # total mass, kg
  Jxx: 0.082       # inertia about body x, kg m^2
  Jyy: 0.082       # inertia about body y, kg m^2
  Jzz: 0.149       # inertia about body z, kg m^2
  h: -0.007        # rotor height w.r.t. the centre of mass, Corke's z-down sign (negative: above), m
  d: 0.315         # arm length (rotor hub distance from the centre), m
  nb: 2            # blades per rotor
  r: 0.165         # rotor radius, m
  c: 0.018         # blade chord, m
  Ct: 0.0048       # non-dimensional thrust coefficient (Cq = Ct * sqrt(Ct / 2))
  e: 0.0           # flapping hinge offset, m
  Mb: 0.005        # blade mass, kg
  Mc: 0.010        # hub clamp mass, kg
  ec: 0.004        # blade root clamp displacement, m
  theta_tip_deg: 6.8    # blade tip angle, deg
  theta_root_deg: 14.6  # blade root angle, deg
  a: 5.5           # lift slope gradient, 1/rad
  omega_min: 5.0   # rotor speed saturation, lower bound, rad/s (Annex C)
  omega_max: 1000.0  # rotor speed saturation, upper bound, rad/s (Annex C)
  motor_time_constant: 0.0  # first-order motor lag, s (0: no lag)
  flapping: false  # blade flapping (a1s, b1s, eq. 2.1); the seed leaves it out

# Cascaded PD gains (Annex C). Units: P_z, P_yaw, P_att in rad/s of rotor speed per metre / per rad;
# D_* in seconds (derivative time, eqs. C.3, C.5, C.7); P_xy in rad of tilt per metre; D_xy in s;
# tilt_max bounds the pitch/roll demands of the xy loop, rad.
gains:
  original:        # Corke's sl_quadrotor.mdl: P_z -40, P_yaw -100, P_pr -400, D_pr 0.1, P_xy 0.1, D_xy 2
    P_z: 40.0
    D_z: 1.0
    P_yaw: 100.0
    D_yaw: 1.0
    P_xy: 0.1
    D_xy: 2.0
    P_att: 400.0
    D_att: 0.1
    tilt_max: 1.5707963  # no bound in sl_quadrotor (90 deg)
  improved:        # this project's (see the package README: how they were chosen)
    P_z: 130.0
    D_z: 1.05
    P_yaw: 145.0
    D_yaw: 2.1
    P_xy: 0.3
    D_xy: 0.9
    P_att: 300.0
    D_att: 0.2
    tilt_max: 0.4    # 23 deg: needs 1.09 M g of thrust to hold altitude, inside the 1.35 M g margin

# What the vehicle knows of its own state: the controller and /odom use the estimate
# (quad_dynamics/navigation.py), never the truth. dynamics_node's `noise_profile` picks one.
# model white: the true state plus Gaussian noise of these sigmas (the seed's Fig. 4.3).
# model inertial: IMU + downward optical flow + downward rangefinder (quad_dynamics/imu.py),
#   densities continuous-time; turn-on errors are drawn once per seed (sigma given here).
# Sources of the figures: the package README, "Navigation profiles".
noise_profiles:
  ideal:
    model: white
    position_m: 0.005            # sigma of x, y, z, m
    attitude_rad: 0.002          # sigma of each Euler angle, rad
    velocity_mps: 0.01           # sigma of each velocity component, m/s
    rate_radps: 0.005            # sigma of each body rate, rad/s
  mems:                          # a good MEMS IMU (ADIS16448 class), calibrated at rest; no magnetometer
    model: inertial
    gyro_noise_density: 1.7e-4   # angle random walk, rad/s/sqrt(Hz)
    gyro_bias_walk: 3.0e-5       # rate random walk, rad/s^2/sqrt(Hz)
    gyro_turn_on_bias: 3.0e-4    # residual bias after the at-rest calibration, sigma, rad/s (1.0 deg/min of yaw)
    accel_noise_density: 2.0e-3  # velocity random walk, m/s^2/sqrt(Hz)
    accel_turn_on_bias: 0.02     # residual accelerometer bias, sigma, m/s^2
    flow_noise_density: 0.02     # optical-flow velocity noise, m/s/sqrt(Hz)
    flow_scale_error: 0.02       # flow scale factor error, sigma (2 % of the distance flown)
    flow_bias: 0.005             # flow velocity bias, sigma, m/s
    range_noise_density: 0.002   # rangefinder noise, m/sqrt(Hz) (1.4 cm per sample at 50 Hz)
  degraded:                      # a poor IMU, badly calibrated, and a poor flow sensor
    model: inertial
    gyro_noise_density: 5.0e-4
    gyro_bias_walk: 1.0e-4
    gyro_turn_on_bias: 2.0e-3    # 6.9 deg/min of yaw
    accel_noise_density: 4.0e-3
    accel_turn_on_bias: 0.1
    flow_noise_density: 0.05
    flow_scale_error: 0.06
    flow_bias: 0.02
    range_noise_density: 0.005

# Gains of the inertial model's filters (quad_dynamics/navigation.py).
navigation_filter:
  attitude_kp: 0.05              # Mahony proportional gain on the gravity-direction error, rad/s
  attitude_ki: 0.0               # Mahony integral gain (gyro-bias estimate), rad/s^2; 0: its slow mode outlasts a mission
  velocity_aiding: 0.2           # tilt correction by the flow velocity's innovation, rad/s per m/s
  velocity_bandwidth: 2.0        # flow / accelerometer blend of the horizontal velocity, rad/s
  height_bandwidth: 3.0          # rangefinder / accelerometer blend of the height (critically damped), rad/s

# The fused navigation's error-state Kalman filter (quad_dynamics/fusion.py; dynamics_node
# `navigation: fused`). The IMU, flow and rangefinder densities and turn-on sigmas are the
# profile's (the sensors' datasheet); these are the rest.
fused_filter:
  accel_bias_walk: 1.0e-4        # accelerometer bias random walk the filter allows, m/s^3/sqrt(Hz) (the sensors hold theirs constant)
  flow_scale_walk: 1.0e-5        # flow scale factor random walk, 1/sqrt(s)
  flow_bias_walk: 1.0e-4         # flow bias random walk, m/s/sqrt(s)
  initial_position_m: 0.001      # sigma of the start position (world's origin: the start is known), m
  initial_velocity_mps: 0.01     # sigma of the start velocity (hovering), m/s
  initial_yaw_rad: 0.001         # sigma of the start yaw (world's x: along the first corridor), rad
  vision_attitude_scale: 0.06    # multiplies /vp_attitude/pose_cov's orientation covariance (its yaw part: vision_tilt_scale below), whose sigma is about four times the errors' (replayed sweep of 10 two_corridors flights: at 0.06 the NEES of yaw and lateral inside their 95 % bounds at 91-99 % of the vision instants in every flight, means 0.29-0.67 and 0.53-1.41; at 0.25, 89-97 %, means 0.14-0.49 and 0.45-1.23)
  vision_tilt_scale: 1.0          # multiplies its roll and pitch part instead (about the world's x and y): their errors are 0.21-0.25 of its sigma frame by frame, but correlated over frames (lag-1 up to 0.4), and a tilt held 1 mrad off for seconds slides the vehicle sideways at 2 cm/s (g times the tilt, which the accelerometer bias cannot follow); at 1.0 the filter leans on the flow for the tilt (replayed 10 two_corridors flights: each flight's largest prior error from its own centre line lower in 7, the same in 2, higher in 1: 0.016-0.027 m and 0.041 m, at 0.06 0.019-0.032 m and 0.036 m; p95 0.018 against 0.020; the price: a degraded start's 10 mrad tilt is corrected more slowly, two of ten degraded flights left the line by 0.14-0.20 m in their first 2 s)
  vision_corridor_scale: 1.0     # multiplies /vp_attitude/corridor's lateral offset variance
  vision_end_wall_scale: 2.0     # multiplies its end-wall variance: the end wall's errors are biased by range, the same sign over many frames (10 two_corridors flights: mean -1.8 cm below 3 m, -3.3 cm at 3-6 m, +50 cm beyond 10 m, each about its sigma), which a filter taking them as independent piles up into an end wall too sure of itself; replayed on those flights, at 2 the lateral NEES lies inside its 95 % bounds at 90-100 % of the vision instants in every one (86-100 % at 1); at 4 as much, but a vision outage's recovery in the fused fixture is slower (0.041 m of world lateral error 5 s after it, 0.019 m at 2)
  gate_chi2: [10.83, 13.82, 16.27]  # innovation gates by dimension 1, 2, 3: chi-square at p = 0.999
  end_wall_reset_sightings: 2    # a mapped end wall is placed again from the vision once this many of its sightings in a row are gated out and agree with each other, as many as put it in the map (a line across the corridor confirmed by two frames at 4 Hz kept the real end wall out; replayed on the 7 such navigation_fast_vision flights: placed again on the real one in all 7 at 2, in 6 at 3)
  end_wall_missed_sightings: 3   # a mapped end wall leaves the map once this many corridor poses in a row report no end wall while it lies within end_wall_sure_m of the camera (a line across the second corridor picked twice 11-12 m ahead and never again stopped a degraded flight 19 m short of the real end wall)
  end_wall_sure_m: [2.5, 8.0]    # where the vision sees the end wall in nearly every frame: 556 of 570 corridor poses 2.5-8 m before the real one saw it, never two missed in a row (40 flights: navigation_fused twice, navigation_degraded, navigation_fast_vision), m
  history_s: 1.0                 # how far back a late vision measurement can still be fused at its stamp, s
