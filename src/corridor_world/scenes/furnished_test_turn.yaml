# Scene furnished_test_turn: test_turn furnished (integration tests); see src/corridor_world/README.md for the format.
name: furnished_test_turn
description: test_turn with low cabinets along the right wall from x = 2.5 to 6 and a yellow lane line
  0.35 m inside the left wall (furnished_test_turn.inc).
width: 2.4
height: 3.0
turn: left
wall_colours: [purple, white, green]
panel_length: 4.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 8.0
  window_side: right
  doors: [3.0]
  windows: [[0.5, 3.5], [4.5, 7.5]]
  columns: [4.0]
- start: [6.8, 0.0]
  direction: [0, 1]
  length: 6.0
  window_side: right
  doors: [3.0]
  windows: [[1.0, 4.0]]
  columns: [4.5]
lights: [[2.5, 0.0, 2.85], [6.8, 2.5, 2.85], [6.8, 0.0, 2.85]]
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
props:
- {shape: box, centre: [3.3, -0.9745], size: [1.6, 0.45, 0.9], colour: [0.45, 0.47, 0.5]}
- {shape: box, centre: [5.15, -0.9745], size: [1.7, 0.45, 0.9], colour: [0.62, 0.5, 0.35]}
include_sdl: furnished_test_turn.inc
