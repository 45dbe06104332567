# Furnished scene for benchmarks/eval_vp.py (library: bookshelves on both walls in staggered runs with gaps, some askew; right turn); format: src/corridor_world/README.md.
name: furnished_library_stacks
description: 3.0 m wide, 3.0 m high, 34 m + right turn + 22 m; bookshelves 0.4 m deep, 2.0 m high in runs of four
  0.9 m units along both walls, staggered by 2.5 m (1.4 m gaps with windows and doors), reading tables and a book
  trolley askew, blue carpet.
width: 3.0
height: 3.0
turn: right
wall_colours: [cream, olive, cream]
panel_length: 5.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 34.0
  window_side: left
  doors: [7.8, 17.8, 27.8]
  windows:
  - [4.8, 5.8]
  - [9.8, 10.8]
  - [14.8, 15.8]
  - [19.8, 20.8]
  - [24.8, 25.8]
  columns: []
- start: [32.5, 0.0]
  direction: [0, -1]
  length: 22.0
  window_side: left
  doors: [10.8, 15.8]
  windows:
  - [7.8, 8.8]
  - [12.8, 13.8]
  columns: []
lights:
- [2.5, 0.0, 2.85]
- [7.5, 0.0, 2.85]
- [12.5, 0.0, 2.85]
- [17.5, 0.0, 2.85]
- [22.5, 0.0, 2.85]
- [27.5, 0.0, 2.85]
- [32.5, 0.0, 2.85]
- [32.5, -2.5, 2.85]
- [32.5, -7.5, 2.85]
- [32.5, -12.5, 2.85]
- [32.5, -17.5, 2.85]
- [32.5, 0.0, 2.85]
materials:
  floor: [0.33, 0.38, 0.5]
  ceiling: [0.93, 0.93, 0.92]
  white: [0.92, 0.92, 0.9]
  end_wall: [0.85, 0.82, 0.74]
  door: [0.45, 0.3, 0.18]
  door_frame: [0.28, 0.18, 0.1]
  knob: [0.85, 0.72, 0.3]
  column: [0.8, 0.78, 0.74]
  window: [0.75, 0.88, 1.0]
  blind: [0.88, 0.87, 0.8]
  grille: [0.35, 0.35, 0.38]
  skirting: [0.2, 0.15, 0.12]
  cream: [0.88, 0.84, 0.72]
  olive: [0.55, 0.58, 0.42]
