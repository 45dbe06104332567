"""The fused navigation's ESKF without ROS: yaw held by the vision, bias convergence, the gate,
delayed fusion at a measurement's stamp, and the consistency (NEES) of a straight flight."""
import math
from dataclasses import replace

import numpy as np
from scipy.spatial.transform import Rotation

from quad_dynamics.eskf import BG, N_CORE, exp_so3, inverse, log_so3
from quad_dynamics.flight_computer import FusedNavigation, FusionOptions, quaternion_of
from quad_dynamics.fusion import REFERENCE_CORRIDOR
from quad_dynamics.imu import Sensors
from quad_dynamics.measurements import VisionAttitude, VisionCorridor
from quad_dynamics.model import rotation_world_base
from quad_dynamics.navigation import rotation_of
from quad_dynamics.params import load_filter, load_fusion, load_gains, load_profile, load_vehicle
from quad_dynamics.sim import QuadrotorSim
from quad_dynamics.state import EULER, N_STATE, POSITION, YAW, Y

V = load_vehicle()
MEMS = load_profile("mems")
SETTINGS = replace(load_fusion(), vision_attitude_scale=1.0, vision_tilt_scale=1.0,
                   vision_corridor_scale=1.0, vision_end_wall_scale=1.0)  # exact synthetic covariances
DT = 0.001
T_CAM = (0.0, 0.0, -0.10)
REST = [1.0, 0.0, 1.5, 0.3] + [0.0] * (N_STATE - 4)
CHI2_1_95 = 5.024  # chi-square, 1 degree of freedom, p = 0.975 (the upper end of the 95 % bounds)


def options(latency_s: float = 0.0) -> FusionOptions:
    return FusionOptions(SETTINGS, 10, round(latency_s * 1e9), T_CAM)


def at_rest(seed: int, gyro_z_bias: float | None = None, latency_s: float = 0.0) -> FusedNavigation:
    """A flight computer on a vehicle hovering still (accelerometer g up, gyro zero rates)."""
    sensors = Sensors(MEMS, DT, np.random.default_rng(seed))
    if gyro_z_bias is not None:
        sensors.gyro_bias[2] = gyro_z_bias
    return FusedNavigation(sensors, options(latency_s), lambda s, omega: (0.0, 0.0, V.g), V.g, DT, REST)


def attitude_seen(t_ns: int, state, sigma: float, rng: np.random.Generator) -> VisionAttitude:
    """The vision's attitude of the true state, with sigma (rad) of noise about each world axis."""
    R = exp_so3(rng.standard_normal(3) * sigma) @ rotation_world_base(*state[EULER])
    return VisionAttitude(t_ns, R, np.eye(3) * sigma**2)


def run(nav: FusedNavigation, seconds: float, every_s: float | None = None, sigma: float = 1e-3, seed: int = 0):
    """Hover for ``seconds``; a vision attitude every ``every_s``; the yaw errors and sigmas at them."""
    rng, out, t_ns = np.random.default_rng(seed), [], 0
    steps = round((every_s or seconds) / DT)
    for _ in range(round(seconds / (every_s or seconds))):
        for _ in range(steps):
            nav.estimate(REST, None)
        t_ns += steps * round(DT * 1e9)
        _, pose, _ = nav.filter.odometry()
        out.append((nav.filter.state()[YAW] - REST[YAW], math.sqrt(pose[5, 5])))
        if every_s:
            nav.vision(attitude_seen(t_ns, REST, sigma, rng))
    return out


def test_a_yaw_update_every_second_holds_yaw_within_three_sigma_against_a_gyro_bias():
    bias = 3.0 * MEMS.gyro_turn_on_bias  # 3 sigma of the filter's prior: 3.1 deg/min
    errors = run(at_rest(seed=2, gyro_z_bias=bias), 60.0, every_s=1.0)
    assert all(abs(e) <= 3.0 * s for e, s in errors[1:])
    assert max(abs(e) for e, _ in errors[10:]) < math.radians(0.2)
    unaided = run(at_rest(seed=2, gyro_z_bias=bias), 60.0)
    assert abs(unaided[-1][0]) > math.radians(2.5)  # without the vision


