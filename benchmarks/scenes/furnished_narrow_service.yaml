# Furnished scene for benchmarks/eval_vp.py (1.6 m service corridor: radiators, low pipes, lane lines inside both walls; right turn); format: src/corridor_world/README.md.
name: furnished_narrow_service
description: 1.6 m wide, 2.6 m high, 28 m + right turn + 18 m; radiators (0.1 m deep) on the left, two low pipes
  along the right wall, shallow electrical boxes high on the right, yellow lane lines 0.25 m inside both walls round
  the turn, service doors.
width: 1.6
height: 2.6
turn: right
wall_colours: [concrete]
panel_length: 4.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 28.0
  window_side: right
  doors: [5.0, 13.0, 21.0]
  windows: []
  columns: [6.0, 14.0, 22.0]
- start: [27.2, 0.0]
  direction: [0, -1]
  length: 18.0
  window_side: right
  doors: [4.0, 12.0]
  windows: []
  columns: [8.0, 15.0]
lights:
- [2.5, 0.0, 2.45]
- [7.5, 0.0, 2.45]
- [12.5, 0.0, 2.45]
- [17.5, 0.0, 2.45]
- [22.5, 0.0, 2.45]
- [27.5, 0.0, 2.45]
- [27.2, -2.5, 2.45]
- [27.2, -7.5, 2.45]
- [27.2, -12.5, 2.45]
- [27.2, -17.5, 2.45]
- [27.2, 0.0, 2.45]
materials:
  floor: [0.42, 0.43, 0.45]
  ceiling: [0.72, 0.72, 0.7]
  white: [0.7, 0.7, 0.68]
  end_wall: [0.65, 0.64, 0.6]
  door: [0.35, 0.42, 0.5]
  door_frame: [0.25, 0.25, 0.27]
  knob: [0.85, 0.72, 0.3]
  column: [0.6, 0.6, 0.58]
  window: [0.75, 0.88, 1.0]
  blind: [0.88, 0.87, 0.8]
  grille: [0.35, 0.35, 0.38]
  skirting: [0.25, 0.25, 0.25]
  concrete: [0.62, 0.62, 0.6]
include_sdl: furnished_narrow_service.inc
props:
- {shape: box, centre: [2.5, 0.749], size: [1.2, 0.1, 0.6], z: 0.15, colour: [0.85, 0.85, 0.82]}
- {shape: box, centre: [8.5, 0.749], size: [1.2, 0.1, 0.6], z: 0.15, colour: [0.85, 0.85, 0.82]}
- {shape: box, centre: [10.5, 0.749], size: [1.2, 0.1, 0.6], z: 0.15, colour: [0.85, 0.85, 0.82]}
- {shape: box, centre: [16.5, 0.749], size: [1.2, 0.1, 0.6], z: 0.15, colour: [0.85, 0.85, 0.82]}
- {shape: box, centre: [18.5, 0.749], size: [1.2, 0.1, 0.6], z: 0.15, colour: [0.85, 0.85, 0.82]}
- {shape: box, centre: [24.5, 0.749], size: [1.2, 0.1, 0.6], z: 0.15, colour: [0.85, 0.85, 0.82]}
- {shape: box, centre: [27.949, -7.0], size: [1.2, 0.1, 0.6], yaw_deg: -90.0, z: 0.15, colour: [0.85, 0.85, 0.82]}
- {shape: box, centre: [27.949, -9.5], size: [1.2, 0.1, 0.6], yaw_deg: -90.0, z: 0.15, colour: [0.85, 0.85, 0.82]}
- {shape: box, centre: [27.949, -15.0], size: [1.2, 0.1, 0.6], yaw_deg: -90.0, z: 0.15, colour: [0.85, 0.85, 0.82]}
- {shape: cylinder, centre: [3.05, -0.7499], radius: 0.05, length: 5.5, axis: horizontal, yaw_deg: 0.0, z: 0.25, colour: [0.7, 0.2, 0.15]}
- {shape: cylinder, centre: [3.05, -0.7599], radius: 0.04, length: 5.5, axis: horizontal, yaw_deg: 0.0, z: 0.45, colour: [0.75, 0.77, 0.8]}
- {shape: cylinder, centre: [10.0, -0.7499], radius: 0.05, length: 7.6, axis: horizontal, yaw_deg: 0.0, z: 0.25, colour: [0.7, 0.2, 0.15]}
- {shape: cylinder, centre: [10.0, -0.7599], radius: 0.04, length: 7.6, axis: horizontal, yaw_deg: 0.0, z: 0.45, colour: [0.75, 0.77, 0.8]}
- {shape: cylinder, centre: [18.0, -0.7499], radius: 0.05, length: 7.6, axis: horizontal, yaw_deg: 0.0, z: 0.25, colour: [0.7, 0.2, 0.15]}
- {shape: cylinder, centre: [18.0, -0.7599], radius: 0.04, length: 7.6, axis: horizontal, yaw_deg: 0.0, z: 0.45, colour: [0.75, 0.77, 0.8]}
- {shape: cylinder, centre: [24.25, -0.7499], radius: 0.05, length: 4.1, axis: horizontal, yaw_deg: 0.0, z: 0.25, colour: [0.7, 0.2, 0.15]}
- {shape: cylinder, centre: [24.25, -0.7599], radius: 0.04, length: 4.1, axis: horizontal, yaw_deg: 0.0, z: 0.45, colour: [0.75, 0.77, 0.8]}
- {shape: cylinder, centre: [26.4501, -4.35], radius: 0.05, length: 6.9, axis: horizontal, yaw_deg: -90.0, z: 0.25, colour: [0.7, 0.2, 0.15]}
- {shape: cylinder, centre: [26.4401, -4.35], radius: 0.04, length: 6.9, axis: horizontal, yaw_deg: -90.0, z: 0.45, colour: [0.75, 0.77, 0.8]}
- {shape: cylinder, centre: [26.4501, -11.5], radius: 0.05, length: 6.6, axis: horizontal, yaw_deg: -90.0, z: 0.25, colour: [0.7, 0.2, 0.15]}
- {shape: cylinder, centre: [26.4401, -11.5], radius: 0.04, length: 6.6, axis: horizontal, yaw_deg: -90.0, z: 0.45, colour: [0.75, 0.77, 0.8]}
- {shape: cylinder, centre: [26.4501, -16.55], radius: 0.05, length: 2.7, axis: horizontal, yaw_deg: -90.0, z: 0.25, colour: [0.7, 0.2, 0.15]}
- {shape: cylinder, centre: [26.4401, -16.55], radius: 0.04, length: 2.7, axis: horizontal, yaw_deg: -90.0, z: 0.45, colour: [0.75, 0.77, 0.8]}
- {shape: box, centre: [10.0, -0.699], size: [0.6, 0.2, 0.8], z: 1.2, colour: [0.55, 0.57, 0.6]}
- {shape: box, centre: [18.0, -0.699], size: [0.6, 0.2, 0.8], z: 1.2, colour: [0.55, 0.57, 0.6]}
- {shape: box, centre: [26.501, -11.0], size: [0.6, 0.2, 0.8], yaw_deg: -90.0, z: 1.2, colour: [0.55, 0.57, 0.6]}
- {shape: box, centre: [26.0, 0.469], size: [0.6, 0.5, 0.5], yaw_deg: 6.0, colour: [0.3, 0.3, 0.7]}
