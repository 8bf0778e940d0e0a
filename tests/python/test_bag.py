"""`odolab bag`: a ROS 1 bag read back with Debian's python3-rosbag — every topic with its type
and md5, the ticks equal to `odolab drive`'s encoders.csv, the scans to its scans.jsonl, the tf
chain complete at every scan stamp, the real robot's timing on request."""
import json
import math
import pathlib
import subprocess

import numpy as np
import pytest

rosbag = pytest.importorskip("rosbag", reason="python3-rosbag is not installed (tools/setup.sh)")

REPO = pathlib.Path(__file__).resolve().parents[2]
SHARED_BAG = REPO.parent / "shared" / "data" / "rob521_sample_data.bag"
SENSOR_STATE_MD5 = "7250c1dc0b61c4190e78f528f599285f"  # turtlebot3_msgs/SensorState, Noetic


@pytest.fixture(scope="module")
def lab_loop(have_ros, cli, tmp_path_factory):
    """The same run as a bag and as drive's files."""
    folder = tmp_path_factory.mktemp("bag")
    cli("bag", "--world", "turtlebot3_world", "--script", "lab_loop", "--seed", 3,
        "--out", folder / "run.bag")
    cli("drive", "--world", "turtlebot3_world", "--script", "lab_loop", "--seed", 3,
        "--out", folder / "drive")
    return folder


def messages(path, topic):
    with rosbag.Bag(str(path)) as bag:
        return [(m, t) for _, m, t in bag.read_messages(topics=[topic])]


def micrometres(value):
    scaled = value * 1e6
    return math.copysign(math.floor(abs(scaled) + 0.5), scaled) / 1e6


def test_every_topic_with_its_type_and_md5(lab_loop):
    from geometry_msgs.msg import Twist
    from nav_msgs.msg import OccupancyGrid, Odometry
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import JointState, LaserScan
    from tf2_msgs.msg import TFMessage

    expected = {
        "/sensor_state": ("turtlebot3_msgs/SensorState", SENSOR_STATE_MD5),
        "/joint_states": ("sensor_msgs/JointState", JointState._md5sum),
        "/odom": ("nav_msgs/Odometry", Odometry._md5sum),
        "/tf": ("tf2_msgs/TFMessage", TFMessage._md5sum),
        "/tf_static": ("tf2_msgs/TFMessage", TFMessage._md5sum),
        "/scan": ("sensor_msgs/LaserScan", LaserScan._md5sum),
        "/cmd_vel": ("geometry_msgs/Twist", Twist._md5sum),
        "/clock": ("rosgraph_msgs/Clock", Clock._md5sum),
        "/ground_truth/odom": ("nav_msgs/Odometry", Odometry._md5sum),
        "/map_truth": ("nav_msgs/OccupancyGrid", OccupancyGrid._md5sum),
    }
    with rosbag.Bag(str(lab_loop / "run.bag")) as bag:
        info = bag.get_type_and_topic_info()
        assert set(info.topics) == set(expected)
        for topic, (datatype, md5) in expected.items():
            assert info.topics[topic].msg_type == datatype, topic
            assert info.msg_types[datatype] == md5, topic
            assert info.topics[topic].message_count > 0, topic
        latched = {c.topic: c.header.get("latching") for c in bag._get_connections()}
    assert latched["/tf_static"] == b"1" and latched["/map_truth"] == b"1"


