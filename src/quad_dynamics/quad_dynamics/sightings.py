"""Which end-wall sightings the fused navigation's map takes (no ROS): fusion.py asks it.

A sighting is the end wall's coordinate one corridor pose places alone, with its variance (the
vision's and the vehicle's). Two sightings agree when their squared difference lies within the
1-dof gate of their summed variances.

- ``confirmed``: an end wall not in the map enters it on a sighting that agrees with the one
  before it: the vision picks an end wall from one frame, and a lone line across the corridor
  far ahead, taken into the map, gated out the real end wall after it and stopped 3-4 of 10
  ``navigation_fused`` flights 11-16 m early.
- ``disputed``: an end wall in the map is placed again (marginalised out, added from the last
  sighting) once ``reset_after`` of its sightings in a row are rejected by the gate and each
  agrees with the one before: at 4 Hz the vision picks such a line in two frames in a row, and
  the real end wall stayed gated out (EKF2 resets a state whose innovations keep failing).
- ``missed``: an end wall in the map leaves it once ``drop_after`` corridor poses in a row report
  none where the vision sees the real one in nearly every frame (the caller's sure range): a
  line picked in two frames 11-12 m ahead and never again stopped a degraded flight before it.
"""
from __future__ import annotations

Sighting = tuple[float, float]  # (value, variance)


class EndWallSightings:
    """The unconfirmed sighting of each end wall not in the map, and the run of rejected ones of
    each end wall in it."""

    def __init__(self, gate_1dof: float, reset_after: int, drop_after: int):
        self.gate, self.reset_after, self.drop_after = gate_1dof, reset_after, drop_after
        self._last: dict[str, Sighting] = {}
        self._rejected: dict[str, tuple[Sighting, int]] = {}  # the last rejected sighting, how many in a row
        self._missed: dict[str, int] = {}

    def agree(self, a: Sighting | None, b: Sighting) -> bool:
        return a is not None and (b[0] - a[0]) ** 2 <= self.gate * (a[1] + b[1])

    def confirmed(self, landmark: str, sighting: Sighting) -> bool:
        """Whether this sighting of an end wall not yet in the map agrees with the one before it;
        else it is kept as the one the next must agree with."""
        if self.agree(self._last.get(landmark), sighting):
            return True
        self._last[landmark] = sighting
        return False

    def disputed(self, landmark: str, accepted: bool, sighting: Sighting) -> bool:
        """Whether this sighting of a mapped end wall, rejected, is the last of ``reset_after``
        rejected in a row that each agree with the one before (the run then starts again)."""
        self._missed.pop(landmark, None)
        last, n = self._rejected.pop(landmark, (None, 0))
        if accepted:
            return False
        n = n + 1 if self.agree(last, sighting) else 1
        if n < self.reset_after:
            self._rejected[landmark] = (sighting, n)
            return False
        return True

    def missed(self, landmark: str) -> bool:
        """Whether this corridor pose without an end wall, where the mapped one should have been
        seen, is the last of ``drop_after`` in a row (the count then starts again)."""
        n = self._missed.get(landmark, 0) + 1
        if n < self.drop_after:
            self._missed[landmark] = n
            return False
        del self._missed[landmark]
        return True
