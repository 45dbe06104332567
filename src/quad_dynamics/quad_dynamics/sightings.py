"""Which end-wall sightings the fused navigation's map takes (no ROS): fusion.py asks it.

A sighting is the end wall's coordinate one corridor pose places alone, with its variance (the
vision's and the vehicle's). Two sightings agree when their squared difference lies within the
1-dof gate of their summed variances.

- ``confirmed``: an end wall not in the map enters it on a sighting that agrees with the one
  before it (the vision picks an end wall from one frame; a lone line across the corridor far
  ahead must not enter the map).
- ``disputed``: an end wall in the map is placed again once ``reset_after`` of its sightings in a
  row are rejected by the gate and each agrees with the one before (a line across the corridor
  confirmed by two frames keeps the real end wall out otherwise).
"""
from __future__ import annotations

Sighting = tuple[float, float]  # (value, variance)


class EndWallSightings:
    """The unconfirmed sighting of each end wall not in the map, and the run of rejected ones of
    each end wall in it."""

    def __init__(self, gate_1dof: float, reset_after: int):
        self.gate, self.reset_after = gate_1dof, reset_after
        self._last: dict[str, Sighting] = {}
        self._rejected: dict[str, list[Sighting]] = {}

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
        run = self._rejected.pop(landmark, [])
        if accepted:
            return False
        if run and not self.agree(run[-1], sighting):
            run = []
        run.append(sighting)
        if len(run) < self.reset_after:
            self._rejected[landmark] = run
            return False
        return True
