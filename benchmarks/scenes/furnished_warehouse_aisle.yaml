# Furnished scene for benchmarks/eval_vp.py (warehouse aisle: racking hides the left junction for 32 m, lane lines inside both walls, pallets askew; right turn); format: src/corridor_world/README.md.
name: furnished_warehouse_aisle
description: 2.8 m wide, 3.5 m high, 38 m + right turn + 20 m; blue pallet racking (0.4 m deep, 2.2 m high) along
  the left wall from x 1 to 33 and the second corridor's right wall from 4 to 18 m, yellow lane lines 0.5 m inside
  both walls round the turn, pallets askew, high windows and columns on the right.
width: 2.8
height: 3.5
turn: right
wall_colours: [concrete]
panel_length: 4.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 38.0
  window_side: right
  doors: [35.5]
  windows:
  - [4.0, 7.0]
  - [12.0, 15.0]
  - [20.0, 23.0]
  - [28.0, 31.0]
  columns: [2.0, 10.0, 18.0, 26.0, 34.0]
- start: [36.6, 0.0]
  direction: [0, -1]
  length: 20.0
  window_side: left
  doors: []
  windows:
  - [6.0, 9.0]
  - [12.0, 15.0]
  columns: [5.0, 10.5, 16.5]
lights:
- [2.5, 0.0, 3.35]
- [7.5, 0.0, 3.35]
- [12.5, 0.0, 3.35]
- [17.5, 0.0, 3.35]
- [22.5, 0.0, 3.35]
- [27.5, 0.0, 3.35]
- [32.5, 0.0, 3.35]
- [37.5, 0.0, 3.35]
- [36.6, -2.5, 3.35]
- [36.6, -7.5, 3.35]
- [36.6, -12.5, 3.35]
- [36.6, -17.5, 3.35]
- [36.6, 0.0, 3.35]
materials:
  floor: [0.55, 0.55, 0.53]
  ceiling: [0.78, 0.78, 0.77]
  white: [0.82, 0.82, 0.8]
  end_wall: [0.7, 0.7, 0.68]
  door: [0.45, 0.47, 0.5]
  door_frame: [0.3, 0.3, 0.32]
  knob: [0.85, 0.72, 0.3]
  column: [0.62, 0.62, 0.6]
  window: [0.75, 0.88, 1.0]
  blind: [0.88, 0.87, 0.8]
  grille: [0.35, 0.35, 0.38]
  skirting: [0.3, 0.3, 0.3]
  concrete: [0.68, 0.68, 0.66]
include_sdl: furnished_warehouse_aisle.inc
props:
- {shape: box, centre: [2.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.25, 0.35, 0.62]}
- {shape: box, centre: [4.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.3, 0.42, 0.7]}
- {shape: box, centre: [6.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.25, 0.35, 0.62]}
- {shape: box, centre: [8.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.3, 0.42, 0.7]}
- {shape: box, centre: [10.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.25, 0.35, 0.62]}
- {shape: box, centre: [12.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.3, 0.42, 0.7]}
- {shape: box, centre: [14.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.25, 0.35, 0.62]}
- {shape: box, centre: [16.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.3, 0.42, 0.7]}
- {shape: box, centre: [18.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.25, 0.35, 0.62]}
- {shape: box, centre: [20.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.3, 0.42, 0.7]}
- {shape: box, centre: [22.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.25, 0.35, 0.62]}
- {shape: box, centre: [24.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.3, 0.42, 0.7]}
- {shape: box, centre: [26.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.25, 0.35, 0.62]}
- {shape: box, centre: [28.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.3, 0.42, 0.7]}
- {shape: box, centre: [30.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.25, 0.35, 0.62]}
- {shape: box, centre: [32.0, 1.199], size: [2.0, 0.4, 2.2], colour: [0.3, 0.42, 0.7]}
- {shape: box, centre: [35.401, -5.0], size: [2.0, 0.4, 2.2], yaw_deg: -90.0, colour: [0.25, 0.35, 0.62]}
- {shape: box, centre: [35.401, -7.0], size: [2.0, 0.4, 2.2], yaw_deg: -90.0, colour: [0.3, 0.42, 0.7]}
- {shape: box, centre: [35.401, -9.0], size: [2.0, 0.4, 2.2], yaw_deg: -90.0, colour: [0.25, 0.35, 0.62]}
- {shape: box, centre: [35.401, -11.0], size: [2.0, 0.4, 2.2], yaw_deg: -90.0, colour: [0.3, 0.42, 0.7]}
- {shape: box, centre: [35.401, -13.0], size: [2.0, 0.4, 2.2], yaw_deg: -90.0, colour: [0.25, 0.35, 0.62]}
- {shape: box, centre: [35.401, -15.0], size: [2.0, 0.4, 2.2], yaw_deg: -90.0, colour: [0.3, 0.42, 0.7]}
- {shape: box, centre: [35.401, -17.0], size: [2.0, 0.4, 2.2], yaw_deg: -90.0, colour: [0.25, 0.35, 0.62]}
- {shape: box, centre: [6.0, -0.799], size: [1.2, 0.8, 0.9], yaw_deg: 7.0, colour: [0.72, 0.6, 0.42]}
- {shape: box, centre: [14.0, -0.818], size: [1.2, 0.8, 0.14], yaw_deg: -5.0, colour: [0.68, 0.52, 0.32]}
- {shape: box, centre: [15.0, -0.753], size: [1.2, 0.8, 0.14], yaw_deg: 12.0, colour: [0.68, 0.52, 0.32]}
- {shape: box, centre: [22.5, -0.828], size: [1.2, 0.8, 0.9], yaw_deg: 4.0, colour: [0.72, 0.6, 0.42]}
- {shape: box, centre: [29.5, -0.78], size: [1.2, 0.8, 0.6], yaw_deg: -9.0, colour: [0.72, 0.6, 0.42]}
- {shape: box, centre: [37.538, -7.5], size: [1.2, 0.8, 0.14], yaw_deg: -84.0, colour: [0.68, 0.52, 0.32]}
- {shape: box, centre: [37.558, -18.3], size: [1.2, 0.8, 0.9], yaw_deg: -94.0, colour: [0.72, 0.6, 0.42]}
