"""sim.sh's options are checked before anything starts: one line, UsageError (exit 2)."""
import pytest

from corridor_bringup.processes import lockstep_timeout_s, run_parameters
from corridor_bringup.run_options import UsageError, parse, parse_resolution

BASE = ["--run-node", "run_node.sh"]


def test_defaults_are_the_seed_mission():
    opts = parse(BASE)
    assert (opts.width, opts.height, opts.seed, opts.duration_s, opts.vision_period_s) == (640, 480, 0, 150.0, 1.0)
    assert opts.scene.name == "two_corridors" and len(opts.scene.corridors) == 2


@pytest.mark.parametrize("text, size", [("640x480", (640, 480)), ("320X240", (320, 240)), ("64x64", (64, 64))])
def test_resolution_parses(text, size):
    assert parse_resolution(text) == size


@pytest.mark.parametrize("argv, fragment", [
    (["--resolution", "abc"], "expected WxH"),
    (["--resolution", "0x0"], "height <= width"),
    (["--resolution", "100x200"], "height <= width"),
    (["--resolution", "640x480x3"], "expected WxH"),
    (["--seed", "-1"], "--seed -1"),
    (["--seed", "x"], "invalid int"),
    (["--vision-period", "0"], "--vision-period"),
    (["--vision-period", "0.0005"], "1 ms physics steps"),
    (["--vision-period", "nan"], "--vision-period"),
    (["--duration", "-5"], "--duration"),
    (["--duration", "0.5"], "longer than --duration"),
    (["--scene", "no_such_scene"], "scene file not found"),
    (["--param", "planner_node:step_m"], "NODE:NAME:=VALUE"),
    (["--param", "ghost_node:x:=1"], "NODE one of"),
    (["--name", "a/b"], "without '/'"),
    (["--param", "vp_attitude_node:methd:=sequential"], "no parameter 'methd' (did you mean 'method'?)"),
    (["--param", "vp_attitude_node:method:=bogus"], "method must be one of"),
    (["--param", "planner_node:heading_source:=compass"], "heading_source must be one of vision, odometry"),
    (["--param", "planner_node:step_m:=far"], "step_m:=far: expected a float"),
    (["--param", "planner_node:vision_timeout_s:=0"], "must be > 0"),
    (["--param", "planner_node:landing_rate_mps:=-0.3"], "vision_timeout_s and landing_rate_mps must be > 0"),
    (["--param", "planner_node:wall_margin_m:=-1"], "wall_margin_m and max_fallbacks must be >= 0"),
    (["--param", "planner_node:vision_period_s:=2"], "set it with --vision-period"),
    (["--param", "render_node:quality:=1.5"], "expected an integer"),
    (["--param", "render_node:encoding:=bgr8"], "encoding must be one of"),
    (["--param", "render_node:width:=320"], "set it with --resolution"),
    (["--param", "dynamics_node:lockstep:=maybe"], "expected a boolean"),
    (["--param", "dynamics_node:lockstep_timeout_s:=0"], "must be > 0"),
    (["--param", "dynamics_node:gains:=fast"], "no gains entry 'fast'"),
    (["--param", "dynamics_node:start_pose:=[1, 0]x"], "expected a list of floats"),
    (["--vision-period", "0.005"], "multiples of the odometry period"),
    (["--lens", "fisheye9000"], "--lens: lens 'fisheye9000' is neither"),
    (["--lens", "t265", "--resolution", "640x480"], "the lens t265 images 848x800"),
    (["--sensor", "noisy"], "--sensor: sensor 'noisy' is neither"),
    (["--param", "dynamics_node:navigation:=ekf"], "navigation must be inertial or fused, not 'ekf'"),
    (["--param", "dynamics_node:navigation:=fused", "--param", "dynamics_node:noise_profile:=ideal"],
     "navigation fused needs an inertial noise profile"),
    (["--param", "planner_node:corridor_source:=navigation"], "needs dynamics_node:navigation:=fused"),
])
def test_bad_values_are_one_line_usage_errors(argv, fragment):
    with pytest.raises(UsageError) as info:
        parse(BASE + argv)
    message = str(info.value)
    assert fragment in message and "\n" not in message


def test_a_bad_scene_file_is_one_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("width: [unclosed\n")
    with pytest.raises(UsageError) as info:
        parse(BASE + ["--scene", str(bad)])
    assert "not valid YAML" in str(info.value) and "\n" not in str(info.value)


def test_the_planner_on_the_navigations_corridor_pose_with_the_fused_navigation_is_accepted():
    opts = parse(BASE + ["--param", "planner_node:corridor_source:=navigation",
                         "--param", "dynamics_node:navigation:=fused"])
    assert opts.params["planner_node"] == {"corridor_source": "navigation"}


def test_params_are_grouped_by_node():
    opts = parse(BASE + ["--param", "planner_node:step_m:=0.5", "--param", "planner_node:align_deg:=2",
                         "--param", "dynamics_node:seed:=4"])
    assert opts.params == {"planner_node": {"step_m": "0.5", "align_deg": "2.0"}, "dynamics_node": {"seed": "4"}}


def test_param_values_are_written_as_ros_reads_their_declared_type():
    opts = parse(BASE + ["--param", "dynamics_node:start_pose:=[2, 0, 1.5, 0]",
                         "--param", "render_node:antialias:=True",
                         "--param", "vp_attitude_node:corridor.near_m:=4"])
    assert opts.params == {"dynamics_node": {"start_pose": "[2.0, 0.0, 1.5, 0.0]"},
                           "render_node": {"antialias": "true"}, "vp_attitude_node": {"corridor.near_m": "4.0"}}


def test_a_real_lens_sets_the_image_size_and_stretches_the_timeouts(tmp_path):
    ideal = parse(BASE)
    assert lockstep_timeout_s(ideal) == 25.0 and lockstep_timeout_s(parse(BASE + ["--resolution", "320x240"])) == 25.0
    t265 = parse(BASE + ["--lens", "t265", "--sensor", "realistic"])
    assert (t265.width, t265.height, t265.lens, t265.sensor) == (848, 800, "t265", "realistic")
    assert lockstep_timeout_s(t265) == pytest.approx(25.0 * 824 * 824 / (640 * 480))
    render = run_parameters(t265, tmp_path)["render_node"]
    assert (render["lens"], render["sensor"], render["sensor_seed"], render["width"]) == ("t265", "realistic", 0, 848)
    assert parse(BASE + ["--lens", "t265", "--resolution", "848x800"]).width == 848
