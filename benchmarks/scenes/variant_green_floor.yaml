# Variant scene for benchmarks/eval_vp.py (vp_attitude generalisation); format: src/corridor_world/README.md.
name: variant_green_floor
description: Medium width, right turn, green floor, strong wall colours.
width: 2.0
height: 3.0
turn: right
wall_colours: [red, blue, yellow]
panel_length: 3.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 20.0
  window_side: right
  doors: [3.0, 11.0]
  windows:
  - [1.0, 3.5]
  - [4.5, 7.0]
  - [8.0, 10.5]
  - [11.5, 14.0]
  columns: [4.0, 7.5, 11.0, 14.5]
- start: [19.0, 0.0]
  direction: [0, -1]
  length: 25.0
  window_side: right
  doors: [5.5, 13.5]
  windows:
  - [3.5, 6.0]
  - [7.0, 9.5]
  - [10.5, 13.0]
  - [14.0, 16.5]
  - [17.5, 20.0]
  columns: [6.5, 10.0, 13.5, 17.0, 20.5]
lights:
- [2.5, 0.0, 2.85]
- [7.5, 0.0, 2.85]
- [12.5, 0.0, 2.85]
- [17.5, 0.0, 2.85]
- [19.0, -2.5, 2.85]
- [19.0, -7.5, 2.85]
- [19.0, -12.5, 2.85]
- [19.0, -17.5, 2.85]
- [19.0, -22.5, 2.85]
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
  floor: [0.25, 0.45, 0.3]
  red: [0.7, 0.2, 0.2]
  blue: [0.2, 0.3, 0.7]
  yellow: [0.85, 0.8, 0.3]
