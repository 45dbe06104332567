# navigation_degraded.yaml's baseline: the degraded sensors on the inertial navigation.
name: navigation_degraded_inertial
scenes: [two_corridors]
seeds: {from: 0, to: 9}
resolution: 640x480
params:
  dynamics_node:noise_profile: degraded
