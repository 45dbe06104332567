# Stress scene for benchmarks/eval_vp.py (distractors: open windows, exterior buildings at 20 and 35 deg, low sun); format: src/corridor_world/README.md.
name: stress_atrium
description: Wide (3.2 m) and high (4 m), 40 m + left turn + 20 m; open windows onto buildings at 20 and 35 deg,
  low sun.
width: 3.2
height: 4.0
turn: left
wall_colours: [white, green]
panel_length: 4.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 40.0
  window_side: right
  doors: [3.0, 11.0, 19.0, 27.0, 35.0]
  windows:
  - [1.0, 4.0]
  - [5.0, 8.0]
  - span: [9.0, 12.0]
    blinds: {angle_deg: 90.0, pitch_m: 0.3, slat_width_m: 0.12, tilt_deg: 50.0}
  - [13.0, 16.0]
  - [17.0, 20.0]
  - [21.0, 24.0]
  - span: [25.0, 28.0]
    blinds: {angle_deg: 90.0, pitch_m: 0.3, slat_width_m: 0.12, tilt_deg: 50.0}
  - [29.0, 32.0]
  - [33.0, 36.0]
  columns: [4.5, 8.5, 12.5, 16.5, 20.5, 24.5, 28.5, 32.5, 36.5]
- start: [38.4, 0.0]
  direction: [0, 1]
  length: 20.0
  window_side: right
  doors: [4.1, 12.1]
  windows:
  - [2.1, 5.1]
  - [6.1, 9.1]
  - [10.1, 13.1]
  - [14.1, 17.1]
  columns: [5.6, 9.6, 13.6, 17.6]
lights:
- [2.5, 0.0, 3.85]
- [7.5, 0.0, 3.85]
- [12.5, 0.0, 3.85]
- [17.5, 0.0, 3.85]
- [22.5, 0.0, 3.85]
- [27.5, 0.0, 3.85]
- [32.5, 0.0, 3.85]
- [37.5, 0.0, 3.85]
- [38.4, 2.5, 3.85]
- [38.4, 7.5, 3.85]
- [38.4, 12.5, 3.85]
- [38.4, 17.5, 3.85]
- [38.4, 0.0, 3.85]
materials:
  floor: [0.7, 0.68, 0.62]
  ceiling: [0.95, 0.95, 0.95]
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
blinds: null
sun: {azimuth_deg: -100.0, elevation_deg: 30.0, intensity: 1.3}
exterior:
- kind: building
  centre: [12.0, -20.0]
  size: [20.0, 6.0, 8.0]
  yaw_deg: 20.0
- kind: building
  centre: [32.0, -19.0]
  size: [14.0, 6.0, 7.0]
  yaw_deg: 35.0
  colour: [0.82, 0.75, 0.62]
- kind: building
  centre: [49.5, 10.0]
  size: [8.0, 18.0, 14.0]
  yaw_deg: 28.0
- kind: building
  centre: [5.0, -9.5]
  size: [12.0, 5.0, 9.0]
  yaw_deg: 25.0
  colour: [0.75, 0.7, 0.78]
- kind: tree
  centre: [3.0, -6.5]
  height: 4.0
  crown_radius: 1.2
- kind: tree
  centre: [17.0, -7.0]
  height: 4.5
  crown_radius: 1.5
- kind: tree
  centre: [35.0, -6.5]
  height: 4.0
  crown_radius: 1.2