def test_the_gyro_bias_converges_under_the_vision_attitude():
    nav = at_rest(seed=4, gyro_z_bias=3.0 * MEMS.gyro_turn_on_bias)
    run(nav, 60.0, every_s=1.0)
    bias = nav.filter.f.x.bg
    truth = np.array(nav.sensors.gyro_bias)
    sigma = np.sqrt(np.diag(nav.filter.f.P[BG, BG]))
    assert abs(bias[2] - truth[2]) < 3.0 * sigma[2] and abs(bias[2] - truth[2]) < 1e-4  # was 9e-4
    assert sigma[2] < 1e-4


def test_a_measurement_far_outside_the_gate_is_rejected_and_counted():
    nav = at_rest(seed=1)
    run(nav, 2.0, every_s=1.0)
    before = nav.filter.state()
    wrong = VisionAttitude(nav.filter.t_ns, rotation_world_base(REST[YAW] + math.radians(10.0), 0.0, 0.0),
                           np.eye(3) * 1e-6)
    nav.vision(wrong)
    nav.estimate(REST, None)
    assert nav.filter.counters["attitude_rejected"] == 1 and nav.filter.counters["attitude_accepted"] == 2
    assert abs(nav.filter.state()[YAW] - before[YAW]) < 1e-4


def test_a_late_measurement_is_fused_at_its_stamp_exactly_as_one_on_time():
    """Latency 0.3 s: 0.3 s after the stamp the filter equals the one that fused it on time,
    and before that it has not fused it yet."""
    on_time, late = at_rest(seed=5, gyro_z_bias=1e-3), at_rest(seed=5, gyro_z_bias=1e-3, latency_s=0.3)
    m = None
    for nav in (on_time, late):
        for _ in range(1000):
            nav.estimate(REST, None)
        m = attitude_seen(nav.filter.t_ns, REST, 1e-3, np.random.default_rng(0))
        nav.vision(m)
    for _ in range(290):
        on_time.estimate(REST, None)
        late.estimate(REST, None)
    assert late.filter.counters["attitude_accepted"] == 0
    for _ in range(20):
        on_time.estimate(REST, None)
        late.estimate(REST, None)
    assert late.filter.counters["attitude_accepted"] == 1
    np.testing.assert_allclose(late.filter.f.P, on_time.filter.f.P, rtol=1e-9, atol=1e-15)
    np.testing.assert_allclose(late.filter.state(), on_time.filter.state(), rtol=1e-9, atol=1e-12)


def straight_flight(seconds: int, gap: tuple[int, int] = (0, 0), seed: int = 7):
    """Along the first corridor at 0.5 m/s, the vision every second (attitude 0.06 deg, lateral
    offset 3 mm) but in the gap [start, end) s. Per second: (yaw error, yaw variance, y error,
    y variance) of the filter before that second's vision, and the filter."""
    sim = QuadrotorSim(V, load_gains("improved"), start=(1.0, 0.0, 1.5, 0.0), dt_s=DT, profile=MEMS,
                       filter_gains=load_filter(), fusion=options(), seed=seed)
    rng = np.random.default_rng(1)
    rows = []
    for k in range(1, seconds + 1):
        sim.set_setpoint(1.0 + 0.5 * k, 0.0, 1.5, 0.0)
        sim.step(1000)
        truth, nav = sim.state, sim.navigation.filter
        est, pose, _ = nav.odometry()
        e_yaw = log_so3(rotation_world_base(*truth[EULER]) @ nav.f.x.R.T)[2]
        rows.append((e_yaw, pose[5, 5], truth[Y] - est[Y], pose[1, 1]))
        if gap[0] <= k < gap[1]:
            continue
        cam = np.asarray(truth[POSITION]) + rotation_world_base(*truth[EULER]) @ np.asarray(T_CAM)
        sigma_att, sigma_lat = math.radians(0.06), 0.003
        sim.navigation.vision(attitude_seen(sim.t_ns, truth, sigma_att, rng))
        sim.navigation.vision(VisionCorridor(sim.t_ns, REFERENCE_CORRIDOR, (1.0, 0.0),
                                             cam[1] + rng.normal(0.0, sigma_lat), sigma_lat**2, math.nan, -1.0))
    return np.array(rows), sim


