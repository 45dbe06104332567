render_node:
  ros__parameters:
    scene: two_corridors          # scene name (share/corridor_world/scenes/<name>.yaml) or a path
    vision_period_s: 1.0          # vision period, s of sim time: renders odom stamped k * vision_period_s
    width: 640
    height: 480
    fov_deg: 185.0
    quality: 9                    # POV-Ray +Q
    antialias: false
    antialias_threshold: 0.3      # POV-Ray +A threshold when antialias is true
    threads: 2                    # POV-Ray +WT
    render_timeout_s: 10.0        # per attempt; a failed attempt is retried once
    povray_executable: povray
