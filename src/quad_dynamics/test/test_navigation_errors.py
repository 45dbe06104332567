"""The navigation error table's figures (no bag): the NEES counts the vision instants after the start."""
import numpy as np
import pytest

from quad_dynamics.navigation_errors import NavigationErrors


def test_the_nees_leaves_out_the_start_whose_error_is_zero_by_construction():
    t = np.arange(11, dtype=float)
    nees = np.full(11, 1.0)
    nees[0] = 0.0  # the start: /odom starts at the pose that defines world
    e = NavigationErrors(t, np.full(11, 0.01), np.full(11, 0.002), nees, nees.copy(), np.ones(11, dtype=bool))
    s = e.summary()
    assert s["vision_instants"] == 10
    assert s["nees_yaw_inside"] == 1.0 and s["nees_lateral_inside"] == 1.0
    assert s["nees_yaw_mean"] == pytest.approx(1.0)
