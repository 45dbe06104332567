# test_turn at 160x120 (the vision's thresholds scaled by f; mems navigation, the defaults).
name: lowest_resolution
scenes: [test_turn]
seeds: [0, 1]
resolution: 160x120
