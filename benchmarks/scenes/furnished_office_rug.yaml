# Furnished scene for benchmarks/eval_vp.py (office: a runner rug down the middle, cabinets hide the left junction for 12 m; left turn); format: src/corridor_world/README.md.
name: furnished_office_rug
description: 2.2 m wide, 2.7 m high, 30 m + left turn + 20 m; a red runner rug 1.0 m wide with a gold border down
  the middle of both corridors, cabinets and sideboards along the left wall from x 4 to 16.3, windows and columns
  on the right, a plant and chairs.
width: 2.2
height: 2.7
turn: left
wall_colours: [grey, teal, grey]
panel_length: 4.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 30.0
  window_side: right
  doors: [2.0, 18.0, 22.0, 26.0]
  windows:
  - [1.0, 4.0]
  - [5.0, 8.0]
  - [9.0, 12.0]
  - [13.0, 16.0]
  - [17.0, 20.0]
  - [21.0, 24.0]
  columns: [4.5, 8.5, 12.5, 16.5, 20.5, 24.5]
- start: [28.9, 0.0]
  direction: [0, 1]
  length: 20.0
  window_side: right
  doors: [5.0, 12.0, 17.0]
  windows:
  - [2.0, 5.0]
  - [6.0, 9.0]
  - [10.0, 13.0]
  - [14.0, 17.0]
  columns: [5.5, 9.5, 13.5]
lights:
- [2.5, 0.0, 2.55]
- [7.5, 0.0, 2.55]
- [12.5, 0.0, 2.55]
- [17.5, 0.0, 2.55]
- [22.5, 0.0, 2.55]
- [27.5, 0.0, 2.55]
- [28.9, 2.5, 2.55]
- [28.9, 7.5, 2.55]
- [28.9, 12.5, 2.55]
- [28.9, 17.5, 2.55]
- [28.9, 0.0, 2.55]
materials:
  floor: [0.62, 0.6, 0.56]
  ceiling: [0.93, 0.93, 0.92]
  white: [0.92, 0.92, 0.9]
  end_wall: [0.85, 0.82, 0.74]
  door: [0.5, 0.32, 0.18]
  door_frame: [0.28, 0.18, 0.1]
  knob: [0.85, 0.72, 0.3]
  column: [0.8, 0.78, 0.74]
  window: [0.75, 0.88, 1.0]
  blind: [0.88, 0.87, 0.8]
  grille: [0.35, 0.35, 0.38]
  skirting: [0.2, 0.15, 0.12]
  grey: [0.78, 0.78, 0.76]
  teal: [0.3, 0.55, 0.58]
include_sdl: furnished_office_rug.inc
props:
- {shape: box, centre: [4.45, 0.874], size: [0.9, 0.45, 1.95], colour: [0.74, 0.74, 0.72]}
- {shape: box, centre: [5.5, 0.874], size: [1.2, 0.45, 0.75], colour: [0.6, 0.45, 0.3]}
- {shape: box, centre: [6.7, 0.874], size: [1.2, 0.45, 0.75], colour: [0.6, 0.45, 0.3]}
- {shape: box, centre: [7.75, 0.874], size: [0.9, 0.45, 1.95], colour: [0.74, 0.74, 0.72]}
- {shape: box, centre: [8.65, 0.874], size: [0.9, 0.45, 1.95], colour: [0.74, 0.74, 0.72]}
- {shape: box, centre: [9.7, 0.874], size: [1.2, 0.45, 0.75], colour: [0.6, 0.45, 0.3]}
- {shape: box, centre: [10.9, 0.874], size: [1.2, 0.45, 0.75], colour: [0.6, 0.45, 0.3]}
- {shape: box, centre: [11.95, 0.874], size: [0.9, 0.45, 1.95], colour: [0.74, 0.74, 0.72]}
- {shape: box, centre: [13.0, 0.874], size: [1.2, 0.45, 0.75], colour: [0.6, 0.45, 0.3]}
- {shape: box, centre: [14.2, 0.874], size: [1.2, 0.45, 0.75], colour: [0.6, 0.45, 0.3]}
- {shape: box, centre: [15.25, 0.874], size: [0.9, 0.45, 1.95], colour: [0.74, 0.74, 0.72]}
- {shape: box, centre: [16.0, 0.874], size: [0.6, 0.45, 1.0], colour: [0.35, 0.35, 0.37]}
- {shape: cylinder, centre: [25.2, -0.75], radius: 0.25, length: 1.2, colour: [0.2, 0.45, 0.2]}
- {shape: cylinder, centre: [20.0, 0.8], radius: 0.25, length: 0.9, colour: [0.25, 0.25, 0.28]}
- {shape: box, centre: [28.026, 8.0], size: [1.2, 0.45, 0.75], yaw_deg: 90.0, colour: [0.6, 0.45, 0.3]}
- {shape: box, centre: [28.038, 9.2], size: [0.9, 0.45, 1.95], yaw_deg: 91.5, colour: [0.74, 0.74, 0.72]}
- {shape: cylinder, centre: [29.65, 18.5], radius: 0.25, length: 0.9, colour: [0.25, 0.25, 0.28]}
