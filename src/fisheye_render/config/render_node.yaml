render_node:
  ros__parameters:
    fov_deg: 185.0
    quality: 9                    # POV-Ray +Q
    antialias: false
    antialias_threshold: 0.3      # POV-Ray +A threshold when antialias is true
    threads: 2                    # POV-Ray +WT
    render_timeout_s: 10.0        # per attempt; a failed attempt is retried once
    povray_executable: povray
