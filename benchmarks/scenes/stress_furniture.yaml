# Stress scene for benchmarks/eval_vp.py (distractors: furniture askew, blinds at 30 deg); format: src/corridor_world/README.md.
name: stress_furniture
description: 2.6 m wide, 35 m + right turn + 20 m; benches, tables, cabinets, bins and pipes askew; blinds at 30
  deg.
width: 2.6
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
- start: [33.7, 0.0]
  direction: [0, -1]
  length: 20.0
  window_side: left
  doors: [3.8, 11.8]
  windows:
  - [1.8, 4.8]
  - [5.8, 8.8]
  - [9.8, 12.8]
  - [13.8, 16.8]
  columns: [5.3, 9.3, 13.3, 17.3]
lights:
- [2.5, 0.0, 2.85]
- [7.5, 0.0, 2.85]
- [12.5, 0.0, 2.85]
- [17.5, 0.0, 2.85]
- [22.5, 0.0, 2.85]
- [27.5, 0.0, 2.85]
- [32.5, 0.0, 2.85]
- [33.7, -2.5, 2.85]
- [33.7, -7.5, 2.85]
- [33.7, -12.5, 2.85]
- [33.7, -17.5, 2.85]
- [33.7, 0.0, 2.85]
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
blinds: {angle_deg: 30.0, pitch_m: 0.1, slat_width_m: 0.07}
props:
- shape: box
  size: [0.9, 0.45, 1.9]
  colour: [0.5, 0.52, 0.55]
  centre: [32.7, -8.409]
  yaw_deg: -92.149
- shape: box
  size: [1.0, 0.6, 0.74]
  colour: [0.62, 0.5, 0.35]
  centre: [28.542, -0.85]
  yaw_deg: 2.034
- shape: cylinder
  radius: 0.06
  length: 2.0
  axis: horizontal
  colour: [0.8, 0.8, 0.82]
  centre: [27.208, 0.098]
  yaw_deg: -25.542
- shape: box
  size: [0.6, 0.6, 0.5]
  colour: [0.7, 0.55, 0.3]
  centre: [4.569, 0.116]
  yaw_deg: 16.969
- shape: cylinder
  radius: 0.06
  length: 2.0
  axis: horizontal
  colour: [0.8, 0.8, 0.82]
  centre: [22.933, -0.223]
  yaw_deg: -5.793
- shape: cylinder
  radius: 0.06
  length: 2.0
  axis: horizontal
  colour: [0.8, 0.8, 0.82]
  centre: [33.316, -7.828]
  yaw_deg: -110.126
- shape: box
  size: [1.0, 0.6, 0.74]
  colour: [0.62, 0.5, 0.35]
  centre: [10.958, 0.85]
  yaw_deg: 11.472
- shape: box
  size: [0.9, 0.45, 1.9]
  colour: [0.5, 0.52, 0.55]
  centre: [3.806, -1.0]
  yaw_deg: 4.114
- shape: box
  size: [1.0, 0.6, 0.74]
  colour: [0.62, 0.5, 0.35]
  centre: [32.85, -8.88]
  yaw_deg: -76.771
- shape: cylinder
  radius: 0.06
  length: 2.0
  axis: horizontal
  colour: [0.8, 0.8, 0.82]
  centre: [33.52, -15.821]
  yaw_deg: -102.79
- shape: cylinder
  radius: 0.2
  length: 0.6
  colour: [0.2, 0.4, 0.7]
  centre: [15.87, 0.889]
  yaw_deg: 27.197
- shape: cylinder
  radius: 0.2
  length: 0.6
  colour: [0.2, 0.4, 0.7]
  centre: [33.319, -2.637]
  yaw_deg: -71.507
- shape: cylinder
  radius: 0.06
  length: 2.0
  axis: horizontal
  colour: [0.8, 0.8, 0.82]
  centre: [33.563, -15.884]
  yaw_deg: -107.232
- shape: box
  size: [0.6, 0.6, 0.5]
  colour: [0.7, 0.55, 0.3]
  centre: [31.13, 0.2]
  yaw_deg: -11.563
- shape: cylinder
  radius: 0.2
  length: 0.6
  colour: [0.2, 0.4, 0.7]
  centre: [25.699, -0.505]
  yaw_deg: -29.653
- shape: cylinder
  radius: 0.2
  length: 0.6
  colour: [0.2, 0.4, 0.7]
  centre: [33.503, -10.189]
  yaw_deg: -116.691
- shape: box
  size: [0.9, 0.45, 1.9]
  colour: [0.5, 0.52, 0.55]
  centre: [34.7, -15.837]
  yaw_deg: -86.698
- shape: box
  size: [0.9, 0.45, 1.9]
  colour: [0.5, 0.52, 0.55]
  centre: [32.7, -8.158]
  yaw_deg: -95.181
- shape: box
  size: [1.0, 0.6, 0.74]
  colour: [0.62, 0.5, 0.35]
  centre: [32.85, -1.711]
  yaw_deg: -101.863