def test_sensor_state_is_the_original_message(lab_loop):
    # The md5 of the shipped .msg by Debian's genmsg, as catkin computes it.
    import genmsg
    import genmsg.gentools
    import genmsg.msg_loader

    context = genmsg.MsgContext.create_default()
    spec = genmsg.msg_loader.load_msg_from_file(
        context, str(REPO / "tools/ros/msg/turtlebot3_msgs/SensorState.msg"),
        "turtlebot3_msgs/SensorState")
    genmsg.msg_loader.load_depends(context, spec, {"std_msgs": ["/usr/share/std_msgs/msg"]})
    assert genmsg.gentools.compute_md5(context, spec) == SENSOR_STATE_MD5
    with rosbag.Bag(str(lab_loop / "run.bag")) as bag:
        ours = next(c for c in bag._get_connections() if c.topic == "/sensor_state")
    assert ours.md5sum == SENSOR_STATE_MD5
    if not SHARED_BAG.exists():
        pytest.skip(f"{SHARED_BAG} is absent: the definition is not compared with the course's")
    with rosbag.Bag(str(SHARED_BAG)) as bag:
        course = next(c for c in bag._get_connections() if c.topic == "/sensor_state")
    assert ours.msg_def == course.msg_def  # comments and all, as the real robot sends it


def test_ticks_equal_drives_encoders_csv(lab_loop):
    rows = "".join("%.6f,%d,%d\n" % (m.header.stamp.to_sec(), m.left_encoder, m.right_encoder)
                   for m, _ in messages(lab_loop / "run.bag", "/sensor_state"))
    csv = (lab_loop / "drive" / "encoders.csv").read_text()
    assert "t_s,left_ticks,right_ticks\n" + rows == csv
    joints = messages(lab_loop / "run.bag", "/joint_states")
    last = joints[-1][0]
    assert last.name == ["wheel_left_joint", "wheel_right_joint"]
    _, left, right = (float(v) for v in csv.splitlines()[-1].split(","))
    assert last.position[0] == pytest.approx(left * 2 * math.pi / 4096, abs=1e-9)
    assert last.position[1] == pytest.approx(right * 2 * math.pi / 4096, abs=1e-9)


def test_scans_equal_drives_scans_jsonl(lab_loop):
    scans = messages(lab_loop / "run.bag", "/scan")
    lines = (lab_loop / "drive" / "scans.jsonl").read_text().splitlines()
    assert len(scans) == len(lines) > 0
    for (scan, t), line in zip(scans, lines):
        expected = json.loads(line)
        assert scan.header.frame_id == "base_scan"
        assert scan.header.stamp.to_sec() == pytest.approx(expected["stamp"], abs=1e-9)
        for key in ("angle_min", "angle_increment", "time_increment", "scan_time", "range_min",
                    "range_max"):
            assert getattr(scan, key) == np.float32(expected[key]), key
        assert scan.angle_max == np.float32(expected["angle_min"] + 359 * expected["angle_increment"])
        for r, want in zip(scan.ranges, expected["ranges"]):
            assert (math.isinf(r) if want is None else micrometres(r) == want)


def test_tf_chain_is_complete_at_every_scan_stamp(lab_loop):
    import warnings

    import rospy
    import tf2_ros

    warnings.filterwarnings("ignore", "(translation|rotation) should be of type")  # rosbag's

    buffer = tf2_ros.BufferCore(rospy.Duration(3600))
    for m, _ in messages(lab_loop / "run.bag", "/tf_static"):
        for tf in m.transforms:
            buffer.set_transform_static(tf, "bag")
    for m, _ in messages(lab_loop / "run.bag", "/tf"):
        for tf in m.transforms:
            buffer.set_transform(tf, "bag")
    odom = {round(m.header.stamp.to_sec(), 6): m for m, _ in messages(lab_loop / "run.bag", "/odom")}
    first = messages(lab_loop / "run.bag", "/odom")[0][0].pose.pose
    assert (first.position.x, first.position.y, first.orientation.z) == (0.0, 0.0, 0.0)
    summary = json.loads((lab_loop / "drive" / "summary.json").read_text())
    mx, my, _ = summary["lidar_mount"]
    checked = 0
    scans = messages(lab_loop / "run.bag", "/scan")
    # ROS reads time 0 as "no time": the run's first instant is stamped 1 ns.
    assert scans[0][0].header.stamp == rospy.Time(0, 1)
    for scan, _ in scans:
        stamp = scan.header.stamp
        tf = buffer.lookup_transform_core("odom", "base_scan", stamp)
        assert tf.transform.translation.z == pytest.approx(0.010 + 0.122)
        at = odom.get(round(stamp.to_sec(), 6))
        if at is not None:  # a scan that began on an odometry sample: the chain composes it
            p, q = at.pose.pose.position, at.pose.pose.orientation
            yaw = 2 * math.atan2(q.z, q.w)
            assert tf.transform.translation.x == pytest.approx(
                p.x + math.cos(yaw) * mx - math.sin(yaw) * my, abs=1e-9)
            checked += 1
        else:
            checked += 1
    assert checked == len(scans)


