# Furnished scene for benchmarks/eval_vp.py (3.5 m lobby: dark tile-border bands, benches, planters, reception desk; left turn); format: src/corridor_world/README.md.
name: furnished_wide_lobby
description: 3.5 m wide, 3.5 m high, 36 m + left turn + 22 m; a beige stone floor with a dark border band 0.3-0.45
  m and a thin line 0.6 m inside both walls round the turn, benches under the windows, planters, a reception desk,
  doors on the left.
width: 3.5
height: 3.5
turn: left
wall_colours: [sand, terracotta, sand]
panel_length: 5.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 36.0
  window_side: right
  doors: [3.0, 12.0, 21.0, 30.0]
  windows:
  - [1.0, 5.0]
  - [6.0, 10.0]
  - [11.0, 15.0]
  - [16.0, 20.0]
  - [21.0, 25.0]
  - [26.0, 30.0]
  - [31.0, 35.0]
  columns: [5.5, 10.5, 15.5, 20.5, 25.5, 30.5]
- start: [34.25, 0.0]
  direction: [0, 1]
  length: 22.0
  window_side: right
  doors: [6.0, 14.0]
  windows:
  - [1.0, 5.0]
  - [6.0, 10.0]
  - [11.0, 15.0]
  - [16.0, 20.0]
  columns: [5.5, 10.5, 15.5]
lights:
- [2.5, 0.0, 3.35]
- [7.5, 0.0, 3.35]
- [12.5, 0.0, 3.35]
- [17.5, 0.0, 3.35]
- [22.5, 0.0, 3.35]
- [27.5, 0.0, 3.35]
- [32.5, 0.0, 3.35]
- [34.25, 2.5, 3.35]
- [34.25, 7.5, 3.35]
- [34.25, 12.5, 3.35]
- [34.25, 17.5, 3.35]
- [34.25, 0.0, 3.35]
materials:
  floor: [0.78, 0.73, 0.64]
  ceiling: [0.93, 0.93, 0.92]
  white: [0.92, 0.92, 0.9]
  end_wall: [0.85, 0.82, 0.74]
  door: [0.5, 0.32, 0.18]
  door_frame: [0.28, 0.18, 0.1]
  knob: [0.85, 0.72, 0.3]
  column: [0.82, 0.78, 0.7]
  window: [0.75, 0.88, 1.0]
  blind: [0.88, 0.87, 0.8]
  grille: [0.35, 0.35, 0.38]
  skirting: [0.2, 0.15, 0.12]
  sand: [0.85, 0.8, 0.7]
  terracotta: [0.72, 0.45, 0.35]
include_sdl: furnished_wide_lobby.inc
props:
- {shape: box, centre: [3.0, -1.499], size: [1.8, 0.5, 0.45], colour: [0.45, 0.32, 0.2]}
- {shape: box, centre: [8.0, -1.46], size: [1.8, 0.5, 0.45], yaw_deg: 2.5, colour: [0.45, 0.32, 0.2]}
- {shape: box, centre: [13.0, -1.499], size: [1.8, 0.5, 0.45], colour: [0.45, 0.32, 0.2]}
- {shape: box, centre: [18.0, -1.452], size: [1.8, 0.5, 0.45], yaw_deg: -3.0, colour: [0.45, 0.32, 0.2]}
- {shape: box, centre: [23.0, -1.499], size: [1.8, 0.5, 0.45], colour: [0.45, 0.32, 0.2]}
- {shape: box, centre: [28.0, -1.499], size: [1.8, 0.5, 0.45], colour: [0.45, 0.32, 0.2]}
- {shape: box, centre: [35.749, 3.0], size: [1.8, 0.5, 0.45], yaw_deg: 90.0, colour: [0.45, 0.32, 0.2]}
- {shape: box, centre: [35.749, 13.0], size: [1.8, 0.5, 0.45], yaw_deg: 90.0, colour: [0.45, 0.32, 0.2]}
- {shape: cylinder, centre: [5.5, -1.2], radius: 0.3, length: 0.9, colour: [0.5, 0.5, 0.48]}
- {shape: cylinder, centre: [15.5, -1.2], radius: 0.3, length: 0.9, colour: [0.5, 0.5, 0.48]}
- {shape: cylinder, centre: [25.5, -1.2], radius: 0.3, length: 0.9, colour: [0.5, 0.5, 0.48]}
- {shape: cylinder, centre: [35.45, 10.5], radius: 0.3, length: 0.9, colour: [0.5, 0.5, 0.48]}
- {shape: box, centre: [7.5, 1.399], size: [2.4, 0.7, 1.1], colour: [0.55, 0.4, 0.28]}
- {shape: box, centre: [17.0, 0.35], size: [1.8, 0.6, 0.45], yaw_deg: 8.0, colour: [0.45, 0.32, 0.2]}
- {shape: cylinder, centre: [26.0, 1.3], radius: 0.3, length: 0.9, colour: [0.5, 0.5, 0.48]}
- {shape: box, centre: [32.786, 10.0], size: [2.0, 0.5, 0.45], yaw_deg: 88.0, colour: [0.45, 0.32, 0.2]}
