# Stress scene for benchmarks/eval_vp.py (distractors: slanted blinds, sun stripes, exterior buildings); format: src/corridor_world/README.md.
name: stress_blinds_sun
description: 30 m + left turn + 20 m; slanted blinds, low sun through them, buildings at 25 and -30 deg.
width: 2.4
height: 3.0
turn: left
wall_colours: [purple, white, green]
panel_length: 4.0
corridors:
- start: [0.0, 0.0]
  direction: [1, 0]
  length: 30.0
  window_side: right
  doors: [3.0, 11.0, 19.0]
  windows:
  - [1.0, 4.0]
  - span: [5.0, 8.0]
    blinds: {angle_deg: 30.0, pitch_m: 0.1, slat_width_m: 0.05}
  - [9.0, 12.0]
  - span: [13.0, 16.0]
    blinds: {angle_deg: 60.0, pitch_m: 0.15, slat_width_m: 0.1, tilt_deg: 40.0}
  - [17.0, 20.0]
  - span: [21.0, 24.0]
    blinds: null
  - [25.0, 28.0]
  columns: [4.5, 8.5, 12.5, 16.5, 20.5, 24.5, 28.5]
- start: [28.8, 0.0]
  direction: [0, 1]
  length: 20.0
  window_side: right
  doors: [3.7, 11.7]
  windows:
  - [1.7, 4.7]
  - [5.7, 8.7]
  - [9.7, 12.7]
  - [13.7, 16.7]
  columns: [5.2, 9.2, 13.2, 17.2]
  blinds: {angle_deg: 75.0, pitch_m: 0.15, slat_width_m: 0.08, tilt_deg: 30.0}
lights:
- [2.5, 0.0, 2.85]
- [7.5, 0.0, 2.85]
- [12.5, 0.0, 2.85]
- [17.5, 0.0, 2.85]
- [22.5, 0.0, 2.85]
- [27.5, 0.0, 2.85]
- [28.8, 2.5, 2.85]
- [28.8, 7.5, 2.85]
- [28.8, 12.5, 2.85]
- [28.8, 17.5, 2.85]
- [28.8, 0.0, 2.85]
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
blinds: {angle_deg: 45.0, pitch_m: 0.12, slat_width_m: 0.06, tilt_deg: 0.0}
sun: {azimuth_deg: -115.0, elevation_deg: 35.0, intensity: 1.4}
exterior:
- kind: building
  centre: [12.0, -20.0]
  size: [24.0, 8.0, 10.0]
  yaw_deg: 25.0
- kind: building
  centre: [42.0, 12.0]
  size: [10.0, 14.0, 9.0]
  yaw_deg: -30.0
  colour: [0.78, 0.6, 0.5]
- kind: tree
  centre: [5.0, -5.0]
  height: 6.0
  crown_radius: 2.0
- kind: tree
  centre: [24.0, -5.5]
  height: 7.0
  crown_radius: 2.5
- kind: tree
  centre: [33.0, 4.0]
  height: 6.0
  crown_radius: 1.8
