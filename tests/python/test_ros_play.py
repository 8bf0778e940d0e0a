"""The lab's own way of using a bag: `rosbag play` of odolab bags into rospy nodes in the style of
the lab's (the radius estimator subscribing cmd_vel and sensor_state; the mapper turning /scan
and tf into /map), against a roscore of the test's own (a free port, its own ROS_MASTER_URI),
stopped afterwards."""
import os
import pathlib
import signal
import subprocess
import sys
import time
import xmlrpc.client

import pytest

pytest.importorskip("rospy", reason="python3-rospy is not installed (tools/setup.sh)")

NODES = pathlib.Path(__file__).resolve().parent / "ros_nodes"


def test_rosbag_play_into_a_lab_style_radius_node(roscore, sensor_state_py, cli, tmp_path):
    bag = tmp_path / "radius.bag"
    probe = cli("bag", "--world", "calibration_hall", "--script", "radius_0_75m", "--out", bag,
                check=False)
    if "without ROS 1" in probe.stderr:
        pytest.skip("this odolab was built without ROS 1")
    assert probe.returncode == 0, probe.stderr
    node = subprocess.Popen([sys.executable, str(NODES / "wheel_radius_estimator.py"),
                             str(sensor_state_py), "0.75"], env=roscore, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        assert node.stdout.readline().strip() == "ready"
        time.sleep(1.0)  # the subscriptions reach the master
        subprocess.run(["rosbag", "play", "-q", "-r", "4", str(bag)], env=roscore, check=True,
                       timeout=120, stdout=subprocess.DEVNULL)
        out, err = node.communicate(timeout=30)
    finally:
        if node.poll() is None:
            node.kill()
    radius = float(out.split()[-1])
    # The lab's arithmetic at the nominal distance: within 1 % of the true 33 mm.
    assert abs(radius / 0.033 - 1) < 0.01, (out, err)


def set_param(env, name, value):
    xmlrpc.client.ServerProxy(env["ROS_MASTER_URI"]).setParam("/test", name, value)


def test_a_lab_style_mapping_node_makes_a_map_odolab_scores(roscore, cli, cli_json, tmp_path):
    """The lab's mapping pipeline end to end: `rosbag play` of a turtlebot3_world loop (Gazebo's
    /odom, the true pose) into a rospy node in the style of l3_mapping.py (tf lookups,
    skimage lines, /map), `rosbag record /map` as a TA would keep it, and `odolab score` on that
    bag."""
    pytest.importorskip("skimage", reason="python3-skimage is not installed (tools/setup.sh)")
    run = tmp_path / "loop.bag"
    probe = cli("bag", "--world", "turtlebot3_world", "--script", "lab_loop", "--odom", "gazebo",
                "--out", run, check=False)
    if "without ROS 1" in probe.stderr:
        pytest.skip("this odolab was built without ROS 1")
    assert probe.returncode == 0, probe.stderr
    set_param(roscore, "/use_sim_time", True)
    recorded = tmp_path / "map.bag"
    recorder = subprocess.Popen(["rosbag", "record", "-q", "-O", str(recorded), "/map"],
                                env=roscore, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                text=True, start_new_session=True)
    node = subprocess.Popen([sys.executable, str(NODES / "lab_mapper.py"), "0.05"], env=roscore,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    try:
        time.sleep(2.0)  # the subscriptions reach the master
        subprocess.run(["rosbag", "play", "-q", "-r", "2", str(run)], env=roscore, check=True,
                       timeout=300, stdout=subprocess.DEVNULL)
        time.sleep(2.0)  # the last scans are mapped and recorded
    finally:
        for process in (node, recorder):
            if process.poll() is None:
                os.killpg(process.pid, signal.SIGINT)
        out, err = node.communicate(timeout=30)
        recorder.communicate(timeout=30)
        set_param(roscore, "/use_sim_time", False)
    assert out.splitlines()[0] == "ready", err
    mapped = int(out.split("mapped ")[1].split()[0])
    assert mapped >= 200, out  # of the bag's 212 scans
    score = cli_json("score", "--map", recorded, "--world", "turtlebot3_world", "--json")
    assert score["occupied_tol1"]["f1"] >= 0.9, score
    # The same grid saved as map_server's map_saver saves it (trinary PGM, rows from the top, and
    # its YAML) scores the same: odolab reads the bag's grid as the files say it.
    import rosbag
    with rosbag.Bag(str(recorded)) as b:
        grid = [m for _, m, _ in b.read_messages(["/map"])][-1]
    saved = map_saver(grid, tmp_path / "saved")
    same = cli_json("score", "--map", saved, "--world", "turtlebot3_world", "--json")
    for key in ("occupied_tol1", "occupied", "coverage", "free_accuracy", "chamfer_m"):
        assert same[key] == score[key], key


def map_saver(grid, stem):
    """map_server's map_saver (ROS 1): occupied >= 65 black, free <= 25 white, else 205."""
    import numpy as np
    data = np.array(grid.data, dtype=np.int16).reshape(grid.info.height, grid.info.width)
    image = np.full(data.shape, 205, dtype=np.uint8)
    image[(data >= 0) & (data <= 25)] = 254
    image[data >= 65] = 0
    pgm = stem.with_suffix(".pgm")
    pgm.write_bytes(f"P5\n# CREATOR: map_saver.cpp {grid.info.resolution:.3f} m/pix\n"
                    f"{grid.info.width} {grid.info.height}\n255\n".encode() +
                    image[::-1].tobytes())
    o = grid.info.origin.position
    yaml = stem.with_suffix(".yaml")
    yaml.write_text(f"image: {pgm.name}\nresolution: {grid.info.resolution:f}\n"
                    f"origin: [{o.x:f}, {o.y:f}, 0.000000]\nnegate: 0\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n\n")
    return yaml
