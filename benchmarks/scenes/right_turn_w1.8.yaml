# Corridor-pose flight scene (1.8 m wide, 35 m + right turn + 30 m); format: src/corridor_world/README.md.
name: right_turn_w1.8
description: "The seed's look (\xA75.3) at another width and turn: 1.8 m wide, 35 m + right turn + 30 m."
width: 1.8
height: 3.0
turn: right
wall_colours: [purple, white, green]
panel_length: 4.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 35.0
  window_side: left
  doors: [3.0, 11.0, 19.0, 27.0]
  windows:
  - [1.0, 4.0]
  - [5.0, 8.0]
  - [9.0, 12.0]
  - [13.0, 16.0]
  - [17.0, 20.0]
  - [21.0, 24.0]
  - [25.0, 28.0]
  - [29.0, 32.0]
  columns: [4.5, 8.5, 12.5, 16.5, 20.5, 24.5, 28.5, 32.5]
- start: [34.1, 0.0]
  direction: [0, -1]
  length: 30.0
  window_side: left
  doors: [3.4, 11.4, 19.4, 27.4]
  windows:
  - [1.4, 4.4]
  - [5.4, 8.4]
  - [9.4, 12.4]
  - [13.4, 16.4]
  - [17.4, 20.4]
  - [21.4, 24.4]
  - [25.4, 28.4]
  columns: [4.9, 8.9, 12.9, 16.9, 20.9, 24.9, 28.9]
lights:
- [2.5, 0.0, 2.85]
- [7.5, 0.0, 2.85]
- [12.5, 0.0, 2.85]
- [17.5, 0.0, 2.85]
- [22.5, 0.0, 2.85]
- [27.5, 0.0, 2.85]
- [32.5, 0.0, 2.85]
- [34.1, -2.5, 2.85]
- [34.1, -7.5, 2.85]
- [34.1, -12.5, 2.85]
- [34.1, -17.5, 2.85]
- [34.1, -22.5, 2.85]
- [34.1, -27.5, 2.85]
- [34.1, 0.0, 2.85]
materials:
  floor: [0.55, 0.2, 0.16]
  ceiling: [0.93, 0.93, 0.92]
  purple: [0.42, 0.22, 0.58]
  white: [0.92, 0.92, 0.9]
  green: [0.3, 0.62, 0.34]
  end_wall: [0.85, 0.82, 0.74]
  door: [0.5, 0.32, 0.18]
  door_frame: [0.28, 0.18, 0.1]
  knob: [0.85, 0.72, 0.3]
  column: [0.8, 0.78, 0.74]
  window: [0.75, 0.88, 1.0]
  blind: [0.88, 0.87, 0.8]
  grille: [0.35, 0.35, 0.38]
  skirting: [0.2, 0.15, 0.12]
