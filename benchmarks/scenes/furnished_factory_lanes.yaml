# Furnished scene for benchmarks/eval_vp.py (factory aisle: yellow lanes, dashed centre line, tool cabinets hide the right junction for 12 m; left turn); format: src/corridor_world/README.md.
name: furnished_factory_lanes
description: 2.9 m wide, 3.4 m high, 36 m + left turn + 22 m; yellow lane lines 0.1 m wide 0.5 m inside both walls
  round the turn, a dashed white centre line, red tool cabinets and grey lockers (0.4 m deep) along the right wall
  from x 4 to 16, a workbench and drums askew, windows and columns on the left.
width: 2.9
height: 3.4
turn: left
wall_colours: [grey, blue, grey]
panel_length: 4.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 36.0
  window_side: left
  doors: [2.0, 19.0, 27.0]
  windows:
  - [2.0, 5.0]
  - [8.0, 11.0]
  - [14.0, 17.0]
  - [20.0, 23.0]
  - [26.0, 29.0]
  columns: [6.5, 12.5, 18.5, 24.5, 30.5]
- start: [34.55, 0.0]
  direction: [0, 1]
  length: 22.0
  window_side: left
  doors: []
  windows:
  - [6.0, 9.0]
  - [12.0, 15.0]
  columns: [10.5, 16.5]
lights:
- [2.5, 0.0, 3.25]
- [7.5, 0.0, 3.25]
- [12.5, 0.0, 3.25]
- [17.5, 0.0, 3.25]
- [22.5, 0.0, 3.25]
- [27.5, 0.0, 3.25]
- [32.5, 0.0, 3.25]
- [34.55, 2.5, 3.25]
- [34.55, 7.5, 3.25]
- [34.55, 12.5, 3.25]
- [34.55, 17.5, 3.25]
- [34.55, 0.0, 3.25]
materials:
  floor: [0.42, 0.5, 0.45]
  ceiling: [0.8, 0.8, 0.78]
  white: [0.85, 0.85, 0.83]
  end_wall: [0.72, 0.72, 0.7]
  door: [0.4, 0.45, 0.5]
  door_frame: [0.28, 0.18, 0.1]
  knob: [0.85, 0.72, 0.3]
  column: [0.65, 0.65, 0.62]
  window: [0.75, 0.88, 1.0]
  blind: [0.88, 0.87, 0.8]
  grille: [0.35, 0.35, 0.38]
  skirting: [0.25, 0.25, 0.25]
  grey: [0.75, 0.75, 0.72]
  blue: [0.35, 0.45, 0.6]
include_sdl: furnished_factory_lanes.inc
props:
- {shape: box, centre: [4.35, -1.249], size: [0.7, 0.4, 1.0], colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [5.05, -1.249], size: [0.7, 0.4, 1.0], colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [5.7, -1.249], size: [0.6, 0.4, 1.9], colour: [0.55, 0.57, 0.6]}
- {shape: box, centre: [6.35, -1.249], size: [0.7, 0.4, 1.0], colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [7.05, -1.249], size: [0.7, 0.4, 1.0], colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [7.7, -1.249], size: [0.6, 0.4, 1.9], colour: [0.55, 0.57, 0.6]}
- {shape: box, centre: [8.35, -1.249], size: [0.7, 0.4, 1.0], colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [9.05, -1.249], size: [0.7, 0.4, 1.0], colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [9.7, -1.249], size: [0.6, 0.4, 1.9], colour: [0.55, 0.57, 0.6]}
- {shape: box, centre: [10.35, -1.249], size: [0.7, 0.4, 1.0], colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [11.05, -1.249], size: [0.7, 0.4, 1.0], colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [11.7, -1.249], size: [0.6, 0.4, 1.9], colour: [0.55, 0.57, 0.6]}
- {shape: box, centre: [12.35, -1.249], size: [0.7, 0.4, 1.0], colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [13.05, -1.249], size: [0.7, 0.4, 1.0], colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [13.7, -1.249], size: [0.6, 0.4, 1.9], colour: [0.55, 0.57, 0.6]}
- {shape: box, centre: [14.35, -1.249], size: [0.7, 0.4, 1.0], colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [15.05, -1.249], size: [0.7, 0.4, 1.0], colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [15.7, -1.249], size: [0.6, 0.4, 1.9], colour: [0.55, 0.57, 0.6]}
- {shape: box, centre: [35.799, 6.35], size: [0.7, 0.4, 1.0], yaw_deg: 90.0, colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [35.799, 7.05], size: [0.7, 0.4, 1.0], yaw_deg: 90.0, colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [35.799, 7.7], size: [0.6, 0.4, 1.9], yaw_deg: 90.0, colour: [0.55, 0.57, 0.6]}
- {shape: box, centre: [35.799, 8.35], size: [0.7, 0.4, 1.0], yaw_deg: 90.0, colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [35.799, 9.05], size: [0.7, 0.4, 1.0], yaw_deg: 90.0, colour: [0.7, 0.15, 0.12]}
- {shape: box, centre: [21.5, 1.007], size: [1.8, 0.7, 0.85], yaw_deg: 6.0, colour: [0.45, 0.4, 0.32]}
- {shape: box, centre: [33.513, 4.5], size: [1.8, 0.7, 0.85], yaw_deg: 86.0, colour: [0.45, 0.4, 0.32]}
- {shape: cylinder, centre: [25.6, 1.05], radius: 0.3, length: 0.85, colour: [0.2, 0.35, 0.7]}
- {shape: cylinder, centre: [26.3, 1.1], radius: 0.3, length: 0.85, colour: [0.9, 0.72, 0.08]}
- {shape: cylinder, centre: [30.0, -1.05], radius: 0.3, length: 0.85, colour: [0.2, 0.35, 0.7]}
- {shape: cylinder, centre: [35.65, 15.5], radius: 0.3, length: 0.85, colour: [0.9, 0.72, 0.08]}
- {shape: box, centre: [22.5, -0.91], size: [1.2, 0.8, 0.8], yaw_deg: 9.0, colour: [0.25, 0.45, 0.3]}
