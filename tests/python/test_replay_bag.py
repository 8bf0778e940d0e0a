"""`odolab replay --bag`: a bag's /scan mapped at the robot's odometry. The three pose sources
agree where they must (the bag's /odom and /tf carry the same poses; /sensor_state integrated by
a numpy reimplementation of the firmware's arithmetic gives the same final pose), a real robot's
timing (jitter, drops) costs the map nothing, and `score --frame odom` places an odom-frame map
by the world's spawn exactly as moving its origin by hand does."""
import json
import math
import subprocess

import numpy as np
import pytest

rosbag = pytest.importorskip("rosbag", reason="python3-rosbag is not installed (tools/setup.sh)")

from test_bag import SHARED_BAG  # noqa: E402


@pytest.fixture(scope="module")
def bags(have_ros, cli, tmp_path_factory):
    folder = tmp_path_factory.mktemp("replay_bag")
    common = ("--world", "turtlebot3_world", "--script", "lab_loop", "--seed", 5)
    cli("bag", *common, "--out", folder / "clean.bag")
    cli("bag", *common, "--jitter", 0.03, "--drop-rate", 0.3, "--out", folder / "real.bag")
    cli("bag", *common, "--odom", "gazebo", "--out", folder / "gazebo.bag")
    return folder


def replay(cli, bag, out, *flags):
    cli("replay", "--bag", bag, "--out", out, *flags)
    return json.loads((out / "summary.json").read_text())


def score(cli_json, yaml, *flags):
    return cli_json("score", "--map", yaml, "--world", "turtlebot3_world", "--json", *flags)


def firmware_odometry(path, radius=0.033, separation=0.287, ticks=4096):
    """The midpoint rule on /sensor_state's int32 counters, as the TurtleBot3 firmware."""
    with rosbag.Bag(str(path)) as bag:
        counts = np.array([[m.left_encoder, m.right_encoder]
                           for _, m, _ in bag.read_messages(topics=["/sensor_state"])],
                          dtype=np.int64)
    steps = (np.diff(counts, axis=0) + 2**31) % 2**32 - 2**31
    x = y = yaw = 0.0
    for dl, dr in steps * (2 * math.pi * radius / ticks):
        ds, dyaw = (dl + dr) / 2, (dr - dl) / separation
        x += ds * math.cos(yaw + dyaw / 2)
        y += ds * math.sin(yaw + dyaw / 2)
        yaw += dyaw
    return x, y, math.remainder(yaw, 2 * math.pi)


def test_odom_and_tf_poses_make_the_same_map(bags, cli, tmp_path):
    a = replay(cli, bags / "clean.bag", tmp_path / "odom", "--poses", "odom")
    b = replay(cli, bags / "clean.bag", tmp_path / "tf", "--poses", "tf")
    assert a["scans"] == b["scans"] == 212 and a["lidar_mount_source"] == "/tf_static"
    assert (tmp_path / "odom/map.pgm").read_bytes() == (tmp_path / "tf/map.pgm").read_bytes()


def test_sensor_state_odometry_is_the_firmwares_arithmetic(bags, cli, tmp_path):
    s = replay(cli, bags / "clean.bag", tmp_path / "ss")
    assert s["poses"] == "sensor_state" and s["odometry"]["wheel_radius_left_m"] == 0.033
    x, y, yaw = firmware_odometry(bags / "clean.bag")
    assert s["final_pose"] == pytest.approx([x, y, yaw], abs=1e-9)
    # ... which is what the bag's own /odom (the firmware's) ended at.
    with rosbag.Bag(str(bags / "clean.bag")) as bag:
        last = [m for _, m, _ in bag.read_messages(topics=["/odom"])][-1].pose.pose
    assert s["final_pose"][:2] == pytest.approx([last.position.x, last.position.y], abs=1e-9)
    # Other wheels, other odometry: --set reaches the nominal radius.
    wide = replay(cli, bags / "clean.bag", tmp_path / "wide", "--set",
                  "robot.nominal.wheel_radius=0.0335")
    assert wide["final_pose"] == pytest.approx(list(firmware_odometry(bags / "clean.bag",
                                                                      radius=0.0335)), abs=1e-9)


