"""`odolab ros`, the live node that is the robot, driven by a rospy node of the test's
(ros_nodes/live_probe.py) against a roscore of the test's own: /sensor_state and /odom move as the
kinematics predict, /clock advances, and `reset` zeroes the counters and the odometry."""
import json
import math
import pathlib
import signal
import subprocess
import sys
import time
import xmlrpc.client

import pytest

pytest.importorskip("rospy", reason="python3-rospy is not installed (tools/setup.sh)")

NODES = pathlib.Path(__file__).resolve().parent / "ros_nodes"
RADIUS = 0.033  # the Waffle Pi's, true and nominal
SEPARATION = 0.287
TICK_M = 2 * math.pi * RADIUS / 4096


def published(env, topic):
    master = xmlrpc.client.ServerProxy(env["ROS_MASTER_URI"])
    _, _, topics = master.getPublishedTopics("/test", "")
    return any(name == topic for name, _ in topics)


def start_robot(odolab_binary, env, *flags):
    robot = subprocess.Popen([odolab_binary, "ros", "--world", "calibration_hall", *flags],
                             env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 30
    while not published(env, "/clock"):
        if robot.poll() is not None:
            out, err = robot.communicate()
            if "without ROS 1" in err:
                pytest.skip("this odolab was built without ROS 1")
            pytest.fail(f"odolab ros exited {robot.returncode}: {err}")
        assert time.monotonic() < deadline, "odolab ros did not advertise /clock"
        time.sleep(0.1)
    return robot


def yaw(pose):
    return 2 * math.atan2(pose[2], pose[3])


def test_live_node_moves_as_the_kinematics_predict_and_resets(roscore, sensor_state_py,
                                                              odolab_binary):
    robot = start_robot(odolab_binary, roscore)  # real time, as a student runs it
    try:
        probe = subprocess.run([sys.executable, str(NODES / "live_probe.py"),
                                str(sensor_state_py), "0.1", "0.5"], env=roscore,
                               capture_output=True, text=True, timeout=120)
        assert probe.returncode == 0, probe.stderr
        stages = json.loads(probe.stdout.splitlines()[-1])
    finally:
        robot.send_signal(signal.SIGINT)
        out, err = robot.communicate(timeout=30)
    # Ctrl-C stops it, after a summary of what it did.
    assert robot.returncode == 130, err
    assert "received" in err and "1 reset" in err, err

    start, straight, turn, reset = (stages[k] for k in ("start", "straight", "turn", "reset"))
    assert stages["use_sim_time"] is True
    # /clock advances with the run (2 s + 1 s rest per motion, 0.5 s after the reset: 6.5 s, less
    # a 10 ms /clock period at either end, as each snapshot reads the last /clock received) and
    # the messages are stamped in that time.
    assert stages["clock_monotonic"]
    assert reset["clock"] - start["clock"] >= 6.5 - 2 * 0.01
    for s in stages.values():
        if isinstance(s, dict):
            assert abs(s["stamp"] - s["clock"]) < 0.1, s

    # Straight: 0.1 m/s for the 2 s the node commanded it (as long as it was on by the node's
    # clock: the robot sees both ends equally late) is 0.2 m (the 0.1 s ramp up at 1 m/s^2 loses
    # 5 mm, the ramp down gives them back), both wheels alike; /odom is the firmware's arithmetic
    # on those ticks, and the truth agrees.
    assert 2.0 <= straight["on"] < 2.5
    dl = straight["ticks"][0] - start["ticks"][0]
    dr = straight["ticks"][1] - start["ticks"][1]
    distance = (dl + dr) / 2 * TICK_M
    assert abs(distance - 0.1 * straight["on"]) < 0.012, (dl, dr, straight["on"])
    assert abs(dl - dr) <= 0.01 * dl
    odom_step = math.hypot(straight["odom"][0] - start["odom"][0],
                           straight["odom"][1] - start["odom"][1])
    assert abs(odom_step - distance) < 0.001
    truth_step = math.hypot(straight["truth"][0] - start["truth"][0],
                            straight["truth"][1] - start["truth"][1])
    assert abs(truth_step - distance) < 0.01 * distance

    # In place: 0.5 rad/s for 2 s is 1 rad, the wheels opposite.
    dl = turn["ticks"][0] - straight["ticks"][0]
    dr = turn["ticks"][1] - straight["ticks"][1]
    assert dl < 0 < dr and abs(dl + dr) <= 0.02 * dr
    turned = (dr - dl) * TICK_M / SEPARATION
    assert abs(turned - 0.5 * turn["on"]) < 0.06, (dl, dr, turn["on"])
    odom_turn = math.remainder(yaw(turn["odom"]) - yaw(straight["odom"]), 2 * math.pi)
    assert abs(odom_turn - turned) < 0.002

    # reset: the counters and the odometry from zero, the robot at rest where it was.
    assert reset["ticks"] == [0, 0]
    assert reset["odom"] == [0.0, 0.0, 0.0, 1.0]
    assert math.hypot(reset["truth"][0] - turn["truth"][0],
                      reset["truth"][1] - turn["truth"][1]) < 0.001


def test_live_node_as_fast_as_possible_stops_at_its_time_limit(roscore, odolab_binary):
    result = subprocess.run([odolab_binary, "ros", "--world", "calibration_hall",
                             "--as-fast-as-possible", "--max-duration", "20"], env=roscore,
                            capture_output=True, text=True, timeout=120)
    if "without ROS 1" in result.stderr:
        pytest.skip("this odolab was built without ROS 1")
    assert result.returncode == 0, result.stderr
    # 30 Hz encoder, 5 Hz LiDAR for 20 simulated s.
    assert "ran 20.00 simulated s: 600 /sensor_state (0 dropped), 100 /scan" in result.stderr


def test_live_node_without_a_master_says_so(odolab_binary, roscore):
    env = dict(roscore, ROS_MASTER_URI="http://127.0.0.1:9")
    result = subprocess.run([odolab_binary, "ros", "--world", "calibration_hall"], env=env,
                            capture_output=True, text=True, timeout=60)
    if "without ROS 1" in result.stderr:
        pytest.skip("this odolab was built without ROS 1")
    assert result.returncode == 1
    assert "no ROS master answers at http://127.0.0.1:9" in result.stderr


def test_rosnode_kill_stops_it_cleanly(roscore, odolab_binary):
    robot = start_robot(odolab_binary, roscore)
    try:
        subprocess.run(["rosnode", "kill", "/odolab"], env=roscore, check=True, timeout=30,
                       capture_output=True)
        out, err = robot.communicate(timeout=30)
    finally:
        if robot.poll() is None:
            robot.kill()
    assert robot.returncode == 0, err
    assert "ran " in err and "simulated s:" in err, err