def test_the_nees_of_a_straight_flight_with_the_vision_lies_inside_its_bounds():
    """The yaw's and the lateral position's NEES inside the 95 % chi-square bounds (one degree of
    freedom) at >= 90 % of the vision instants, their means near 1."""
    rows, sim = straight_flight(30)
    for nees in (rows[2:, 0] ** 2 / rows[2:, 1], rows[2:, 2] ** 2 / rows[2:, 3]):
        assert np.mean(nees <= CHI2_1_95) >= 0.9
        assert 0.2 < np.mean(nees) < 2.0
    assert sim.navigation.filter.counters["lateral_accepted"] >= 28
    assert abs(sim.state[Y]) < 0.03


def test_a_ten_second_vision_outage_grows_the_covariance_and_the_filter_recovers():
    """No vision from 10 to 20 s: the sigmas grow through the gap, the first frame after it is
    fused, and 5 s after it the errors are back within twice their RMS of the 5 s before."""
    rows, sim = straight_flight(30, gap=(10, 20))
    sd_yaw, sd_y = np.sqrt(rows[:, 1]), np.sqrt(rows[:, 3])
    assert sd_yaw[19] > 1.5 * sd_yaw[9] and sd_y[19] > 2.0 * sd_y[9]
    log = sim.navigation.filter.vision_log
    assert [(k, ok) for t, k, ok in log if t == 20 * 10**9] == [("attitude", True), ("lateral", True)]
    before = rows[4:9]
    after = rows[24]
    assert abs(after[0]) <= 2.0 * np.sqrt(np.mean(before[:, 0] ** 2))
    assert abs(after[2]) <= 2.0 * np.sqrt(np.mean(before[:, 2] ** 2))


def test_the_closed_form_inverse_matches_numpy_on_the_updates_sizes():
    rng = np.random.default_rng(0)
    for n in (1, 2, 3, 5):
        A = rng.standard_normal((n, n))
        S = A @ A.T + n * np.eye(n)
        np.testing.assert_allclose(inverse(S), np.linalg.inv(S), rtol=1e-12, atol=1e-14)


def test_quaternion_of_inverts_rotation_of_in_every_branch():
    turns = [Rotation.from_rotvec([0.0, 0.0, 0.0]), Rotation.from_rotvec([3.1, 0.0, 0.0]),
             Rotation.from_rotvec([0.0, 3.1, 0.0]), Rotation.from_rotvec([0.0, 0.0, 3.1])]
    for rot in turns + list(Rotation.random(20, random_state=3)):
        R = rot.as_matrix()
        np.testing.assert_allclose(np.reshape(rotation_of(quaternion_of(R)), (3, 3)), R, atol=1e-12)


def test_the_corridor_pose_from_an_earlier_camera_places_the_updated_map():
    """A corridor pose fused at t_k moves the vehicle and the map: measured from the camera before
    that fusion, the filter's corridor pose puts the end wall where the updated map has it."""
    nav = at_rest(seed=3)
    for _ in range(1000):
        nav.estimate(REST, None)
    end = 5.0
    for _ in range(2):  # the end wall enters the map on its second sighting that agrees
        nav.vision(VisionCorridor(nav.filter.t_ns, REFERENCE_CORRIDOR, (1.0, 0.0), math.nan, -1.0, end, 0.05**2))
        nav.fuse_due_vision()
        for _ in range(1000):
            nav.estimate(REST, None)
    before = nav.filter.camera_centre()
    nav.vision(VisionCorridor(nav.filter.t_ns, REFERENCE_CORRIDOR, (1.0, 0.0), 0.04, 0.01**2, end - 0.1, 0.01**2))
    (lateral, _, ahead, _), height = nav.corridor_pose(REFERENCE_CORRIDOR, (1.0, 0.0), before)
    after = nav.filter.camera_centre()
    assert nav.filter.counters["end_wall_accepted"] == 1 and nav.filter.counters["lateral_accepted"] == 1
    wall = nav.filter.landmarks()[f"end:{REFERENCE_CORRIDOR}"]
    assert abs(before[0] - after[0]) > 0.01  # the fusion moved the vehicle
    assert abs(before[0] + ahead - wall) < 1e-12
    assert abs(lateral - before[1]) < 1e-12  # the first centre line is the world's x axis
    assert height[0] == before[2]
    own = nav.filter.corridor_pose(REFERENCE_CORRIDOR, (1.0, 0.0))
    assert abs(own[2] - (wall - after[0])) < 1e-12


