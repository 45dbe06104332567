planner_node:
  ros__parameters:
    step_m: 1.0                 # s of eq. 4.2: advance per vision update, metres
    altitude_m: 1.5             # held altitude z*, metres
    turn_distance_m: 2.5        # end wall closer than this (first corridor): take the turn, metres
    stop_distance_m: 2.5        # end wall closer than this (last corridor): hold, mission complete, metres
    align_deg: 5.0              # after the turn: advance (and trust the end-wall distance) once the yaw is this close, degrees
    heading_source: vision      # vision: advance along the vanishing-point corridor axis (eq. 4.1) | odometry: along the odometry frame's axes
    lateral_source: vision      # vision: setpoint pulled to the centre line of /vp_attitude/corridor | odometry: no lateral correction (the seed)
    turn_trigger: vision        # vision: end-wall distance of /vp_attitude/corridor | range: /range/front
    centre_jump_m: 0.5          # a corridor pose moving the known centre line by more than this is ignored, counted as an outlier, metres
    end_wall_range_m: 8.0       # an end wall counts for the turn and the stop only when seen nearer than this (a floor tile line picked 13-15 m ahead, twice, took a T265 flight's turn 12 m early), metres
    drift_lead: 0.5             # the measured centre line is carried this far along its drift in the odometry frame (from the last two corridor poses), vision updates
