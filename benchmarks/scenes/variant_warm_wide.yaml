# Variant scene for benchmarks/eval_vp.py (vp_attitude generalisation); format: src/corridor_world/README.md.
name: variant_warm_wide
description: Wide, right turn, wood-brown floor, cream walls.
width: 2.8
height: 3.2
turn: right
wall_colours: [cream, sand]
panel_length: 5.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 28.0
  window_side: right
  doors: [3.0, 11.0, 19.0]
  windows:
  - [1.0, 3.5]
  - [4.5, 7.0]
  - [8.0, 10.5]
  - [11.5, 14.0]
  - [15.0, 17.5]
  - [18.5, 21.0]
  columns: [4.0, 7.5, 11.0, 14.5, 18.0, 21.5]
- start: [26.6, 0.0]
  direction: [0, -1]
  length: 22.0
  window_side: left
  doors: [6.3, 14.3]
  windows:
  - [4.3, 6.8]
  - [7.8, 10.3]
  - [11.3, 13.8]
  - [14.8, 17.3]
  columns: [7.3, 10.8, 14.3]
lights:
- [3.0, 0.0, 3.0500000000000003]
- [9.0, 0.0, 3.0500000000000003]
- [15.0, 0.0, 3.0500000000000003]
- [21.0, 0.0, 3.0500000000000003]
- [27.0, 0.0, 3.0500000000000003]
- [26.6, -3.0, 3.0500000000000003]
- [26.6, -9.0, 3.0500000000000003]
- [26.6, -15.0, 3.0500000000000003]
- [26.6, -21.0, 3.0500000000000003]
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
  floor: [0.6, 0.45, 0.3]
  cream: [0.95, 0.9, 0.75]
  sand: [0.8, 0.7, 0.5]