def test_a_setpoint_anchored_in_the_map_keeps_its_offsets_from_the_moved_centre_line_and_end_wall():
    """The second corridor (+y) in the map; later corridor poses move its centre line (x = -l) and
    end wall (y = l). A setpoint placed in the first corridor (no landmark of its own) stays put; one
    placed in the second moves with them, so its offsets from both are the planner's."""
    sim = QuadrotorSim(V, load_gains("improved"), start=tuple(REST[:4]), dt_s=DT, profile=MEMS,
                       filter_gains=load_filter(), fusion=options(), seed=5)
    second, direction = "corridor_+y", (0.0, 1.0)
    nav = sim.navigation

    def landmarks() -> tuple[float, float]:
        return nav.filter.landmarks()[f"centre:{second}"], nav.filter.landmarks()[f"end:{second}"]

    for _ in range(2):  # the end wall enters the map on its second sighting that agrees
        sim.step(1000)
        nav.vision(VisionCorridor(sim.t_ns, second, direction, 0.02, 0.01**2, 6.0, 0.05**2))
        nav.fuse_due_vision()
    for corridor, lateral, end in (((REFERENCE_CORRIDOR, (1.0, 0.0)), -0.03, 5.9), ((second, direction), 0.01, 5.8)):
        sim.set_setpoint(1.1, 0.5, 1.5, math.pi / 2, corridor)
        line, wall = landmarks()
        sim.step(1000)
        nav.vision(VisionCorridor(sim.t_ns, second, direction, lateral, 0.005**2, end, 0.01**2))
        sim.step(10)
        moved_line, moved_wall = landmarks()
        assert abs(moved_line - line) > 2e-4 and abs(moved_wall - wall) > 2e-3  # both moved
        x, y, _, _ = sim.target()
        if corridor[0] == REFERENCE_CORRIDOR:
            assert (x, y) == (1.1, 0.5)
        else:
            assert abs((x + moved_line) - (1.1 + line)) < 1e-12  # the offset from the centre line x = -l
            assert abs((moved_wall - y) - (wall - 0.5)) < 1e-12  # the distance to the end wall y = l


def test_a_lone_end_wall_sighting_stays_out_of_the_map_and_the_real_one_enters_it():
    """A line across the corridor picked once 13 m ahead, then the real end wall 30 m ahead seen
    twice: the map's end wall is the real one, and the lone sighting is counted, never fused."""
    nav = at_rest(seed=6)
    landmark = f"end:{REFERENCE_CORRIDOR}"
    walls = []
    for end in (13.0, 30.0, 30.05, 30.0):
        for _ in range(1000):
            nav.estimate(REST, None)
        nav.vision(VisionCorridor(nav.filter.t_ns, REFERENCE_CORRIDOR, (1.0, 0.0), math.nan, -1.0, end, 0.3**2))
        nav.fuse_due_vision()
        walls.append(nav.filter.landmarks().get(landmark))
    assert walls[:2] == [None, None]
    assert abs(walls[2] - (REST[0] + 30.05)) < 0.05 and abs(walls[3] - (REST[0] + 30.0)) < 0.2
    assert nav.filter.counters["end_wall_unconfirmed"] == 2 and nav.filter.counters["end_wall_accepted"] == 1


def end_walls_seen(nav: FusedNavigation, ends: list[float], sigma: float = 0.3) -> list[float | None]:
    """The map's first-corridor end wall after each sighting (one a second, at rest) at these distances."""
    walls = []
    for end in ends:
        for _ in range(1000):
            nav.estimate(REST, None)
        nav.vision(VisionCorridor(nav.filter.t_ns, REFERENCE_CORRIDOR, (1.0, 0.0), math.nan, -1.0, end, sigma**2))
        nav.fuse_due_vision()
        walls.append(nav.filter.landmarks().get(f"end:{REFERENCE_CORRIDOR}"))
    return walls


