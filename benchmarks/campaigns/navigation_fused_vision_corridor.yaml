# navigation_fused.yaml with the planner on the vision's corridor pose (/vp_attitude/corridor):
# the planner's own corrections on the fused estimate, against its navigation corridor pose.
name: navigation_fused_vision_corridor
scenes: [two_corridors]
seeds: {from: 0, to: 9}
resolution: 640x480
params:
  dynamics_node:navigation: fused
