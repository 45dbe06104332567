"""Every node in one process flies test_turn, and its furnished twin: progress, the turn and the stop from
the vision's corridor pose with the range sensor off, no crash, and a complete bag."""
import time
from collections import Counter

import pytest
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

from corridor_bringup.bag import CONTRACT_TOPICS
from corridor_bringup.corridor_report import corridor_summary
from corridor_bringup.recorder_node import RecorderNode, message_class
from corridor_bringup.run_data import read_run
from corridor_world.scene import load_scene
from fisheye_render.node import RenderNode
from quad_dynamics.bag_streams import read_navigation
from quad_dynamics.navigation_errors import navigation_errors
from quad_dynamics.node import DynamicsNode
from quad_dynamics.replay import flight_settings, replay
from setpoint_planner.node import PlannerNode
from setpoint_planner.planner import Phase
from vp_attitude.node import VpAttitudeNode

QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
SIM = Parameter("use_sim_time", value=True)


def params(**values):
    return [Parameter(k, value=v) for k, v in values.items()]


@pytest.fixture
def flight(ros, tmp_path):
    """test_turn at 320x240 (see `fly`)."""
    return fly(ros, tmp_path, "test_turn")


def fly(ros, tmp_path, scene: str, dynamics_params: dict | None = None, planner_params: dict | None = None) -> tuple:
    """Fly `scene` at 320x240 until the mission completes (or 120 s of wall time). The range
    sensor is off: with range_max_m 0.1 m every /range/front reading is +inf."""
    ctx, executor, nodes = ros
    import rclpy

    counter = rclpy.create_node("counter", context=ctx)
    seen = Counter()
    for topic, msgtype in CONTRACT_TOPICS.items():
        counter.create_subscription(message_class(msgtype), topic, lambda _, t=topic: seen.update([t]), QOS, raw=True)
    recorder = RecorderNode(context=ctx, parameter_overrides=[SIM, *params(bag_path=str(tmp_path / "run"))])
    planner = PlannerNode(context=ctx, parameter_overrides=[SIM, *params(scene=scene, **(planner_params or {}))])
    vision = VpAttitudeNode(context=ctx, parameter_overrides=[SIM])
    render = RenderNode(context=ctx, parameter_overrides=[SIM, *params(scene=scene, width=320, height=240)])
    dynamics = DynamicsNode(context=ctx, parameter_overrides=params(scene=scene, startup_settle_s=0.5,
                                                                      range_max_m=0.1, **(dynamics_params or {})))
    for node in (counter, recorder, planner, vision, render, dynamics):
        executor.add_node(node)
        nodes.append(node)
    deadline = time.monotonic() + 120
    while planner.planner.phase is not Phase.COMPLETE and not dynamics.done and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    executor.remove_node(dynamics)  # nothing new is published: the drain below takes what is queued
    end = time.monotonic() + 1.0
    while time.monotonic() < end:
        executor.spin_once(timeout_sec=0.05)
    recorder.close()
    return planner, dynamics, seen, tmp_path / "run"


