# The corridor pose at low resolution: test_turn at 320x240, 20 seeds (benchmarks/campaigns/
# lowest_resolution.yaml: 160x120), vision-only (mems navigation, the defaults); the thresholds scale with the image's focal length.
name: low_resolution
scenes: [test_turn]
seeds: {from: 0, to: 19}
resolution: 320x240
