dynamics_node:
  ros__parameters:
    vehicle_file: quadrotor.yaml   # vehicle parameters and gain sets; a bare name is looked up in this package's config/
    gains: improved                # gain set: original (Corke's sl_quadrotor) or improved
    physics_dt_s: 0.001            # fixed RK4 step (physics and control), s
    odom_rate_hz: 100.0            # /odom, /ground_truth/odom, /range/front rate, sim time
    clock_rate_hz: 10.0            # /clock rate, sim time (a multiple of the odometry period); also at every vision instant
    start_pose: [1.0, 0.0, 1.5, 0.0]   # hover start: x, y, z (m, world) and yaw (rad)
    seed: 0                        # seed of every sensor error (noise, biases, scale errors)
    navigation: inertial           # what the controller flies on and /odom carries: inertial (the profile's IMU/flow/rangefinder filters) or fused (the ESKF of those sensors and the vision, quad_dynamics/fusion.py; needs an inertial profile)
    vision_latency_s: 0.0          # fused: the vision's measurements are fused this long after their stamp, at their stamp (delayed fusion); 0: at once (lockstep)
    noise_profile: mems            # what the vehicle knows of its state (quadrotor.yaml noise_profiles): ideal (white noise, the seed's), mems, degraded
    collision_radius_m: 0.48       # vehicle radius for wall contact: arm d + rotor r, m
    floor_contact_height_m: 0.1    # centre-of-mass height at which the vehicle touches the floor, m
    touchdown_max_speed_mps: 0.5   # a floor contact while descending no faster than this (speed, m/s), level within touchdown_max_tilt_deg, with the setpoint on the floor (z <= floor_contact_height_m): a landing (rotors stopped, stepping stopped), not a crash
    touchdown_max_tilt_deg: 10.0   # the tilt a landing allows, deg
    ceiling_contact_margin_m: 0.1  # ceiling contact when z > scene height - this, m
    range_min_m: 0.05              # /range/front min_range, m
    range_max_m: 50.0              # /range/front max_range (beyond: +inf, REP-117), m
    range_fov_rad: 0.05            # /range/front field_of_view, rad
    lockstep: true                 # hold at every vision instant until an accepted /setpoint stamped t_k arrives
    lockstep_timeout_s: 25.0       # wall seconds to wait for an accepted /setpoint at t_k before going on: past the render node's two attempts (2 x render_timeout_s), so a slow frame (0.5-2 s, over 5 s on a loaded machine) never lets the simulator step on without it; sim.sh stretches it for a larger render, as a real lens's
    startup_timeout_s: 30.0        # wall seconds to wait for a /setpoint publisher before t_0
    startup_settle_s: 1.0          # wall seconds after a /setpoint publisher appeared, for discovery
    real_time_factor: 1.0          # free-running mode (lockstep false): sim speed / wall-clock speed
    timer_period_s: 0.001          # wall period of the stepping timer, s
    wall_budget_s: 0.02            # wall time one timer callback may spend stepping, s
    max_periods_per_callback: 1    # odometry periods per timer callback: 1 keeps depth-10 subscribers lossless in a shared executor
    setpoint_max_distance_m: 5.0   # /setpoint further than this from the vehicle is rejected, m
    setpoint_z_range_m: [0.0, 10.0]  # /setpoint z outside this is rejected, m
    max_sim_time_s: 0.0            # stop (exit 0) at this sim time; 0: run until stopped
