planner_node:
  ros__parameters:
    scene: two_corridors        # scene name or path (fisheye_render scene file): turn direction and width
    step_m: 1.0                 # s of eq. 4.2: advance per vision update, metres
    altitude_m: 1.5             # held altitude z*, metres
    turn_distance_m: 2.5        # /range/front below this (first corridor): take the turn, metres
    stop_distance_m: 2.5        # /range/front below this (last corridor): hold, mission complete, metres
    align_deg: 15.0             # after the turn: advance (and trust /range/front) once the yaw is this close, degrees
