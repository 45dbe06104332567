"""Camera attitude from the vanishing points of a Manhattan world in fisheye images."""
