# Furnished scene for benchmarks/eval_vp.py (hospital ward: pale low-contrast surfaces, coloured guide lines, handrails, radiators, beds; right turn); format: src/corridor_world/README.md.
name: furnished_hospital_ward
description: 2.7 m wide, 2.8 m high, 34 m + right turn + 24 m; pale floor, walls and ceiling (0.8 / 0.85-0.88 /
  0.92 grey), blue, green and yellow guide lines 0.3-0.6 m left of the centre line round the turn, handrails, radiators
  under the windows, benches, beds and a counter.
width: 2.7
height: 2.8
turn: right
wall_colours: [offwhite, palegreen]
panel_length: 6.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 34.0
  window_side: left
  doors: [4.0, 10.0, 16.0, 22.0, 28.0]
  windows:
  - [2.0, 5.0]
  - [8.0, 11.0]
  - [14.0, 17.0]
  - [20.0, 23.0]
  - [26.0, 29.0]
  columns: []
- start: [32.65, 0.0]
  direction: [0, -1]
  length: 24.0
  window_side: right
  doors: [4.0, 10.0, 16.0, 22.0]
  windows:
  - [5.0, 8.0]
  - [11.0, 14.0]
  - [17.0, 20.0]
  columns: []
lights:
- [2.5, 0.0, 2.65]
- [7.5, 0.0, 2.65]
- [12.5, 0.0, 2.65]
- [17.5, 0.0, 2.65]
- [22.5, 0.0, 2.65]
- [27.5, 0.0, 2.65]
- [32.5, 0.0, 2.65]
- [32.65, -2.5, 2.65]
- [32.65, -7.5, 2.65]
- [32.65, -12.5, 2.65]
- [32.65, -17.5, 2.65]
- [32.65, -22.5, 2.65]
- [32.65, 0.0, 2.65]
materials:
  floor: [0.8, 0.8, 0.78]
  ceiling: [0.92, 0.92, 0.9]
  white: [0.9, 0.9, 0.88]
  end_wall: [0.87, 0.87, 0.84]
  door: [0.82, 0.78, 0.7]
  door_frame: [0.8, 0.8, 0.78]
  knob: [0.7, 0.7, 0.72]
  column: [0.86, 0.86, 0.84]
  window: [0.75, 0.88, 1.0]
  blind: [0.9, 0.9, 0.88]
  grille: [0.35, 0.35, 0.38]
  skirting: [0.74, 0.74, 0.72]
  offwhite: [0.88, 0.88, 0.85]
  palegreen: [0.85, 0.88, 0.84]
include_sdl: furnished_hospital_ward.inc
props:
- {shape: box, centre: [3.5, 1.299], size: [1.4, 0.1, 0.6], z: 0.12, colour: [0.86, 0.86, 0.84]}
- {shape: box, centre: [9.5, 1.299], size: [1.4, 0.1, 0.6], z: 0.12, colour: [0.86, 0.86, 0.84]}
- {shape: box, centre: [15.5, 1.299], size: [1.4, 0.1, 0.6], z: 0.12, colour: [0.86, 0.86, 0.84]}
- {shape: box, centre: [21.5, 1.299], size: [1.4, 0.1, 0.6], z: 0.12, colour: [0.86, 0.86, 0.84]}
- {shape: box, centre: [27.5, 1.299], size: [1.4, 0.1, 0.6], z: 0.12, colour: [0.86, 0.86, 0.84]}
- {shape: box, centre: [31.351, -6.5], size: [1.4, 0.1, 0.6], yaw_deg: -90.0, z: 0.12, colour: [0.86, 0.86, 0.84]}
- {shape: box, centre: [31.351, -12.5], size: [1.4, 0.1, 0.6], yaw_deg: -90.0, z: 0.12, colour: [0.86, 0.86, 0.84]}
- {shape: box, centre: [31.351, -18.5], size: [1.4, 0.1, 0.6], yaw_deg: -90.0, z: 0.12, colour: [0.86, 0.86, 0.84]}
- {shape: cylinder, centre: [2.0, -1.28], radius: 0.025, length: 2.8, axis: horizontal, yaw_deg: 0.0, z: 0.85, colour: [0.78, 0.8, 0.8]}
- {shape: cylinder, centre: [7.0, -1.28], radius: 0.025, length: 4.8, axis: horizontal, yaw_deg: 0.0, z: 0.85, colour: [0.78, 0.8, 0.8]}
- {shape: cylinder, centre: [13.0, -1.28], radius: 0.025, length: 4.8, axis: horizontal, yaw_deg: 0.0, z: 0.85, colour: [0.78, 0.8, 0.8]}
- {shape: cylinder, centre: [19.0, -1.28], radius: 0.025, length: 4.8, axis: horizontal, yaw_deg: 0.0, z: 0.85, colour: [0.78, 0.8, 0.8]}
- {shape: cylinder, centre: [25.0, -1.28], radius: 0.025, length: 4.8, axis: horizontal, yaw_deg: 0.0, z: 0.85, colour: [0.78, 0.8, 0.8]}
- {shape: cylinder, centre: [29.9, -1.28], radius: 0.025, length: 2.6, axis: horizontal, yaw_deg: 0.0, z: 0.85, colour: [0.78, 0.8, 0.8]}
- {shape: cylinder, centre: [33.93, -1.8], radius: 0.025, length: 3.2, axis: horizontal, yaw_deg: -90.0, z: 0.85, colour: [0.78, 0.8, 0.8]}
- {shape: cylinder, centre: [33.93, -7.0], radius: 0.025, length: 4.8, axis: horizontal, yaw_deg: -90.0, z: 0.85, colour: [0.78, 0.8, 0.8]}
- {shape: cylinder, centre: [33.93, -13.0], radius: 0.025, length: 4.8, axis: horizontal, yaw_deg: -90.0, z: 0.85, colour: [0.78, 0.8, 0.8]}
- {shape: cylinder, centre: [33.93, -19.0], radius: 0.025, length: 4.8, axis: horizontal, yaw_deg: -90.0, z: 0.85, colour: [0.78, 0.8, 0.8]}
- {shape: cylinder, centre: [33.93, -23.25], radius: 0.025, length: 1.3, axis: horizontal, yaw_deg: -90.0, z: 0.85, colour: [0.78, 0.8, 0.8]}
- {shape: box, centre: [7.0, -0.7], size: [2.1, 0.95, 0.65], yaw_deg: 3.0, colour: [0.82, 0.84, 0.86]}
- {shape: box, centre: [19.0, -0.718], size: [2.1, 0.95, 0.65], yaw_deg: -2.0, colour: [0.82, 0.84, 0.86]}
- {shape: box, centre: [25.0, -1.024], size: [1.6, 0.45, 0.45], colour: [0.55, 0.62, 0.7]}
- {shape: box, centre: [33.674, -7.0], size: [1.6, 0.45, 0.45], yaw_deg: -90.0, colour: [0.55, 0.62, 0.7]}
- {shape: box, centre: [33.646, -13.0], size: [1.6, 0.45, 0.45], yaw_deg: -88.0, colour: [0.55, 0.62, 0.7]}
- {shape: box, centre: [31.601, -9.5], size: [2.0, 0.6, 1.05], yaw_deg: -90.0, colour: [0.8, 0.8, 0.76]}
- {shape: cylinder, centre: [33.55, -19.5], radius: 0.22, length: 0.7, colour: [0.75, 0.78, 0.8]}