def test_flies_through_the_turn_and_records_everything(flight):
    planner, dynamics, seen, bag = flight
    assert not dynamics.crashed
    assert planner.planner.phase is Phase.COMPLETE
    assert planner.planner.turn_position is not None
    assert planner.planner.params.turn_trigger == "vision" and planner.planner.params.lateral_source == "vision"
    x, y, _ = dynamics.sim.state[:3]
    # test_turn: 8 m along x, then 6 m along +y; the stop comes 2.5 m before the end wall, give or
    # take one vision step (1 m) and the end-wall distance's error at 320x240 (up to 10 %).
    assert 6.0 < x < 7.6 and 2.8 < y < 5.0
    c = planner.planner.counters
    assert c.updates >= 9 and c.accepted >= 0.7 * c.updates  # the seed: most vision errors at the corner
    assert c.corridor_fixes >= 0.6 * c.updates

    with AnyReader([bag], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        counts = {conn.topic: conn.msgcount for conn in reader.connections}
        stamps = {conn.topic: [t for _, t, _ in reader.messages(connections=[conn])] for conn in reader.connections
                  if conn.topic in ("/fisheye/image_raw", "/setpoint", "/vp_attitude/status")}
    assert set(counts) == set(CONTRACT_TOPICS)
    assert counts == {t: seen[t] for t in CONTRACT_TOPICS}
    frames = counts["/fisheye/image_raw"]
    assert frames == c.updates
    assert counts["/fisheye/camera_info"] == frames == counts["/vp_attitude/status"] == counts["/setpoint"]
    # Lockstep: images, vision answers and setpoints all at the vision instants 0, 1, 2, ... s.
    expected = [k * 10**9 for k in range(frames)]
    assert stamps["/fisheye/image_raw"] == stamps["/vp_attitude/status"] == stamps["/setpoint"] == expected
    sim_s = (frames - 1)
    assert counts["/ground_truth/odom"] == counts["/odom"] >= 100 * sim_s
    assert counts["/vp_attitude/corridor"] == counts["/vp_attitude/pose"]
    # The corridor pose against ground truth, and the vision's turn against the range rule's.
    keys, _ = corridor_summary(bag, read_run(bag), load_scene("test_turn"))
    assert keys["turn_trigger"] == "vision" and keys["lateral_source"] == "vision"
    assert keys["lateral_estimate_error_median_m"] < 0.03 and keys["height_estimate_error_median_m"] < 0.03
    assert keys["end_distance_error_median_pct"] < 12.0
    assert keys["turn_error_m"] <= 1.0  # within one vision step of the range rule's instant


def test_flies_the_furnished_turn_at_low_resolution(ros, tmp_path):
    """furnished_test_turn: a lane line 0.35 m inside the left wall and cabinets hiding the right
    wall's junction for 3.5 m; at 320x240 the vision's corridor pose still takes the vehicle round
    the turn. Markings are not rejected yet: the lane line passes for the left wall and biases the
    offset by about 0.2 m (a clean test_turn: under 0.03 m), inside the clamp's band."""
    planner, dynamics, _, bag = fly(ros, tmp_path, "furnished_test_turn")
    assert not dynamics.crashed
    assert planner.planner.phase is Phase.COMPLETE and planner.planner.turn_position is not None
    x, y, _ = dynamics.sim.state[:3]
    assert 6.0 < x < 7.6 and 2.8 < y < 5.0
    scene = load_scene("furnished_test_turn")
    run = read_run(bag)
    keys, _ = corridor_summary(bag, run, scene)
    assert keys["lateral_estimate_error_median_m"] < 0.3
    assert max(scene.lateral_deviation(run.position[:, :2])) < 0.4


def test_flies_the_turn_on_the_fused_navigation_and_replays_it_bit_for_bit(ros, tmp_path):
    """navigation fused at 320x240, the planner on the navigation's corridor pose: the filter takes
    every accepted frame's attitude and corridor pose (the hold waits for them), /odom's yaw stays
    within 0.3 deg of the truth, the vehicle within 0.12 m of the centre line, and the replay tool
    reproduces the recorded /odom exactly."""
    planner, dynamics, _, bag = fly(ros, tmp_path, "test_turn", {"navigation": "fused"},
                                    {"corridor_source": "navigation"})
    assert not dynamics.crashed
    assert planner.planner.phase is Phase.COMPLETE and planner.planner.turn_position is not None
    c = dynamics.sim.navigation.filter.counters
    accepted = planner.planner.counters.accepted
    # every accepted frame, the last too: each is fused before its /navigation/corridor goes out
    assert c["attitude_accepted"] + c["attitude_rejected"] == accepted
    assert c["attitude_accepted"] >= 0.8 * accepted and c["lateral_accepted"] >= 0.5 * accepted
    assert c["landmarks"] >= 2  # the first corridor's end wall, the second's centre line
    log = read_navigation(bag)
    errors = navigation_errors(log)
    assert max(abs(errors.yaw_deg)) < 0.3
    assert max(load_scene("test_turn").lateral_deviation(read_run(bag).position[:, :2])) < 0.12
    assert planner.planner.counters.corridor_fixes >= 0.8 * accepted  # the navigation's pose: every frame
    settings, spec, latency = flight_settings(log)
    odom = replay(log, settings, spec, latency, dynamics.sim.vehicle.g).odom
    assert len(odom) == len(log.odom) and all(odom[t].same(log.odom[t]) for t in log.odom)
