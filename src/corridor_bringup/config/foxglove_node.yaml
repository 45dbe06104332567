foxglove_node:
  ros__parameters:
    scene: two_corridors    # scene name or path (corridor_world scene file): the boxes of the 3-D view
    host: 127.0.0.1         # interface of the WebSocket server; 0.0.0.0 to serve other machines
    port: 8765              # WebSocket port (0: any free port, logged at start)
    sample_period_s: 0.05   # sim s between the poses shown (frames, paths, lateral deviation); divides the vision period
    path_spacing_m: 0.10    # travel between two poses of a path (each new pose resends the whole path)
    jpeg_quality: 80        # of both images
