# Furnished scene for benchmarks/eval_vp.py (school hallway: lockers hide the right junction for 14 m, benches, radiators; left turn); format: src/corridor_world/README.md.
name: furnished_school_lockers
description: 2.4 m wide, 3.0 m high, 32 m + left turn + 22 m; blue lockers (0.45 m deep, 1.85 m high) along the
  right wall from x 6 to 20 and the second corridor's left wall from 8 to 14 m, benches in front, radiators under
  the windows, classroom doors on the left.
width: 2.4
height: 3.0
turn: left
wall_colours: [cream, sage]
panel_length: 5.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 32.0
  window_side: right
  doors: [3.0, 11.0, 19.0, 27.0]
  windows:
  - [1.0, 4.0]
  - [22.0, 25.0]
  - [26.5, 29.5]
  columns: [21.0, 26.0]
- start: [30.8, 0.0]
  direction: [0, 1]
  length: 22.0
  window_side: right
  doors: [5.0, 17.0]
  windows:
  - [3.5, 6.5]
  - [9.0, 12.0]
  - [14.5, 17.5]
  columns: [8.0, 13.25, 18.5]
lights:
- [2.5, 0.0, 2.85]
- [7.5, 0.0, 2.85]
- [12.5, 0.0, 2.85]
- [17.5, 0.0, 2.85]
- [22.5, 0.0, 2.85]
- [27.5, 0.0, 2.85]
- [30.8, 2.5, 2.85]
- [30.8, 7.5, 2.85]
- [30.8, 12.5, 2.85]
- [30.8, 17.5, 2.85]
- [30.8, 0.0, 2.85]
materials:
  floor: [0.48, 0.52, 0.44]
  ceiling: [0.93, 0.93, 0.92]
  white: [0.92, 0.92, 0.9]
  end_wall: [0.85, 0.82, 0.74]
  door: [0.55, 0.38, 0.2]
  door_frame: [0.28, 0.18, 0.1]
  knob: [0.85, 0.72, 0.3]
  column: [0.8, 0.78, 0.74]
  window: [0.75, 0.88, 1.0]
  blind: [0.88, 0.87, 0.8]
  grille: [0.35, 0.35, 0.38]
  skirting: [0.2, 0.15, 0.12]
  cream: [0.9, 0.85, 0.7]
  sage: [0.6, 0.72, 0.58]
props:
- {shape: box, centre: [6.5, -0.974], size: [1.0, 0.45, 1.85], colour: [0.2, 0.35, 0.65]}
- {shape: box, centre: [7.5, -0.974], size: [1.0, 0.45, 1.85], colour: [0.22, 0.4, 0.7]}
- {shape: box, centre: [8.5, -0.974], size: [1.0, 0.45, 1.85], colour: [0.2, 0.35, 0.65]}
- {shape: box, centre: [9.5, -0.974], size: [1.0, 0.45, 1.85], colour: [0.7, 0.2, 0.18]}
- {shape: box, centre: [10.5, -0.974], size: [1.0, 0.45, 1.85], colour: [0.2, 0.35, 0.65]}
- {shape: box, centre: [11.5, -0.974], size: [1.0, 0.45, 1.85], colour: [0.22, 0.4, 0.7]}
- {shape: box, centre: [12.5, -0.974], size: [1.0, 0.45, 1.85], colour: [0.2, 0.35, 0.65]}
- {shape: box, centre: [13.5, -0.974], size: [1.0, 0.45, 1.85], colour: [0.7, 0.2, 0.18]}
- {shape: box, centre: [14.5, -0.974], size: [1.0, 0.45, 1.85], colour: [0.2, 0.35, 0.65]}
- {shape: box, centre: [15.5, -0.974], size: [1.0, 0.45, 1.85], colour: [0.22, 0.4, 0.7]}
- {shape: box, centre: [16.5, -0.974], size: [1.0, 0.45, 1.85], colour: [0.2, 0.35, 0.65]}
- {shape: box, centre: [17.5, -0.974], size: [1.0, 0.45, 1.85], colour: [0.7, 0.2, 0.18]}
- {shape: box, centre: [18.5, -0.974], size: [1.0, 0.45, 1.85], colour: [0.2, 0.35, 0.65]}
- {shape: box, centre: [19.5, -0.974], size: [1.0, 0.45, 1.85], colour: [0.22, 0.4, 0.7]}
- {shape: box, centre: [29.826, 8.5], size: [1.0, 0.45, 1.85], yaw_deg: 90.0, colour: [0.2, 0.35, 0.65]}
- {shape: box, centre: [29.826, 9.5], size: [1.0, 0.45, 1.85], yaw_deg: 90.0, colour: [0.22, 0.4, 0.7]}
- {shape: box, centre: [29.826, 10.5], size: [1.0, 0.45, 1.85], yaw_deg: 90.0, colour: [0.2, 0.35, 0.65]}
- {shape: box, centre: [29.826, 11.5], size: [1.0, 0.45, 1.85], yaw_deg: 90.0, colour: [0.7, 0.2, 0.18]}
- {shape: box, centre: [29.826, 12.5], size: [1.0, 0.45, 1.85], yaw_deg: 90.0, colour: [0.2, 0.35, 0.65]}
- {shape: box, centre: [29.826, 13.5], size: [1.0, 0.45, 1.85], yaw_deg: 90.0, colour: [0.22, 0.4, 0.7]}
- {shape: box, centre: [10.0, -0.574], size: [1.6, 0.35, 0.45], colour: [0.62, 0.48, 0.3]}
- {shape: box, centre: [16.0, -0.54], size: [1.6, 0.35, 0.45], yaw_deg: 4.0, colour: [0.62, 0.48, 0.3]}
- {shape: box, centre: [30.23, 11.0], size: [1.6, 0.35, 0.45], yaw_deg: 87.0, colour: [0.62, 0.48, 0.3]}
- {shape: box, centre: [2.5, -1.149], size: [1.2, 0.1, 0.6], z: 0.12, colour: [0.9, 0.9, 0.88]}
- {shape: box, centre: [23.5, -1.149], size: [1.2, 0.1, 0.6], z: 0.12, colour: [0.9, 0.9, 0.88]}
- {shape: box, centre: [28.0, -1.149], size: [1.2, 0.1, 0.6], z: 0.12, colour: [0.9, 0.9, 0.88]}
- {shape: box, centre: [31.949, 5.0], size: [1.2, 0.1, 0.6], yaw_deg: 90.0, z: 0.12, colour: [0.9, 0.9, 0.88]}
- {shape: box, centre: [31.949, 10.5], size: [1.2, 0.1, 0.6], yaw_deg: 90.0, z: 0.12, colour: [0.9, 0.9, 0.88]}
- {shape: box, centre: [31.949, 16.0], size: [1.2, 0.1, 0.6], yaw_deg: 90.0, z: 0.12, colour: [0.9, 0.9, 0.88]}
- {shape: box, centre: [7.0, 0.964], size: [0.6, 0.45, 0.75], yaw_deg: 2.0, colour: [0.55, 0.55, 0.52]}
- {shape: cylinder, centre: [24.5, 0.95], radius: 0.2, length: 0.6, colour: [0.2, 0.45, 0.25]}
