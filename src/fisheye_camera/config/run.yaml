# The run's shared settings: set once per run (sim.sh --scene --resolution --vision-period --lens --sensor) and
# handed to every node that needs them. These are their defaults, and the only copy of them.
run:
  scene: two_corridors     # corridor_world scene name or path
  width: 640               # fisheye image width, px
  height: 480              # fisheye image height, px (the image circle is inscribed in it; width >= height)
  vision_period_s: 1.0     # vision instants t_k = k * vision_period_s of sim time, s
  lens: ideal              # ideal (the seed's equidistant fisheye, width x height), a profile of config/lenses/ (t265, tumvi, uzhfpv) or a calibration .yaml path; a real lens sets the image size
  sensor: clean            # clean (the render as it is), realistic (noise, vignetting, auto-exposure, motion blur) or a .yaml of fisheye_render.sensor.SensorModel's values
