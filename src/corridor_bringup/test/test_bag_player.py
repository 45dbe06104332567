"""bag_player: counts, order, stamps, /clock, rate, topic filter, remap, and the reply gate."""
import time

import numpy as np
import pytest
import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rosbags.typesys import Stores, get_typestore
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Image

from corridor_bringup.bag import RunBag
from corridor_bringup.bag_player import BagPlayer, main, parse_remap
from corridor_bringup.playback import Pacer

TS = get_typestore(Stores.ROS2_JAZZY)
QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.VOLATILE)
FRAMES, ODOM_PER_FRAME = 5, 10


def header(ns):
    return TS.types["std_msgs/msg/Header"](
        stamp=TS.types["builtin_interfaces/msg/Time"](sec=ns // 10**9, nanosec=ns % 10**9), frame_id="world")


@pytest.fixture(scope="module")
def bag(tmp_path_factory):
    """5 images 0.2 s apart (bag time 0..0.8 s), 10 odometry messages per image."""
    path = tmp_path_factory.mktemp("player") / "run"
    run = RunBag(path)
    odom_t = TS.types["nav_msgs/msg/Odometry"]
    for k in range(FRAMES):
        t_k = k * 200_000_000
        img = TS.types["sensor_msgs/msg/Image"](header=header(t_k), height=12, width=16, encoding="rgb8",
                                                 is_bigendian=0, step=48, data=np.full(576, k, np.uint8))
        run.write("/fisheye/image_raw", TS.serialize_cdr(img, "sensor_msgs/msg/Image"))
        for j in range(ODOM_PER_FRAME):
            msg = odom_t(header=header(t_k + j * 20_000_000), child_frame_id="base_link",
                         pose=TS.types["geometry_msgs/msg/PoseWithCovariance"](
                             pose=TS.types["geometry_msgs/msg/Pose"](
                                 position=TS.types["geometry_msgs/msg/Point"](x=float(k * 10 + j), y=0.0, z=0.0),
                                 orientation=TS.types["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0)),
                             covariance=np.zeros(36)),
                         twist=TS.types["geometry_msgs/msg/TwistWithCovariance"](
                             twist=TS.types["geometry_msgs/msg/Twist"](
                                 linear=TS.types["geometry_msgs/msg/Vector3"](x=0.0, y=0.0, z=0.0),
                                 angular=TS.types["geometry_msgs/msg/Vector3"](x=0.0, y=0.0, z=0.0)),
                             covariance=np.zeros(36)))
            run.write("/odom", TS.serialize_cdr(msg, "nav_msgs/msg/Odometry"))
    run.close()
    return path


@pytest.fixture
def ros():
    ctx = rclpy.Context()
    rclpy.init(context=ctx)
    executor = SingleThreadedExecutor(context=ctx)
    nodes = []
    yield ctx, executor, nodes
    executor.shutdown()
    for n in nodes:
        n.destroy_node()
    rclpy.shutdown(context=ctx)


def stamp(msg):
    return msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec


def listener(ctx, executor, nodes, topics):
    node = rclpy.create_node("listener", context=ctx)
    got = []
    for topic, typ in topics.items():
        node.create_subscription(typ, topic, lambda m, topic=topic: got.append((topic, m, time.monotonic())), QOS)
    executor.add_node(node)
    nodes.append(node)
    return node, got


def play(ctx, executor, nodes, bag, **kw):
    player = BagPlayer(bag, context=ctx, **kw)
    executor.add_node(player)
    nodes.append(player)
    deadline = time.monotonic() + 5
    while player.count_subscribers(player.pubs[player.topics[0]].topic_name) == 0 and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    start = time.monotonic()
    player.play(executor)
    player.spin_for(executor, 0.3)
    return player, time.monotonic() - start


def test_every_message_once_in_order_with_stamps_and_clock(ros, bag):
    ctx, executor, nodes = ros
    _, got = listener(ctx, executor, nodes, {"/odom": Odometry, "/fisheye/image_raw": Image, "/clock": Clock})
    player, _ = play(ctx, executor, nodes, bag, rate=0.0)
    odom = [m for t, m, _ in got if t == "/odom"]
    images = [m for t, m, _ in got if t == "/fisheye/image_raw"]
    clocks = [m.clock.sec * 10**9 + m.clock.nanosec for t, m, _ in got if t == "/clock"]
    assert len(odom) == FRAMES * ODOM_PER_FRAME and len(images) == FRAMES
    assert [m.pose.pose.position.x for m in odom] == [float(k * 10 + j) for k in range(FRAMES) for j in range(10)]
    assert [stamp(m) for m in images] == [k * 200_000_000 for k in range(FRAMES)]
    assert clocks == sorted(clocks) and len(clocks) == FRAMES * ODOM_PER_FRAME  # one per distinct log time
    assert player.published == {"/fisheye/image_raw": FRAMES, "/odom": FRAMES * ODOM_PER_FRAME}


def test_rate_factor_paces_bag_time(ros, bag):
    ctx, executor, nodes = ros
    listener(ctx, executor, nodes, {"/odom": Odometry})
    _, elapsed = play(ctx, executor, nodes, bag, rate=2.0, topics=["/odom"])
    # The bag spans 0.98 s: at 2x that is at least 0.49 s of wall time (a lower bound only: an
    # upper one would be a timing assertion; Pacer's schedule is checked exactly below).
    assert elapsed - 0.3 > 0.45


def test_pacer_schedules_bag_time_at_the_rate():
    pacer = Pacer(rate=2.0)
    assert pacer.delay_s(1_000_000_000, wall_now_s=10.0) == 0.0       # the first message sets the origin
    assert pacer.delay_s(1_980_000_000, wall_now_s=10.1) == pytest.approx(0.39)
    pacer.shift(0.25)                                                  # a reply wait is not bag time
    assert pacer.delay_s(1_980_000_000, wall_now_s=10.1) == pytest.approx(0.64)
    assert Pacer(rate=0.0).delay_s(5, wall_now_s=0.0) == 0.0


def test_topic_filter_and_remap(ros, bag):
    ctx, executor, nodes = ros
    _, got = listener(ctx, executor, nodes, {"/odom": Odometry, "/replayed/image": Image})
    play(ctx, executor, nodes, bag, rate=0.0, topics=["/fisheye/image_raw"],
         remap={"/fisheye/image_raw": "/replayed/image"})
    assert [t for t, _, _ in got].count("/replayed/image") == FRAMES
    assert all(t != "/odom" for t, _, _ in got)


def test_wait_for_lets_a_slow_consumer_see_every_image(ros, bag):
    ctx, executor, nodes = ros
    node = rclpy.create_node("slow_consumer", context=ctx)
    reply = node.create_publisher(DiagnosticArray, "/vp_attitude/status", QOS)
    seen, busy_until = [], [0.0]

    def on_image(msg):
        # Answers 0.3 s after each image, much slower than the as-fast-as-possible player;
        # it only keeps the latest image, as a real vision node would.
        seen.append(stamp(msg))
        busy_until[0] = time.monotonic() + 0.3

    def answer():
        if seen and busy_until[0] and time.monotonic() >= busy_until[0]:
            busy_until[0] = 0.0
            out = DiagnosticArray()
            out.header.stamp = Image().header.stamp.__class__(sec=seen[-1] // 10**9, nanosec=seen[-1] % 10**9)
            reply.publish(out)

    node.create_subscription(Image, "/fisheye/image_raw", on_image, 1)
    node.create_timer(0.01, answer)
    executor.add_node(node)
    nodes.append(node)
    player, elapsed = play(ctx, executor, nodes, bag, rate=0.0, wait_for="/vp_attitude/status")
    assert seen == [k * 200_000_000 for k in range(FRAMES)]
    assert player.reply_timeouts == 0
    assert elapsed > FRAMES * 0.3


def test_bad_input_is_a_clear_error(tmp_path, bag, capsys):
    assert main([str(tmp_path / "missing")]) == 1
    assert "no metadata.yaml" in capsys.readouterr().err
    assert main([str(bag), "--topics", "/nope"]) == 1
    assert "no topic /nope" in capsys.readouterr().err
    with pytest.raises(ValueError, match="FROM:=TO"):
        parse_remap(["/a/b"])
