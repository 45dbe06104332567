# Variant scene for benchmarks/eval_vp.py (vp_attitude generalisation); format: src/corridor_world/README.md.
name: variant_very_dark
description: Dark materials, lights every 15 m.
width: 2.4
height: 2.8
turn: left
wall_colours: [grey]
panel_length: 4.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 25.0
  window_side: left
  doors: [3.0, 11.0, 19.0]
  windows:
  - [1.0, 3.5]
  - [4.5, 7.0]
  - [8.0, 10.5]
  - [11.5, 14.0]
  - [15.0, 17.5]
  - [18.5, 21.0]
  columns: [4.0, 7.5, 11.0, 14.5, 18.0]
- start: [23.8, 0.0]
  direction: [0, 1]
  length: 20.0
  window_side: right
  doors: [5.9, 13.9]
  windows:
  - [3.9, 6.4]
  - [7.4, 9.9]
  - [10.9, 13.4]
  columns: [6.9, 10.4, 13.9]
lights:
- [7.5, 0.0, 2.65]
- [22.5, 0.0, 2.65]
- [23.8, 7.5, 2.65]
materials:
  ceiling: [0.28, 0.28, 0.28]
  end_wall: [0.22, 0.22, 0.22]
  door: [0.2, 0.128, 0.072]
  door_frame: [0.112, 0.072, 0.04]
  knob: [0.34, 0.288, 0.12]
  column: [0.32, 0.312, 0.296]
  window: [0.3, 0.35, 0.4]
  blind: [0.352, 0.348, 0.32]
  grille: [0.14, 0.14, 0.152]
  skirting: [0.08, 0.06, 0.048]
  white: [0.368, 0.368, 0.36]
  floor: [0.14, 0.14, 0.144]
  grey: [0.24, 0.24, 0.24]