def test_a_real_robots_timing_costs_the_map_nothing(bags, cli, cli_json, tmp_path):
    clean = replay(cli, bags / "clean.bag", tmp_path / "clean")
    real = replay(cli, bags / "real.bag", tmp_path / "real")
    # The counters are cumulative: a dropped message loses no distance, only resolution (the
    # midpoint rule takes longer steps through the turns).
    assert real["pose_samples"] < 0.8 * clean["pose_samples"]
    assert real["final_pose"] == pytest.approx(list(firmware_odometry(bags / "real.bag")),
                                               abs=1e-9)
    assert math.dist(real["final_pose"][:2], clean["final_pose"][:2]) < 1e-3
    f_clean = score(cli_json, tmp_path / "clean/map.yaml", "--frame", "odom")
    f_real = score(cli_json, tmp_path / "real/map.yaml", "--frame", "odom")
    assert f_clean["occupied_tol1"]["f1"] > 0.85
    assert abs(f_real["occupied_tol1"]["f1"] - f_clean["occupied_tol1"]["f1"]) < 0.02


def test_gazebo_odom_maps_at_the_truth(bags, cli, cli_json, tmp_path):
    """Gazebo's /odom is the true pose in the world: its replay is odolab's own map of the same
    run at the true poses (`odolab map --pose-source truth`), cell for cell in score."""
    replay(cli, bags / "gazebo.bag", tmp_path / "gz", "--poses", "odom", "--clear-no-returns")
    replay(cli, bags / "clean.bag", tmp_path / "fw", "--clear-no-returns")
    cli("drive", "--world", "turtlebot3_world", "--script", "lab_loop", "--seed", 5,
        "--out", tmp_path / "drive")
    cli("map", "--from", tmp_path / "drive", "--pose-source", "truth", "--out", tmp_path / "own")
    truth = score(cli_json, tmp_path / "gz/map.yaml")  # Gazebo's odom is the world frame
    own = score(cli_json, tmp_path / "own/map.yaml")
    firmware = score(cli_json, tmp_path / "fw/map.yaml", "--frame", "odom")
    for key in ("occupied_tol1", "occupied"):
        assert truth[key]["f1"] == pytest.approx(own[key]["f1"], abs=0.005), key
    assert truth["occupied_tol1"]["f1"] >= 0.95
    assert truth["occupied_tol1"]["f1"] > firmware["occupied_tol1"]["f1"]


def test_frame_odom_is_the_spawn_shift(bags, cli, cli_json, tmp_path):
    replay(cli, bags / "clean.bag", tmp_path / "fw")
    yaml = (tmp_path / "fw/map.yaml").read_text()
    line = next(l for l in yaml.splitlines() if l.startswith("origin:"))
    x, y, yaw = json.loads(line.split(":", 1)[1])
    # turtlebot3_world spawns the robot at (0.5, 0, 0): the odom frame is the world moved by it.
    (tmp_path / "fw/shifted.yaml").write_text(
        yaml.replace(line, f"origin: [{x + 0.5!r}, {y!r}, {yaw!r}]"))
    by_flag = score(cli_json, tmp_path / "fw/map.yaml", "--frame", "odom")
    by_hand = score(cli_json, tmp_path / "fw/shifted.yaml")
    for key in ("occupied_tol1", "occupied", "coverage", "free_accuracy"):
        assert by_flag[key] == pytest.approx(by_hand[key], abs=1e-12), key


def test_a_bags_truth_map_scores_one(bags, cli_json):
    truth = score(cli_json, bags / "clean.bag", "--map-topic", "/map_truth")
    assert truth["occupied_tol1"]["f1"] == 1.0 and truth["coverage"] == 1.0


def test_bad_bags_and_flags(have_ros, bags, cli, tmp_path):
    not_a_bag = tmp_path / "x.bag"
    not_a_bag.write_text("hello\n")
    r = cli("replay", "--bag", not_a_bag, "--out", tmp_path / "o", check=False)
    assert r.returncode == 2 and f"{not_a_bag}: not a ROS 1 bag" in r.stderr
    r = cli("replay", "--bag", bags / "clean.bag", "--out", tmp_path / "o", "--poses", "log",
            check=False)
    assert r.returncode == 2 and "a bag's poses are sensor_state, odom or tf" in r.stderr
    r = cli("replay", "--out", tmp_path / "o", check=False)
    assert r.returncode == 2 and "give one of --log FILE" in r.stderr
    r = cli("replay", "--bag", bags / "clean.bag", "--out", tmp_path / "o", "--set",
            "floor.mu=0.1", check=False)
    assert r.returncode == 2 and "the robot's keys only" in r.stderr
    assert not (tmp_path / "o").exists()


def test_the_courses_own_bag_has_no_scan(have_ros, cli, tmp_path):
    if not SHARED_BAG.exists():
        pytest.skip(f"{SHARED_BAG} is absent (../shared/data)")
    r = cli("replay", "--bag", SHARED_BAG, "--out", tmp_path / "o", check=False)
    assert r.returncode == 2
    assert "/scan: no such topic (the bag has /cmd_vel (geometry_msgs/Twist), /sensor_state " \
           "(turtlebot3_msgs/SensorState))" in r.stderr
