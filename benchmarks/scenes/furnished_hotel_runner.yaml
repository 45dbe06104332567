# Furnished scene for benchmarks/eval_vp.py (hotel: carpet border bands and a central runner, room doors, consoles, radiators; right turn); format: src/corridor_world/README.md.
name: furnished_hotel_runner
description: 2.0 m wide, 2.7 m high, 30 m + right turn + 18 m; a dark red carpet with gold border bands 0.2-0.3
  m inside both walls round the turn and a purple central runner 0.6 m wide edged in gold, room doors on the left,
  console tables, radiators and a service trolley askew on the right.
width: 2.0
height: 2.7
turn: right
wall_colours: [beige, stripe, beige]
panel_length: 2.5
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 30.0
  window_side: right
  doors: [3.0, 8.0, 13.0, 18.0, 23.0, 28.0]
  windows:
  - [24.0, 27.0]
  columns: []
- start: [29.0, 0.0]
  direction: [0, -1]
  length: 18.0
  window_side: right
  doors: [4.0, 9.0, 14.0]
  windows:
  - [13.0, 16.0]
  columns: []
lights:
- [2.5, 0.0, 2.55]
- [7.5, 0.0, 2.55]
- [12.5, 0.0, 2.55]
- [17.5, 0.0, 2.55]
- [22.5, 0.0, 2.55]
- [27.5, 0.0, 2.55]
- [29.0, -2.5, 2.55]
- [29.0, -7.5, 2.55]
- [29.0, -12.5, 2.55]
- [29.0, -17.5, 2.55]
- [29.0, 0.0, 2.55]
materials:
  floor: [0.42, 0.16, 0.13]
  ceiling: [0.93, 0.92, 0.88]
  white: [0.9, 0.86, 0.78]
  end_wall: [0.82, 0.76, 0.62]
  door: [0.35, 0.22, 0.14]
  door_frame: [0.25, 0.16, 0.1]
  knob: [0.85, 0.72, 0.3]
  column: [0.8, 0.78, 0.74]
  window: [0.75, 0.88, 1.0]
  blind: [0.88, 0.87, 0.8]
  grille: [0.35, 0.35, 0.38]
  skirting: [0.2, 0.15, 0.12]
  beige: [0.85, 0.78, 0.62]
  stripe: [0.7, 0.6, 0.45]
include_sdl: furnished_hotel_runner.inc
props:
- {shape: box, centre: [5.5, -0.824], size: [1.0, 0.35, 0.8], colour: [0.42, 0.28, 0.18]}
- {shape: box, centre: [15.5, -0.824], size: [1.0, 0.35, 0.8], colour: [0.42, 0.28, 0.18]}
- {shape: box, centre: [28.176, -6.5], size: [1.0, 0.35, 0.8], yaw_deg: -90.0, colour: [0.42, 0.28, 0.18]}
- {shape: box, centre: [10.5, -0.949], size: [1.0, 0.1, 0.6], z: 0.12, colour: [0.88, 0.86, 0.82]}
- {shape: box, centre: [20.5, -0.949], size: [1.0, 0.1, 0.6], z: 0.12, colour: [0.88, 0.86, 0.82]}
- {shape: box, centre: [25.5, -0.949], size: [1.0, 0.1, 0.6], z: 0.12, colour: [0.88, 0.86, 0.82]}
- {shape: box, centre: [28.051, -11.0], size: [1.0, 0.1, 0.6], yaw_deg: -90.0, z: 0.12, colour: [0.88, 0.86, 0.82]}
- {shape: box, centre: [28.051, -14.5], size: [1.0, 0.1, 0.6], yaw_deg: -90.0, z: 0.12, colour: [0.88, 0.86, 0.82]}
- {shape: box, centre: [15.5, 0.639], size: [0.9, 0.5, 0.9], yaw_deg: 8.0, colour: [0.75, 0.75, 0.78]}
