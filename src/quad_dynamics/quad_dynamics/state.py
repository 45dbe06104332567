"""Names of the state vector's entries (the seed's eq. C.8 order, in REP-103 frames).

    [x, y, z, yaw, pitch, roll, vx, vy, vz, p, q, r]

Position and velocity in the world {W} (ENU), ZYX Euler angles with
R_world_base = Rz(yaw) Ry(pitch) Rx(roll), body rates (p, q, r) in {B} (FLU).
"""
from __future__ import annotations

X, Y, Z = 0, 1, 2
YAW, PITCH, ROLL = 3, 4, 5
VX, VY, VZ = 6, 7, 8
P, Q, R = 9, 10, 11
N_STATE = 12

POSITION = slice(X, Z + 1)
HORIZONTAL = slice(X, Y + 1)
POSITION_YAW = slice(X, YAW + 1)  # x, y, z, yaw: what a setpoint or a start pose gives
EULER = slice(YAW, ROLL + 1)
VELOCITY = slice(VX, VZ + 1)
RATES = slice(P, R + 1)