def test_cmd_vel_is_exactly_zero_when_a_step_stops(lab_loop):
    twists = [m for m, _ in messages(lab_loop / "run.bag", "/cmd_vel")]
    moving = [m.linear.x != 0.0 or m.angular.z != 0.0 for m in twists]
    assert not moving[0] and not moving[-1]
    # lab_loop's steps (a wait, a quarter turn, the lanes, a turn, a nudge): at least four runs of
    # motion, each ended by an exact zero.
    starts = sum(1 for a, b in zip(moving, moving[1:]) if b and not a)
    assert starts >= 4
    assert all(m.linear.x == 0.0 and m.angular.z == 0.0 for m, mv in zip(twists, moving) if not mv)


def test_truth_is_on_its_own_topics(lab_loop):
    truth = messages(lab_loop / "run.bag", "/ground_truth/odom")
    rows = (lab_loop / "drive" / "truth.csv").read_text().splitlines()[1:]
    assert len(truth) == len(rows)
    m = truth[-1][0]
    t, x, y, _ = (float(v) for v in rows[-1].split(","))
    assert m.header.frame_id == "world" and m.pose.pose.position.x == pytest.approx(x, abs=1e-9)
    (grid, _), = messages(lab_loop / "run.bag", "/map_truth")
    assert grid.info.resolution == pytest.approx(0.05) and len(grid.data) == grid.info.width * grid.info.height
    assert set(grid.data) <= {-1, 0, 100}


def test_real_timing_on_request(have_ros, cli, tmp_path):
    cli("bag", "--world", "turtlebot3_world", "--script", "lab_loop", "--seed", 5,
        "--jitter", 0.03, "--drop-rate", 0.2, "--out", tmp_path / "real.bag")
    cli("drive", "--world", "turtlebot3_world", "--script", "lab_loop", "--seed", 5,
        "--out", tmp_path / "drive")
    states = [m for m, _ in messages(tmp_path / "real.bag", "/sensor_state")]
    rows = (tmp_path / "drive" / "encoders.csv").read_text().splitlines()[1:]
    n = len(rows)
    # 20 % dropped, within 5 standard deviations of the binomial.
    assert abs(len(states) - 0.8 * n) <= 5 * math.sqrt(n * 0.2 * 0.8)
    stamps = np.array([m.header.stamp.to_sec() for m in states])
    assert (np.diff(stamps) > 0).all()
    # The kept messages are the run's samples in order, each stamped up to 30 ms late.
    samples = iter([(float(t), int(left), int(right))
                    for t, left, right in (r.split(",") for r in rows)])
    for m in states:
        t, left, right = next(samples)
        stamp = m.header.stamp.to_sec()
        while (left, right) != (m.left_encoder, m.right_encoder) or stamp > t + 0.03 + 1e-6:
            t, left, right = next(samples)
        assert t - 1e-6 <= m.header.stamp.to_sec() <= t + 0.03 + 1e-6
    assert np.diff(stamps).max() > 2 / 30  # a gap, as the course's real bag has


def test_no_return_as_the_real_driver(have_ros, cli, tmp_path):
    for value, check in (("inf", math.isinf), ("zero", lambda r: r == 0.0)):
        out = tmp_path / f"{value}.bag"
        cli("bag", "--world", "empty", "--script", "lab_loop", "--max-duration", 1,
            "--no-return", value, "--out", out)
        scan = messages(out, "/scan")[0][0]
        assert all(check(r) for r in scan.ranges), value  # nothing within 3.5 m in "empty"


