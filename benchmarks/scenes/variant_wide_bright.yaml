# Variant scene for benchmarks/eval_vp.py (vp_attitude generalisation); format: src/corridor_world/README.md.
name: variant_wide_bright
description: Wide, high, left turn, light floor, white walls, dense lights.
width: 3.2
height: 3.5
turn: left
wall_colours: [white]
panel_length: 4.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 30.0
  window_side: right
  doors: [3.0, 11.0, 19.0]
  windows:
  - [1.0, 3.5]
  - [4.5, 7.0]
  - [8.0, 10.5]
  - [11.5, 14.0]
  - [15.0, 17.5]
  - [18.5, 21.0]
  - [22.0, 24.5]
  columns: [4.0, 7.5, 11.0, 14.5, 18.0, 21.5]
- start: [28.4, 0.0]
  direction: [0, 1]
  length: 20.0
  window_side: left
  doors: [6.7, 14.7]
  windows:
  - [4.7, 7.2]
  - [8.2, 10.7]
  - [11.7, 14.2]
  columns: [7.699999999999999, 11.2, 14.7]
lights:
- [1.5, 0.0, 3.35]
- [4.5, 0.0, 3.35]
- [7.5, 0.0, 3.35]
- [10.5, 0.0, 3.35]
- [13.5, 0.0, 3.35]
- [16.5, 0.0, 3.35]
- [19.5, 0.0, 3.35]
- [22.5, 0.0, 3.35]
- [25.5, 0.0, 3.35]
- [28.5, 0.0, 3.35]
- [28.4, 1.5, 3.35]
- [28.4, 4.5, 3.35]
- [28.4, 7.5, 3.35]
- [28.4, 10.5, 3.35]
- [28.4, 13.5, 3.35]
- [28.4, 16.5, 3.35]
- [28.4, 19.5, 3.35]
materials:
  ceiling: [0.97, 0.97, 0.97]
  end_wall: [0.85, 0.82, 0.74]
  door: [0.5, 0.32, 0.18]
  door_frame: [0.28, 0.18, 0.1]
  knob: [0.85, 0.72, 0.3]
  column: [0.9, 0.9, 0.88]
  window: [0.75, 0.88, 1.0]
  blind: [0.88, 0.87, 0.8]
  grille: [0.35, 0.35, 0.38]
  skirting: [0.2, 0.15, 0.12]
  white: [0.92, 0.92, 0.9]
  floor: [0.82, 0.8, 0.74]
