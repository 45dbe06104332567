# Stress scene for benchmarks/eval_vp.py (distractors: everything at once: blinds, sun, exterior, props; right turn); format: src/corridor_world/README.md.
name: stress_mixed_right
description: 2.0 m wide, 32 m + right turn + 24 m; blinds at 60 deg tilted, sun stripes, buildings at 22 and 33
  deg, props askew.
width: 2.0
height: 3.0
turn: right
wall_colours: [purple, white, green]
panel_length: 4.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 32.0
  window_side: left
  doors: [3.0, 11.0, 19.0, 27.0]
  windows:
  - [1.0, 4.0]
  - [5.0, 8.0]
  - span: [9.0, 12.0]
    blinds: {angle_deg: 35.0, pitch_m: 0.1, slat_width_m: 0.06}
  - [13.0, 16.0]
  - span: [17.0, 20.0]
    blinds: null
  - [21.0, 24.0]
  - [25.0, 28.0]
  columns: [4.5, 8.5, 12.5, 16.5, 20.5, 24.5, 28.5]
- start: [31.0, 0.0]
  direction: [0, -1]
  length: 24.0
  window_side: left
  doors: [3.5, 11.5, 19.5]
  windows:
  - [1.5, 4.5]
  - [5.5, 8.5]
  - [9.5, 12.5]
  - [13.5, 16.5]
  - [17.5, 20.5]
  columns: [5.0, 9.0, 13.0, 17.0, 21.0]
lights:
- [2.5, 0.0, 2.85]
- [7.5, 0.0, 2.85]
- [12.5, 0.0, 2.85]
- [17.5, 0.0, 2.85]
- [22.5, 0.0, 2.85]
- [27.5, 0.0, 2.85]
- [31.0, -2.5, 2.85]
- [31.0, -7.5, 2.85]
- [31.0, -12.5, 2.85]
- [31.0, -17.5, 2.85]
- [31.0, -22.5, 2.85]
- [31.0, 0.0, 2.85]
materials:
  floor: [0.62, 0.6, 0.55]
  ceiling: [0.93, 0.93, 0.92]
  purple: [0.35, 0.4, 0.62]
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
blinds: {angle_deg: 60.0, pitch_m: 0.14, slat_width_m: 0.08, tilt_deg: 35.0}
sun: {azimuth_deg: 120.0, elevation_deg: 32.0, intensity: 1.4}
exterior:
- kind: building
  centre: [8.0, 19.0]
  size: [18.0, 6.0, 8.0]
  yaw_deg: 22.0
- kind: building
  centre: [26.0, 20.0]
  size: [12.0, 7.0, 7.0]
  yaw_deg: 33.0
  colour: [0.8, 0.66, 0.55]
- kind: building
  centre: [48.0, -12.0]
  size: [7.0, 16.0, 8.0]
  yaw_deg: -25.0
- kind: tree
  centre: [15.0, 6.0]
  height: 4.5
  crown_radius: 1.4
- kind: tree
  centre: [36.0, -6.0]
  height: 5.0
  crown_radius: 1.6
props:
- shape: cylinder
  radius: 0.05
  length: 1.6
  axis: horizontal
  colour: [0.85, 0.85, 0.87]
  centre: [17.454, 0.284]
  yaw_deg: -3.372
- shape: cylinder
  radius: 0.05
  length: 1.6
  axis: horizontal
  colour: [0.85, 0.85, 0.87]
  centre: [24.411, 0.234]
  yaw_deg: 9.092
- shape: box
  size: [1.4, 0.4, 0.45]
  colour: [0.3, 0.3, 0.32]
  centre: [10.147, -0.7]
  yaw_deg: 2.709
- shape: cylinder
  radius: 0.05
  length: 1.6
  axis: horizontal
  colour: [0.85, 0.85, 0.87]
  centre: [12.791, 0.092]
  yaw_deg: 10.775
- shape: cylinder
  radius: 0.05
  length: 1.6
  axis: horizontal
  colour: [0.85, 0.85, 0.87]
  centre: [31.073, -14.392]
  yaw_deg: -102.159
- shape: cylinder
  radius: 0.18
  length: 0.55
  colour: [0.8, 0.2, 0.2]
  centre: [8.159, 0.244]
  yaw_deg: -0.016
- shape: cylinder
  radius: 0.05
  length: 1.6
  axis: horizontal
  colour: [0.85, 0.85, 0.87]
  centre: [25.628, -0.386]
  yaw_deg: -30.322
- shape: box
  size: [1.4, 0.4, 0.45]
  colour: [0.3, 0.3, 0.32]
  centre: [31.7, -6.09]
  yaw_deg: -92.101
- shape: box
  size: [0.6, 0.5, 0.6]
  colour: [0.72, 0.56, 0.3]
  centre: [17.638, -0.276]
  yaw_deg: 19.496
- shape: cylinder
  radius: 0.05
  length: 1.6
  axis: horizontal
  colour: [0.85, 0.85, 0.87]
  centre: [10.979, -0.306]
  yaw_deg: 18.063
- shape: box
  size: [1.4, 0.4, 0.45]
  colour: [0.3, 0.3, 0.32]
  centre: [4.38, 0.7]
  yaw_deg: -2.454
- shape: cylinder
  radius: 0.05
  length: 1.6
  axis: horizontal
  colour: [0.85, 0.85, 0.87]
  centre: [17.44, 0.388]
  yaw_deg: 0.621
- shape: cylinder
  radius: 0.05
  length: 1.6
  axis: horizontal
  colour: [0.85, 0.85, 0.87]
  centre: [30.937, -10.513]
  yaw_deg: -116.844
