"""POV-Ray corridor world and the downward equidistant fisheye camera."""
