# Furnished scene for benchmarks/eval_vp.py (pale low-contrast gallery: benches, plinths, muted paintings, no windows; left turn); format: src/corridor_world/README.md.
name: furnished_pale_gallery
description: 2.6 m wide, 3.2 m high, 30 m + left turn + 24 m; walls, floor and ceiling of similar pale greys, pale
  skirting, pilasters on the right, gallery benches on the centre line, plinths and muted paintings on the walls,
  no windows.
width: 2.6
height: 3.2
turn: left
wall_colours: [pale1, pale2]
panel_length: 6.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 30.0
  window_side: right
  doors: [26.0]
  windows: []
  columns: [5.0, 10.0, 15.0, 20.0, 25.0]
- start: [28.7, 0.0]
  direction: [0, 1]
  length: 24.0
  window_side: right
  doors: [20.0]
  windows: []
  columns: [6.0, 12.0, 18.0]
lights:
- [2.5, 0.0, 3.05]
- [7.5, 0.0, 3.05]
- [12.5, 0.0, 3.05]
- [17.5, 0.0, 3.05]
- [22.5, 0.0, 3.05]
- [27.5, 0.0, 3.05]
- [28.7, 2.5, 3.05]
- [28.7, 7.5, 3.05]
- [28.7, 12.5, 3.05]
- [28.7, 17.5, 3.05]
- [28.7, 22.5, 3.05]
- [28.7, 0.0, 3.05]
materials:
  floor: [0.8, 0.8, 0.79]
  ceiling: [0.9, 0.9, 0.9]
  white: [0.9, 0.9, 0.88]
  end_wall: [0.88, 0.88, 0.86]
  door: [0.82, 0.8, 0.76]
  door_frame: [0.84, 0.84, 0.82]
  knob: [0.75, 0.75, 0.75]
  column: [0.88, 0.88, 0.86]
  window: [0.75, 0.88, 1.0]
  blind: [0.88, 0.87, 0.8]
  grille: [0.35, 0.35, 0.38]
  skirting: [0.82, 0.82, 0.8]
  pale1: [0.87, 0.87, 0.85]
  pale2: [0.9, 0.89, 0.86]
props:
- {shape: box, centre: [8.0, 0.0], size: [1.6, 0.45, 0.45], colour: [0.76, 0.72, 0.64]}
- {shape: box, centre: [18.0, 0.0], size: [1.6, 0.45, 0.45], colour: [0.76, 0.72, 0.64]}
- {shape: box, centre: [28.7, 9.0], size: [1.6, 0.45, 0.45], yaw_deg: 90.0, colour: [0.76, 0.72, 0.64]}
- {shape: box, centre: [28.7, 16.0], size: [1.6, 0.45, 0.45], yaw_deg: 93.0, colour: [0.76, 0.72, 0.64]}
- {shape: box, centre: [5.5, 0.749], size: [0.5, 0.5, 0.95], colour: [0.88, 0.88, 0.86]}
- {shape: box, centre: [13.0, 0.749], size: [0.5, 0.5, 0.95], colour: [0.88, 0.88, 0.86]}
- {shape: box, centre: [12.5, -0.749], size: [0.5, 0.5, 0.95], colour: [0.88, 0.88, 0.86]}
- {shape: box, centre: [27.951, 13.0], size: [0.5, 0.5, 0.95], yaw_deg: 90.0, colour: [0.88, 0.88, 0.86]}
- {shape: box, centre: [29.449, 15.0], size: [0.5, 0.5, 0.95], yaw_deg: 90.0, colour: [0.88, 0.88, 0.86]}
- {shape: box, centre: [2.8, 1.284], size: [1.6, 0.03, 1.0], z: 1.25, colour: [0.62, 0.6, 0.55]}
- {shape: box, centre: [8.0, 1.284], size: [2.0, 0.03, 1.0], z: 1.25, colour: [0.55, 0.6, 0.62]}
- {shape: box, centre: [11.5, 1.284], size: [1.0, 0.03, 0.7], z: 1.25, colour: [0.68, 0.62, 0.55]}
- {shape: box, centre: [17.0, 1.284], size: [2.0, 0.03, 1.0], z: 1.25, colour: [0.6, 0.64, 0.58]}
- {shape: box, centre: [22.0, 1.284], size: [3.0, 0.03, 1.0], z: 1.25, colour: [0.62, 0.6, 0.55]}
- {shape: box, centre: [3.0, -1.284], size: [2.0, 0.03, 1.0], z: 1.25, colour: [0.55, 0.6, 0.62]}
- {shape: box, centre: [7.5, -1.284], size: [2.0, 0.03, 1.0], z: 1.25, colour: [0.68, 0.62, 0.55]}
- {shape: box, centre: [17.5, -1.284], size: [2.0, 0.03, 1.0], z: 1.25, colour: [0.6, 0.64, 0.58]}
- {shape: box, centre: [22.5, -1.284], size: [3.0, 0.03, 1.0], z: 1.25, colour: [0.62, 0.6, 0.55]}
- {shape: box, centre: [27.416, 5.0], size: [2.0, 0.03, 1.0], yaw_deg: 90.0, z: 1.25, colour: [0.55, 0.6, 0.62]}
- {shape: box, centre: [27.416, 9.75], size: [2.5, 0.03, 1.0], yaw_deg: 90.0, z: 1.25, colour: [0.68, 0.62, 0.55]}
- {shape: box, centre: [27.416, 16.5], size: [3.0, 0.03, 1.0], yaw_deg: 90.0, z: 1.25, colour: [0.6, 0.64, 0.58]}
- {shape: box, centre: [29.984, 9.0], size: [3.0, 0.03, 1.0], yaw_deg: 90.0, z: 1.25, colour: [0.62, 0.6, 0.55]}
- {shape: box, centre: [29.984, 13.75], size: [1.5, 0.03, 0.7], yaw_deg: 90.0, z: 1.25, colour: [0.55, 0.6, 0.62]}
- {shape: box, centre: [29.984, 21.0], size: [3.0, 0.03, 1.0], yaw_deg: 90.0, z: 1.25, colour: [0.68, 0.62, 0.55]}
