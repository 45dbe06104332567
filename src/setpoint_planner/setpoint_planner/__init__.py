"""Corridor setpoints from the vanishing-point attitude (seed eqs. 4.1, 4.2)."""
