render_node:
  ros__parameters:
    fov_deg: 185.0                # field of the ideal lens (run.yaml lens: ideal)
    encoding: rgb8                # rgb8, or mono8 as real fisheye drivers publish
    sensor_seed: 0                # seed of the sensor's noise (per frame: seed and stamp)
    quality: 9                    # POV-Ray +Q
    antialias: false
    antialias_threshold: 0.3      # POV-Ray +A threshold when antialias is true
    threads: 2                    # POV-Ray +WT
    render_timeout_s: 10.0        # per attempt, for a 640x480 render (a larger one, as a real lens's, gets more in proportion to its pixels); a failed attempt is retried once
    povray_executable: povray
