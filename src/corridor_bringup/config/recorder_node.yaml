recorder_node:
  ros__parameters:
    bag_path: ""     # output folder (must not exist); empty: bags/<YYYYmmdd-HHMMSS> under the current directory
    scene: ""        # scene name or path: its boxes go into the bag as a MarkerArray on /scene/markers; empty: none
