# The navigation in the loop: 10 seeds of two_corridors (mems, 640x480) flown on the fused
# navigation (the ESKF of the IMU, flow, rangefinder and the vision), the planner on its corridor
# pose (/navigation/corridor). The inertial baseline is drift_vision.yaml (the same flights on the
# inertial estimate and the vision's corridor pose). Table: benchmarks/navigation_table.py.
name: navigation_fused
scenes: [two_corridors]
seeds: {from: 0, to: 9}
resolution: 640x480
params:
  dynamics_node:navigation: fused
  planner_node:corridor_source: navigation
