"""The navigation replay on the fused fixture bag: /odom reproduced bit for bit, a sweep, a vision
outage replayed, and a bag without the sensor streams refused."""
import json
from pathlib import Path

import numpy as np

from quad_dynamics.bag_streams import read_navigation
from quad_dynamics.navigation_errors import navigation_errors
from quad_dynamics.params import load_vehicle
from quad_dynamics.replay import flight_settings, main, replay

FIXTURES = Path(__file__).resolve().parents[1] / "bags" / "fixtures"
FIXTURE = FIXTURES / "test_turn_fused_320x240"


def test_the_replay_reproduces_the_recorded_odom_bit_for_bit(capsys):
    log = read_navigation(FIXTURE)
    assert len(log.samples) == 1650 and len(log.odom) == 1651  # 16.5 s at 100 Hz, and t = 0
    odom = replay(log, *flight_settings(log), load_vehicle().g).odom
    assert all(odom[t].same(log.odom[t]) for t in log.odom)
    assert main([str(FIXTURE)]) == 0
    assert "1651 /odom messages replayed, 0 differ" in capsys.readouterr().out


def test_a_changed_setting_changes_the_odom_and_is_scored(tmp_path):
    assert main([str(FIXTURE), "--set", "vision_attitude_scale=0.25,4", "--json", str(tmp_path / "s.json")]) == 0
    rows = json.loads((tmp_path / "s.json").read_text())
    assert [r["setting"] for r in rows] == ["vision_attitude_scale=0.25", "vision_attitude_scale=4"]
    assert rows[0]["odom_yaw_error_max_deg"] != rows[1]["odom_yaw_error_max_deg"]
    assert all(0.0 < r["odom_yaw_error_max_deg"] < 0.5 and r["vision_instants"] >= 28 for r in rows)


def test_a_vision_outage_replayed_grows_the_covariance_and_recovers(tmp_path):
    """No vision in 1.5-5 s of the first corridor: the yaw and y sigmas grow, the first frame
    after the gap is fused, and 5-10 s after it the errors are back within 1.5 times those of the
    flight itself in the same seconds (after the turn: the world's lateral error there carries the
    first corridor's along-track error; the fixture is too short for the 2x-of-before rule:
    test_fusion.py has it, on a 10 s gap)."""
    assert main([str(FIXTURE), "--drop-vision", "1.5:5", "--json", str(tmp_path / "o.json")]) == 0
    r = json.loads((tmp_path / "o.json").read_text())[0]
    assert r["sigma_yaw_deg_start_end"][1] > 1.5 * r["sigma_yaw_deg_start_end"][0]
    assert r["sigma_y_m_start_end"][1] > 1.5 * r["sigma_y_m_start_end"][0]
    assert r["first_after_s"] == 5.0 and "attitude" in r["first_after_accepted"]
    assert r["yaw_5s_after_deg"] < 0.2 and r["lateral_5s_after_m"] < 0.1
    assert 0.0 < r["yaw_rms_5_10s_without_deg"] < 0.2 and 0.0 < r["lateral_rms_5_10s_without_m"] < 0.1
    assert r["yaw_rms_5_10s_after_deg"] < 1.5 * r["yaw_rms_5_10s_without_deg"]
    assert r["lateral_rms_5_10s_after_m"] < 1.5 * r["lateral_rms_5_10s_without_m"]


def test_the_recorded_errors_are_the_fused_filters(tmp_path):
    e = navigation_errors(read_navigation(FIXTURE))
    assert np.max(np.abs(e.yaw_deg)) < 0.3
    s = e.summary()
    assert s["nees_yaw_inside"] >= 0.8 and s["nees_lateral_inside"] >= 0.8


def test_a_bag_without_the_sensor_streams_is_refused(capsys):
    assert main([str(FIXTURES / "test_turn_320x240")]) == 2
    assert "no /imu/data messages" in capsys.readouterr().err
