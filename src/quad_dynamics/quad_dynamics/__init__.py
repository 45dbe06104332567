"""Peter Corke's quadrotor model with cascaded PD control, simulated in lockstep with the vision loop."""
