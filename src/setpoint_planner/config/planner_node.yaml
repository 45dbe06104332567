planner_node:
  ros__parameters:
    step_m: 1.0                 # s of eq. 4.2: advance per vision update, metres
    altitude_m: 1.5             # held altitude z*, metres
    turn_distance_m: 2.5        # end wall closer than this (first corridor): take the turn, metres
    stop_distance_m: 2.5        # end wall closer than this (last corridor): hold, mission complete, metres
    turn_yaw_within_m: 0.15     # at the turn, the yaw to the new corridor is commanded once the vehicle is this near the turn point (stopped there): braking while it yawed slid it up to 5 cm across the corridor, metres
    align_deg: 5.0              # after the turn: advance (and trust the end-wall distance) once the yaw is this close, degrees
    centre_first_m: 0.02        # a corridor's first advance (at the start; after the turn, once facing the new corridor) waits until the vehicle is this near its centre line as a corridor pose placed it: leaving the junction off the new line cuts the corner by the offset, metres
    centre_first_holds: 3       # that wait lasts at most this many vision updates once the centre line is measured (as many if it never is)
    heading_source: vision      # vision: advance along the vanishing-point corridor axis (eq. 4.1) | odometry: along the odometry frame's axes
    lateral_source: vision      # vision: setpoint pulled to the centre line of /vp_attitude/corridor | odometry: no lateral correction (the seed)
    turn_trigger: vision        # vision: end-wall distance of /vp_attitude/corridor | range: /range/front
    corridor_source: vision     # the corridor pose the centre line and the end wall come from: vision (/vp_attitude/corridor) | navigation (/navigation/corridor, the fused navigation's own, from its map; needs dynamics_node navigation fused)
    centre_jump_m: 0.5          # a corridor pose moving the known centre line by more than this is ignored, counted as an outlier, metres
    end_wall_range_m: 8.0       # an end wall counts for the turn and the stop only when seen nearer than this (a floor tile line picked 13-15 m ahead, twice, took a T265 flight's turn 12 m early), metres
    drift_lead: 0.25            # the measured centre line is carried this far along its drift in the odometry frame (from the last two corridor poses), vision updates (benchmarks/eval_centre_drift.py; setpoint_planner README)
    wall_margin_m: 0.8          # every setpoint stays this far inside the walls the vision placed (side walls: centre line and tracked width; end wall: any sighting): the vehicle's radius, 0.48 m (quad_dynamics dynamics_node collision_radius_m: arm d 0.315 + rotor r 0.165 of quadrotor.yaml), plus 0.32 m for the tracking error on the drifting estimate (lateral deviation under 0.1 m) and the vision's end-wall error (about 10 % too far at 320x240), metres
    max_fallbacks: 2            # rejected frames in a row that still advance on the last accepted corridor rotation (the seed's fallback); after them the setpoint holds
    vision_timeout_s: 5.0       # no accepted frame for this much sim time (since the first vision instant if none): failsafe landing, s
    landing_rate_mps: 0.3       # the failsafe landing lowers the setpoint's z at this rate to the floor (z 0), m/s
