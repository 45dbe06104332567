# The baseline without vision: the same 10 flights as drift_vision.yaml, the planner on the
# odometry alone (heading and centre line from /odom, the turn from the range sensor, as the seed).
name: drift_odometry
scenes: [two_corridors]
seeds: {from: 0, to: 9}
resolution: 640x480
params:
  planner_node:heading_source: odometry
  planner_node:lateral_source: odometry
  planner_node:turn_trigger: range
