# navigation_fused.yaml with the vision every 0.25 s (the planner's step scaled to keep 1 m/s).
name: navigation_fast_vision
scenes: [two_corridors]
seeds: {from: 0, to: 9}
resolution: 640x480
vision_period: 0.25
params:
  dynamics_node:navigation: fused
  planner_node:corridor_source: navigation
  planner_node:step_m: 0.25
