# Variant scene for benchmarks/eval_vp.py (vp_attitude generalisation); format: src/corridor_world/README.md.
name: variant_narrow_dark
description: Narrow, low, right turn, dark blue-grey floor, sparse lights.
width: 1.8
height: 2.6
turn: right
wall_colours: [beige, grey]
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
- start: [24.1, 0.0]
  direction: [0, -1]
  length: 20.0
  window_side: left
  doors: [5.3, 13.3]
  windows:
  - [3.3, 5.8]
  - [6.8, 9.3]
  - [10.3, 12.8]
  - [13.8, 16.3]
  columns: [6.3, 9.8, 13.3]
lights:
- [4.5, 0.0, 2.45]
- [13.5, 0.0, 2.45]
- [22.5, 0.0, 2.45]
- [24.1, -4.5, 2.45]
- [24.1, -13.5, 2.45]
materials:
  ceiling: [0.93, 0.93, 0.92]
  end_wall: [0.85, 0.82, 0.74]
  door: [0.5, 0.32, 0.18]
  door_frame: [0.28, 0.18, 0.1]
  knob: [0.85, 0.72, 0.3]
  column: [0.8, 0.78, 0.74]
  window: [0.75, 0.88, 1.0]
  blind: [0.88, 0.87, 0.8]
  grille: [0.35, 0.35, 0.38]
  skirting: [0.2, 0.15, 0.12]
  white: [0.92, 0.92, 0.9]
  floor: [0.2, 0.22, 0.28]
  beige: [0.75, 0.68, 0.55]
  grey: [0.5, 0.5, 0.52]
