recorder_node:
  ros__parameters:
    bag_path: ""     # output folder (must not exist); empty: bags/<YYYYmmdd-HHMMSS> under the current directory
