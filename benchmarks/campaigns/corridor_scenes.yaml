# Vision-only corridor flight on other corridors: a straight 70 m, right turns at 1.8, 2.6 and
# 3.2 m wide and a 2.2 m left turn (mems navigation, the range sensor unused).
name: corridor_scenes
scenes: [straight_70m, ../scenes/right_turn_w1.8.yaml, ../scenes/right_turn_w2.6.yaml, ../scenes/right_turn_w3.2.yaml,
         ../scenes/left_turn_w2.2.yaml]
seeds: [0, 1]
resolution: 640x480