def test_an_end_wall_gated_out_in_agreeing_sightings_is_placed_again():
    """A line across the corridor 13 m ahead confirmed by two sightings, then the real end wall at 30 m:
    its first sighting is rejected and the map keeps 13 m; at the second (the setting), also
    rejected, the map's end wall is placed again from it, and the next sighting is fused."""
    nav = at_rest(seed=6)
    walls = end_walls_seen(nav, [13.0, 13.05, 30.0, 30.1, 30.0])
    assert walls[0] is None and all(abs(w - (REST[0] + 13.05)) < 0.1 for w in walls[1:3])
    assert abs(walls[3] - (REST[0] + 30.1)) < 0.05 and abs(walls[4] - (REST[0] + 30.0)) < 0.2
    c = nav.filter.counters
    assert (c["end_wall_rejected"], c["end_wall_resets"], c["end_wall_accepted"]) == (2, 1, 1)
    assert nav.filter.f.n == N_CORE + 1  # the core and one landmark: the first one marginalised out


def test_rejected_end_wall_sightings_that_disagree_leave_the_map_alone():
    """Rejected sightings far from the mapped end wall but not agreeing with each other (20, 30, 25,
    35 m) never place it again, nor does one interrupted by an accepted sighting."""
    nav = at_rest(seed=6)
    walls = end_walls_seen(nav, [13.0, 13.05, 20.0, 30.0, 25.0, 35.0, 30.0, 13.0, 30.0])
    assert all(abs(w - (REST[0] + 13.0)) < 0.1 for w in walls[1:])
    c = nav.filter.counters
    assert (c["end_wall_rejected"], c["end_wall_resets"], c["end_wall_accepted"]) == (6, 0, 1)


def test_a_setpoint_anchored_to_an_end_wall_placed_again_stays_put():
    """The second corridor's end wall, mapped at 6 m, is placed again at 16 m by two agreeing
    sightings the gate rejects: a setpoint anchored to it before does not follow the 10 m jump
    (nor the third sighting's correction)."""
    sim = QuadrotorSim(V, load_gains("improved"), start=tuple(REST[:4]), dt_s=DT, profile=MEMS,
                       filter_gains=load_filter(), fusion=options(), seed=5)
    second, direction = "corridor_+y", (0.0, 1.0)
    nav = sim.navigation
    for end in (6.0, 6.0):
        sim.step(1000)
        nav.vision(VisionCorridor(sim.t_ns, second, direction, 0.02, 0.01**2, end, 0.05**2))
        nav.fuse_due_vision()
    sim.set_setpoint(1.1, 0.5, 1.5, math.pi / 2, (second, direction))
    for end in (16.0, 16.05, 16.0):
        sim.step(1000)
        nav.vision(VisionCorridor(sim.t_ns, second, direction, math.nan, -1.0, end, 0.05**2))
        sim.step(10)
    wall = nav.filter.landmarks()[f"end:{second}"]
    assert nav.filter.counters["end_wall_resets"] == 1 and wall > 15.0
    x, y, _, _ = sim.target()
    assert abs(x - 1.1) < 0.05 and abs(y - 0.5) < 0.05


def test_a_mapped_end_wall_not_seen_where_the_vision_sees_one_is_dropped():
    """An end wall mapped 6 m ahead (two agreeing sightings), then corridor poses without one: the
    third in a row drops it from the map; one 12 m ahead (outside end_wall_sure_m) stays, and so
    does one whose misses a sighting interrupts."""
    cases = (([6.0, 6.0, math.nan, math.nan, math.nan], 1), ([12.0, 12.0, math.nan, math.nan, math.nan], 0),
             ([6.0, 6.0, math.nan, math.nan, 6.0, math.nan, math.nan], 0))
    for ends, dropped in cases:
        nav = at_rest(seed=6)
        walls = end_walls_seen(nav, ends, sigma=0.05)
        assert nav.filter.counters["end_wall_dropped"] == dropped
        assert (walls[-1] is None) == bool(dropped) and all(w is not None for w in walls[1:-1])
        assert nav.filter.f.n == N_CORE + 1 - dropped