def test_bad_bag_names_are_refused(have_ros, cli, tmp_path):
    result = cli("bag", "--world", "empty", "--script", "lab_loop", "--out", tmp_path / "x.txt",
                 check=False)
    assert result.returncode == 2 and "ends in .bag" in result.stderr
    assert not (tmp_path / "x.txt").exists()


def lab_node_sums(path, until_rest=False):
    """The lab's radius node, written again here with python3-rosbag: ticks summed while cmd_vel
    commands a linear speed, to the zero command (or, until_rest, to the wheels' rest)."""
    with rosbag.Bag(str(path)) as bag:
        events = [(t.to_sec(), topic, m) for topic, m, t in
                  bag.read_messages(topics=["/sensor_state", "/cmd_vel"])]
    recording, stopping, last, sums = False, False, None, [0, 0]
    for _, topic, m in events:
        if topic == "/cmd_vel":
            if m.linear.x != 0.0 and not recording and sums == [0, 0]:
                recording = True
            elif m.linear.x == 0.0 and recording:
                recording, stopping = False, until_rest
            continue
        ticks = (m.left_encoder, m.right_encoder)
        if (recording or stopping) and last is not None:
            steps = [(b - a + 2**31) % 2**32 - 2**31 for a, b in zip(last, ticks)]
            sums = [s + d for s, d in zip(sums, steps)]
            if stopping and steps == [0, 0]:
                stopping = False
        last = ticks
    return sums


@pytest.mark.parametrize("until_rest", [False, True])
def test_calibrate_from_the_courses_own_bag(have_ros, cli_json, until_rest):
    if not SHARED_BAG.exists():
        pytest.skip(f"{SHARED_BAG} is absent")
    args = ["calibrate", "radius", "--from-bag", SHARED_BAG, "--distance", 0.905, "--json"]
    result = cli_json(*args, *(["--until-rest"] if until_rest else []))
    (run,) = result["runs"]
    assert [run["left_ticks"], run["right_ticks"]] == lab_node_sums(SHARED_BAG, until_rest)
    if until_rest:
        # The whole drive: the bag's counters go 13,922 -> 31,795 and 22,291 -> 40,170, all but
        # 1 and 3 ticks of it after the first command; about 0.905 m at 33 mm.
        assert (run["left_ticks"], run["right_ticks"]) == (31795 - 13922 - 1, 40170 - 22291 - 3)
        assert run["longest_gap_s"] > 2.5  # the real robot's 2.56 s gap, inside the run
        assert result["estimate_m"] == pytest.approx(0.033, rel=0.001)
    else:
        # The lab's node stops at the zero cmd_vel: the 3,551 ticks that arrive after the 2.56 s
        # gap behind it are lost, and r comes out 26 % large.
        assert result["estimate_m"] > 0.04


def test_calibrate_from_an_odolab_bag_recovers_the_radius(have_ros, cli, cli_json, tmp_path):
    bag = tmp_path / "radius.bag"
    cli("bag", "--world", "calibration_hall", "--script", "radius_0_75m", "--jitter", 0.02,
        "--drop-rate", 0.1, "--out", bag)
    result = cli_json("calibrate", "radius", "--from-bag", bag, "--distance", 0.75, "--json")
    (run,) = result["runs"]
    assert [run["left_ticks"], run["right_ticks"]] == lab_node_sums(bag)
    assert result["estimate_m"] == pytest.approx(0.033, rel=0.01)
    bag = tmp_path / "turns.bag"
    cli("bag", "--world", "calibration_hall", "--script", "separation_3_turns", "--out", bag)
    result = cli_json("calibrate", "separation", "--from-bag", bag, "--turns", 3, "--json")
    assert result["estimate_m"] == pytest.approx(0.287, rel=0.02)
    missing = cli("calibrate", "radius", "--from-bag", bag, "--distance", 1, "--cmd-topic",
                  "/nope", check=False)
    assert missing.returncode == 2 and "/nope: no such topic" in missing.stderr
