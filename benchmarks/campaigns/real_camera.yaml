# The drifting-navigation mission (defaults: vision heading, centre line and turn; noise_profile
# mems) through a real camera: the RealSense T265's published calibration (848x800, mono8 as its
# driver publishes) and the realistic sensor, against the seed's ideal lens (drift_vision.yaml)
# on the same ten seeds of two_corridors.
name: real_camera
scenes: [two_corridors]
seeds: {from: 0, to: 9}
lens: t265
sensor: realistic
params:
  render_node:encoding: mono8
