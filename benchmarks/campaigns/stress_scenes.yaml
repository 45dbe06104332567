# Vision-only corridor flight in the cluttered stress scenes of benchmarks/eval_vp.py (furniture
# askew, blinds, sun shadows, exterior buildings; mems navigation, the range sensor unused).
name: stress_scenes
scenes: [../scenes/stress_furniture.yaml, ../scenes/stress_mixed_right.yaml, ../scenes/stress_blinds_sun.yaml,
         ../scenes/stress_atrium.yaml]
seeds: [0, 1]
resolution: 640x480
