# The drifting-navigation mission on vision (the defaults: heading, centre line and turn from the
# images; noise_profile mems): 10 seeds of two_corridors at the contract's 640x480.
name: drift_vision
scenes: [two_corridors]
seeds: {from: 0, to: 9}
resolution: 640x480
