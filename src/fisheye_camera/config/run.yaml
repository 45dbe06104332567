# The run's shared settings: set once per run (sim.sh --scene --resolution --vision-period) and
# handed to every node that needs them. These are their defaults, and the only copy of them.
run:
  scene: two_corridors     # corridor_world scene name or path
  width: 640               # fisheye image width, px
  height: 480              # fisheye image height, px (the image circle is inscribed in it; width >= height)
  vision_period_s: 1.0     # vision instants t_k = k * vision_period_s of sim time, s
