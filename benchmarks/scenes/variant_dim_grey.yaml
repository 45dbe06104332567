# Variant scene for benchmarks/eval_vp.py (vp_attitude generalisation); format: src/corridor_world/README.md.
name: variant_dim_grey
description: Grey everything, sparse lights (dim).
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
- [6.0, 0.0, 2.65]
- [18.0, 0.0, 2.65]
- [23.8, 6.0, 2.65]
- [23.8, 18.0, 2.65]
materials:
  ceiling: [0.7, 0.7, 0.7]
  end_wall: [0.55, 0.55, 0.55]
  door: [0.5, 0.32, 0.18]
  door_frame: [0.28, 0.18, 0.1]
  knob: [0.85, 0.72, 0.3]
  column: [0.8, 0.78, 0.74]
  window: [0.75, 0.88, 1.0]
  blind: [0.88, 0.87, 0.8]
  grille: [0.35, 0.35, 0.38]
  skirting: [0.2, 0.15, 0.12]
  white: [0.92, 0.92, 0.9]
  floor: [0.35, 0.35, 0.36]
  grey: [0.6, 0.6, 0.6]
