# The navigation in the loop: 10 seeds of two_corridors (mems, 640x480, the vision's defaults),
# flown on the inertial estimate (and the planner's vision corrections) and on the fused one (the
# ESKF of the IMU, flow, rangefinder and the vision). Table: benchmarks/navigation_table.py.
name: navigation_fused
scenes: [two_corridors]
seeds: {from: 0, to: 9}
resolution: 640x480
params:
  dynamics_node:navigation: [inertial, fused]
