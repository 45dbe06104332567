# navigation_fused.yaml with the degraded sensors (noise_profile degraded), on the fused navigation
# and on the inertial one (the planner on the vision's corridor pose).
name: navigation_degraded
scenes: [two_corridors]
seeds: {from: 0, to: 9}
resolution: 640x480
params:
  dynamics_node:noise_profile: degraded
  dynamics_node:navigation: fused
  planner_node:corridor_source: navigation