props:
- {shape: box, centre: [1.45, 1.299], size: [0.9, 0.4, 2.0], colour: [0.5, 0.33, 0.2]}
- {shape: box, centre: [2.35, 1.299], size: [0.9, 0.4, 2.0], colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [3.25, 1.299], size: [0.9, 0.4, 2.0], colour: [0.47, 0.31, 0.19]}
- {shape: box, centre: [4.15, 1.299], size: [0.9, 0.4, 2.0], colour: [0.52, 0.36, 0.22]}
- {shape: box, centre: [6.45, 1.299], size: [0.9, 0.4, 2.0], colour: [0.5, 0.33, 0.2]}
- {shape: box, centre: [7.35, 1.299], size: [0.9, 0.4, 2.0], colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [8.25, 1.299], size: [0.9, 0.4, 2.0], colour: [0.47, 0.31, 0.19]}
- {shape: box, centre: [9.15, 1.299], size: [0.9, 0.4, 2.0], colour: [0.52, 0.36, 0.22]}
- {shape: box, centre: [12.8, 1.252], size: [3.6, 0.4, 2.0], yaw_deg: 1.5, colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [16.45, 1.299], size: [0.9, 0.4, 2.0], colour: [0.5, 0.33, 0.2]}
- {shape: box, centre: [17.35, 1.299], size: [0.9, 0.4, 2.0], colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [18.25, 1.299], size: [0.9, 0.4, 2.0], colour: [0.47, 0.31, 0.19]}
- {shape: box, centre: [19.15, 1.299], size: [0.9, 0.4, 2.0], colour: [0.52, 0.36, 0.22]}
- {shape: box, centre: [21.45, 1.299], size: [0.9, 0.4, 2.0], colour: [0.5, 0.33, 0.2]}
- {shape: box, centre: [22.35, 1.299], size: [0.9, 0.4, 2.0], colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [23.25, 1.299], size: [0.9, 0.4, 2.0], colour: [0.47, 0.31, 0.19]}
- {shape: box, centre: [24.15, 1.299], size: [0.9, 0.4, 2.0], colour: [0.52, 0.36, 0.22]}
- {shape: box, centre: [26.45, 1.299], size: [0.9, 0.4, 2.0], colour: [0.5, 0.33, 0.2]}
- {shape: box, centre: [27.35, 1.299], size: [0.9, 0.4, 2.0], colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [28.25, 1.299], size: [0.9, 0.4, 2.0], colour: [0.47, 0.31, 0.19]}
- {shape: box, centre: [29.15, 1.299], size: [0.9, 0.4, 2.0], colour: [0.52, 0.36, 0.22]}
- {shape: box, centre: [3.95, -1.299], size: [0.9, 0.4, 2.0], colour: [0.5, 0.33, 0.2]}
- {shape: box, centre: [4.85, -1.299], size: [0.9, 0.4, 2.0], colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [5.75, -1.299], size: [0.9, 0.4, 2.0], colour: [0.47, 0.31, 0.19]}
- {shape: box, centre: [6.65, -1.299], size: [0.9, 0.4, 2.0], colour: [0.52, 0.36, 0.22]}
- {shape: box, centre: [8.95, -1.299], size: [0.9, 0.4, 2.0], colour: [0.5, 0.33, 0.2]}
- {shape: box, centre: [9.85, -1.299], size: [0.9, 0.4, 2.0], colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [10.75, -1.299], size: [0.9, 0.4, 2.0], colour: [0.47, 0.31, 0.19]}
- {shape: box, centre: [11.65, -1.299], size: [0.9, 0.4, 2.0], colour: [0.52, 0.36, 0.22]}
- {shape: box, centre: [13.95, -1.299], size: [0.9, 0.4, 2.0], colour: [0.5, 0.33, 0.2]}
- {shape: box, centre: [14.85, -1.299], size: [0.9, 0.4, 2.0], colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [15.75, -1.299], size: [0.9, 0.4, 2.0], colour: [0.47, 0.31, 0.19]}
- {shape: box, centre: [16.65, -1.299], size: [0.9, 0.4, 2.0], colour: [0.52, 0.36, 0.22]}
- {shape: box, centre: [20.3, -1.252], size: [3.6, 0.4, 2.0], yaw_deg: -1.5, colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [23.95, -1.299], size: [0.9, 0.4, 2.0], colour: [0.5, 0.33, 0.2]}
- {shape: box, centre: [24.85, -1.299], size: [0.9, 0.4, 2.0], colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [25.75, -1.299], size: [0.9, 0.4, 2.0], colour: [0.47, 0.31, 0.19]}
- {shape: box, centre: [26.65, -1.299], size: [0.9, 0.4, 2.0], colour: [0.52, 0.36, 0.22]}
- {shape: box, centre: [33.799, -4.45], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.5, 0.33, 0.2]}
- {shape: box, centre: [33.799, -5.35], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [33.799, -6.25], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.47, 0.31, 0.19]}
- {shape: box, centre: [33.799, -7.15], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.52, 0.36, 0.22]}
- {shape: box, centre: [33.799, -9.45], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.5, 0.33, 0.2]}
- {shape: box, centre: [33.799, -10.35], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [33.799, -11.25], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.47, 0.31, 0.19]}
- {shape: box, centre: [33.799, -12.15], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.52, 0.36, 0.22]}
- {shape: box, centre: [33.736, -15.8], size: [3.6, 0.4, 2.0], yaw_deg: -88.0, colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [31.201, -6.95], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.5, 0.33, 0.2]}
- {shape: box, centre: [31.201, -7.85], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [31.201, -8.75], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.47, 0.31, 0.19]}
- {shape: box, centre: [31.201, -9.65], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.52, 0.36, 0.22]}
- {shape: box, centre: [31.201, -11.95], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.5, 0.33, 0.2]}
- {shape: box, centre: [31.201, -12.85], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [31.201, -13.75], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.47, 0.31, 0.19]}
- {shape: box, centre: [31.201, -14.65], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.52, 0.36, 0.22]}
- {shape: box, centre: [31.201, -16.95], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.5, 0.33, 0.2]}
- {shape: box, centre: [31.201, -17.85], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.55, 0.38, 0.24]}
- {shape: box, centre: [31.201, -18.75], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.47, 0.31, 0.19]}
- {shape: box, centre: [31.201, -19.65], size: [0.9, 0.4, 2.0], yaw_deg: -90.0, colour: [0.52, 0.36, 0.22]}
- {shape: box, centre: [10.3, 0.35], size: [1.6, 0.8, 0.75], yaw_deg: 7.0, colour: [0.62, 0.48, 0.32]}
- {shape: box, centre: [20.5, -0.4], size: [1.6, 0.8, 0.75], yaw_deg: -5.0, colour: [0.62, 0.48, 0.32]}
- {shape: box, centre: [32.7, -12.0], size: [1.6, 0.8, 0.75], yaw_deg: -80.0, colour: [0.62, 0.48, 0.32]}
- {shape: box, centre: [25.3, 0.6], size: [1.0, 0.45, 1.0], yaw_deg: 15.0, colour: [0.4, 0.42, 0.45]}
