# Corridor-pose flight scene (2.2 m wide, 38 m + left turn + 32 m); format: src/corridor_world/README.md.
name: left_turn_w2.2
description: "The seed's look (\xA75.3) at another width and turn: 2.2 m wide, 38 m + left turn + 32 m."
width: 2.2
height: 3.0
turn: left
wall_colours: [purple, white, green]
panel_length: 4.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 38.0
  window_side: right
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
  - [33.0, 36.0]
  columns: [4.5, 8.5, 12.5, 16.5, 20.5, 24.5, 28.5, 32.5, 36.5]
- start: [36.9, 0.0]
  direction: [0, 1]
  length: 32.0
  window_side: right
  doors: [3.6, 11.6, 19.6, 27.6]
  windows:
  - [1.6, 4.6]
  - [5.6, 8.6]
  - [9.6, 12.6]
  - [13.6, 16.6]
  - [17.6, 20.6]
  - [21.6, 24.6]
  - [25.6, 28.6]
  columns: [5.1, 9.1, 13.1, 17.1, 21.1, 25.1, 29.1]
lights:
- [2.5, 0.0, 2.85]
- [7.5, 0.0, 2.85]
- [12.5, 0.0, 2.85]
- [17.5, 0.0, 2.85]
- [22.5, 0.0, 2.85]
- [27.5, 0.0, 2.85]
- [32.5, 0.0, 2.85]
- [36.9, 2.5, 2.85]
- [36.9, 7.5, 2.85]
- [36.9, 12.5, 2.85]
- [36.9, 17.5, 2.85]
- [36.9, 22.5, 2.85]
- [36.9, 27.5, 2.85]
- [36.9, 0.0, 2.85]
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
