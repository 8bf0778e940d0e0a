"""Every binding of the odolab module against the CLI on the same arguments: numbers byte for
byte where the CLI writes them, the determinism hash, errors, the GIL and Ctrl-C."""
import csv
import json
import math
import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import odolab

REPO = pathlib.Path(__file__).resolve().parents[2]

# tests/tools/cli/drive_test.cc's script and seed, whose files' FNV-1a hash is pinned there.
DRIVE_SCRIPT = [
    {"twist": [0.0, 0.5], "duration_s": 1},
    {"rotate_turns": 0.17, "yaw_rate_rps": 1.0},
    {"straight_m": 0.2, "speed_mps": 0.2, "stop_by": "truth"},
    {"waypoints": [[0.55, 0.55], [-0.55, 0.55]], "speed_mps": 0.2, "steer_by": "odometry"},
    {"wait_s": 0.5},
]
DRIVE_SCRIPT_YAML = """steps:
  - {twist: [0.0, 0.5], duration_s: 1}
  - {rotate_turns: 0.17, yaw_rate_rps: 1.0}
  - {straight_m: 0.2, speed_mps: 0.2, stop_by: truth}
  - {waypoints: [[0.55, 0.55], [-0.55, 0.55]], speed_mps: 0.2, steer_by: odometry}
  - {wait_s: 0.5}
"""
PINNED_DRIVE_HASH = 0x57089773378C2C05  # tests/tools/cli/drive_test.cc


def fnv1a(data, h=0xCBF29CE484222325):
    for byte in data:
        h = ((h ^ byte) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def micrometres(value):
    """std::round(value * 1e6) / 1e6, as the CLI writes ranges (half away from zero)."""
    scaled = value * 1e6
    return math.copysign(math.floor(abs(scaled) + 0.5), scaled) / 1e6


def assert_scan_equals_json(scan, expected):
    assert len(scan) == len(expected["ranges"])
    for key in ("angle_min", "angle_increment", "range_min", "range_max", "time_increment",
                "scan_time", "stamp"):
        assert getattr(scan, key) == expected[key], key
    assert scan.frame_id == expected["frame_id"]
    assert list(scan.true_lidar_pose) == expected["true_lidar_pose"]
    assert scan.ranges.dtype == np.float64
    for i, (r, want) in enumerate(zip(scan.ranges, expected["ranges"])):
        if want is None:
            assert math.isnan(r), i
        else:
            assert micrometres(float(r)) == want, i


@pytest.mark.parametrize("world,pose,extra", [
    ("turtlebot3_world", (0.5, 0.0, 0.0), {}),
    ("turtlebot3_house", (-2.0, 1.0, 0.3), {"seed": 7}),
    ("turtlebot3_world", (0.5, 0.0, 0.0), {"noise": False}),
    ("turtlebot3_world", (-1.5, 0.2, 2.0), {"no_return": "zero", "seed": 3}),
    ("turtlebot3_world", (0.5, 0.0, 1.0), {"overrides": {"lidar.noise": "datasheet"}}),
])
def test_scan_equals_cli_json(cli_json, world, pose, extra):
    args = ["scan", "--world", world, "--pose", ",".join(map(str, pose)), "--json"]
    if "seed" in extra:
        args += ["--seed", extra["seed"]]
    if extra.get("noise") is False:
        args += ["--no-noise"]
    if "no_return" in extra:
        args += ["--no-return", extra["no_return"]]
    for key, value in extra.get("overrides", {}).items():
        args += ["--set", f"{key}={value}"]
    expected = cli_json(*args)
    scan = odolab.scan(world, pose, **extra)
    assert_scan_equals_json(scan, expected)
    assert scan.true_base_pose == pose


def test_scan_no_return_conventions():
    far = odolab.scan("empty", (0.0, 0.0, 0.0), noise=False)
    assert np.isnan(far.ranges).all()  # nothing within 3.5 m: NaN
    zero = odolab.scan("empty", (0.0, 0.0, 0.0), noise=False, no_return="zero")
    assert (zero.ranges == 0.0).all()  # the real driver's 0.0
    assert np.allclose(far.angles, np.arange(360) * far.angle_increment)


def drive_cli(cli, tmp_path, name="cli"):
    script = tmp_path / "script.yaml"
    script.write_text(DRIVE_SCRIPT_YAML)
    out = tmp_path / name
    cli("drive", "--world", "turtlebot3_world", "--script", script, "--seed", 3, "--out", out)
    return out


def test_drive_arrays_equal_the_cli_files_byte_for_byte(cli, tmp_path):
    out = drive_cli(cli, tmp_path)
    rec = odolab.drive("turtlebot3_world", DRIVE_SCRIPT, seed=3)
    encoders = "t_s,left_ticks,right_ticks\n" + "".join(
        "%.6f,%d,%d\n" % (t, left, right) for t, left, right in rec.encoders)
    assert encoders == (out / "encoders.csv").read_text()
    gyro = "t_s,yaw_rate_radps,true_yaw_rate_radps\n" + "".join(
        "%.6f,%.9f,%.9f\n" % tuple(row) for row in rec.gyro)
    assert gyro == (out / "gyro.csv").read_text()
    assert rec.gyro.shape[1] == 3 and len(rec.gyro) > 6 * len(rec.encoders)  # 200 Hz, 30 Hz
    for name, table in (("truth.csv", rec.truth), ("odometry.csv", rec.odometry)):
        text = "t_s,x_m,y_m,yaw_rad\n" + "".join("%.6f,%.9f,%.9f,%.9f\n" % tuple(row)
                                                 for row in table)
        assert text == (out / name).read_text(), name
    lines = (out / "scans.jsonl").read_text().splitlines()
    assert len(lines) == len(rec.scans) > 0
    for scan, line in zip(rec.scans, lines):
        expected = json.loads(line)
        assert_scan_equals_json(scan, expected)
        assert list(scan.true_base_pose) == expected["true_base_pose"]
    summary = json.loads((out / "summary.json").read_text())
    assert rec.summary == summary
    assert rec.config == summary["config"]
    assert rec.encoders.shape == (len(rec.truth), 3) and rec.truth.shape[1] == 4


def test_drive_determinism_hash_is_the_pinned_one_from_python(cli, tmp_path):
    out = drive_cli(cli, tmp_path)
    rec = odolab.drive("turtlebot3_world", DRIVE_SCRIPT, seed=3)
    rec.save(tmp_path / "py")
    h = 0xCBF29CE484222325
    for name in ("encoders.csv", "truth.csv", "odometry.csv", "scans.jsonl"):
        data = (tmp_path / "py" / name).read_bytes()
        assert data == (out / name).read_bytes(), name
        h = fnv1a(data, h)
    assert h == PINNED_DRIVE_HASH, hex(h)
    assert (tmp_path / "py" / "summary.json").read_bytes() == (out / "summary.json").read_bytes()
    for name in ("gyro.csv", "beacons.csv"):
        assert (tmp_path / "py" / name).read_bytes() == (out / name).read_bytes(), name
    # A script file gives the same run as its steps; another seed another one.
    (tmp_path / "s.yaml").write_text(DRIVE_SCRIPT_YAML)
    again = odolab.drive("turtlebot3_world", tmp_path / "s.yaml", seed=3)
    assert np.array_equal(again.truth, rec.truth)
    other = odolab.drive("turtlebot3_world", DRIVE_SCRIPT, seed=4)
    assert not np.array_equal(other.truth, rec.truth)


def test_simulator_closed_loop_drives_one_metre_by_the_students_encoder_arithmetic():
    sim = odolab.Simulator("empty", seed=2)
    assert sim.encoders == (0, 0) and sim.time == 0.0
    x0, y0, _ = sim.truth_pose
    metres_per_tick = 2 * math.pi * sim.wheel_radius / sim.ticks_per_revolution
    start = sim.encoders
    travelled, steps, samples = 0.0, 0, 0
    while travelled < 1.0:
        sim.command(0.15 if 1.0 - travelled > 0.05 else 0.05, 0.0)
        out = sim.step(1 / 30)
        steps += 1
        samples += len(out.encoders)
        left, right = sim.encoders
        travelled = ((left - start[0]) + (right - start[1])) / 2 * metres_per_tick
        assert steps < 30 * 60
    sim.command(0.0, 0.0)
    sim.step(1.0)
    x, y, _ = sim.truth_pose
    # The nominal radius is the true one on this floor: within the stop's overshoot and slip.
    assert math.hypot(x - x0, y - y0) == pytest.approx(1.0, abs=0.01)
    # 30 calls of 1/30 s make exactly 1 s of whole 5 ms steps; one encoder sample per call.
    assert sim.time == pytest.approx((steps + 30) / 30, abs=0.0025)
    assert abs(samples - steps) <= 1


def test_simulator_step_outputs_agree_with_its_counters_and_are_deterministic():
    def run(seed):
        sim = odolab.Simulator("turtlebot3_world", seed=seed)
        sim.command(0.1, 0.3)
        out = sim.step(2.0)
        return sim, out

    a, out_a = run(5)
    b, out_b = run(5)
    _, out_c = run(6)
    assert np.array_equal(out_a.encoders, out_b.encoders)
    assert np.array_equal(out_a.truth, out_b.truth)
    assert not np.array_equal(out_a.truth, out_c.truth)
    assert len(out_a.encoders) == 60 and len(out_a.scans) == 10  # 30 Hz and 5 Hz for 2 s
    assert np.array_equal(out_a.truth[:, 0], out_a.encoders[:, 0])
    assert (np.diff(out_a.encoders[:, 0]) > 0).all() and out_a.encoders[-1, 0] <= a.time
    # Forward and turning left: both counters grow, the right one faster.
    assert (np.diff(out_a.encoders[:, 1:], axis=0) >= 0).all()
    right, left = a.encoders[1], a.encoders[0]
    assert right > left > 0 and right >= out_a.encoders[-1, 2]
    assert np.array_equal(out_a.scans[3].ranges, out_b.scans[3].ranges, equal_nan=True)
    # The truth's (x, y, yaw) of base_link; base_scan sits at the mount behind it.
    x, y, yaw = a.truth_pose
    lx, ly, lyaw = a.true_lidar_pose
    mx, my, _ = a.lidar_mount
    assert lx == pytest.approx(x + math.cos(yaw) * mx - math.sin(yaw) * my, abs=1e-12)
    assert ly == pytest.approx(y + math.sin(yaw) * mx + math.cos(yaw) * my, abs=1e-12)


def test_mapper_equals_odolab_map_from_a_recording(cli, tmp_path):
    # A stationary robot: its odometry is its start pose, so every scan's pose is that one.
    rec = odolab.drive("turtlebot3_world", [{"wait_s": 2.0}], seed=9)
    rec.save(tmp_path / "rec")
    cli("map", "--from", tmp_path / "rec", "--out", tmp_path / "map", "--quiet")
    mapper = odolab.Mapper(world="turtlebot3_world", resolution=0.05)
    x, y, yaw = rec.odometry[0, 1:]
    mx, my, myaw = rec.summary["lidar_mount"]
    lidar = (x + math.cos(yaw) * mx - math.sin(yaw) * my,
             y + math.sin(yaw) * mx + math.cos(yaw) * my, yaw + myaw)
    for line in (tmp_path / "rec" / "scans.jsonl").read_text().splitlines():
        s = json.loads(line)  # the file's ranges, as `map --from` reads them
        ranges = [math.inf if r is None else r for r in s["ranges"]]
        scan = odolab.LaserScan(ranges, s["angle_min"], s["angle_increment"], s["range_min"],
                                s["range_max"], s["time_increment"], s["scan_time"], s["stamp"])
        mapper.insert(scan, lidar, lidar)
    mapper.save(tmp_path / "py" / "map")
    assert (tmp_path / "py" / "map.pgm").read_bytes() == (tmp_path / "map" / "map.pgm").read_bytes()
    assert (tmp_path / "py" / "map.yaml").read_bytes() == (tmp_path / "map" / "map.yaml").read_bytes()
    values = mapper.values()
    assert values.dtype == np.int8 and values.shape == mapper.shape
    assert set(np.unique(values)) <= set(range(-1, 101))


def test_mapper_values_layout_is_map_servers():
    # One beam straight along +x from a pose in a 2 m x 1 m grid: the hit is in row 0 (the
    # origin's row), at the column of x.
    mapper = odolab.Mapper(size=(2.0, 1.0), origin=(0.0, 0.0, 0.0), resolution=0.1)
    assert mapper.shape == (10, 20)
    scan = odolab.LaserScan([1.0], angle_min=0.0, angle_increment=0.1, range_min=0.1, range_max=3.5)
    mapper.insert(scan, (0.05, 0.05, 0.0))
    values = mapper.values()
    # One update each: the end cell hit (p = 0.7), the cells before it missed (p = 0.4).
    assert values[0, 10] == 70
    assert (values[0, 0:10] == 40).all()
    assert (values[1:, :] == -1).all() and (values[0, 11:] == -1).all()
    assert np.isnan(mapper.log_odds()[1:, :]).all()


def test_score_equals_cli_for_a_saved_map_and_in_memory(cli_json, tmp_path):
    rec = odolab.drive("turtlebot3_world", "lab_loop", seed=1)
    mapper = odolab.Mapper(world="turtlebot3_world")
    for scan in rec.scans:
        mapper.insert(scan, scan.true_lidar_pose)
    path = mapper.save(tmp_path / "student_map")
    expected = cli_json("score", "--map", path, "--world", "turtlebot3_world", "--json")
    assert odolab.score(path, "turtlebot3_world") == expected
    in_memory = odolab.score(mapper, "turtlebot3_world")
    as_array = odolab.score(mapper.values(), "turtlebot3_world", resolution=mapper.resolution,
                            origin=mapper.origin)
    for result in (in_memory, as_array):
        for key in ("occupied", "occupied_tol1", "coverage", "free_accuracy", "chamfer_m"):
            assert result[key] == expected[key], key
    assert expected["occupied_tol1"]["f1"] > 0.8
    aligned = cli_json("score", "--map", path, "--world", "turtlebot3_world", "--align", "--json")
    assert odolab.score(path, "turtlebot3_world", align=True) == aligned


def test_calibrate_equals_cli_json(cli_json):
    expected = cli_json("calibrate", "radius", "--trials", 3, "--distance", 2, "--tape-noise", 0,
                        "--json")
    assert odolab.calibrate("radius", trials=3, distance=2, tape_noise=0) == expected
    expected = cli_json("calibrate", "separation", "--trials", 2, "--turns", 2, "--seed", 4,
                        "--set", "robot.wheel_separation=0.29", "--json")
    got = odolab.calibrate("separation", trials=2, turns=2, seed=4,
                           overrides={"robot.wheel_separation": 0.29})
    assert got == expected


def test_sweep_equals_cli(cli, tmp_path):
    cli("sweep", "--experiment", "separation", "--vary", "robot.wheel_separation=0.28,0.29",
        "--trials", 2, "--out", tmp_path / "cli")
    got = odolab.sweep("separation", {"robot.wheel_separation": [0.28, 0.29]}, tmp_path / "py",
                       trials=2)
    points = got.pop("points")
    assert got == json.loads((tmp_path / "cli" / "sweep.json").read_text())
    for name in ("trials.csv", "sweep.csv", "sweep.md"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    # "points" is sweep.csv, row for row and number for number.
    with open(tmp_path / "cli" / "sweep.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(points) == len(rows) == 2
    for point, row in zip(points, rows):
        assert point["point"] == int(row["point"])
        assert point["values"]["robot.wheel_separation"] == row["robot.wheel_separation"]
        for key, value in row.items():
            if key in ("point", "robot.wheel_separation"):
                continue
            assert (point[key] is None) if value == "" else point[key] == float(value), key


def test_input_errors_are_value_errors_with_the_clis_message(cli):
    bad = "tests/bad_inputs/world_negative_radius.yaml"
    result = cli("scan", "--world", bad, "--pose", "0,0,0", check=False)
    assert result.returncode == 2
    cwd = os.getcwd()
    os.chdir(REPO)
    try:
        with pytest.raises(odolab.InputError) as caught:
            odolab.scan(bad, (0.0, 0.0, 0.0))
    finally:
        os.chdir(cwd)
    error = caught.value
    assert isinstance(error, ValueError)
    assert result.stderr.strip() == "odolab: error: " + str(error)
    assert error.file.endswith(".yaml") and error.line >= 0 and error.message
    with pytest.raises(odolab.InputError) as caught:
        odolab.scan("turtlebot3_world", (0.5, 0.0, 0.0), overrides={"lidar.beams": -3})
    assert caught.value.key == "lidar.beams" and caught.value.file == "--set"
    with pytest.raises(odolab.InputError) as caught:
        odolab.scan("turtlebot3_world", (0.0, 0.0, 0.0))  # inside the centre pillar
    assert "overlaps a solid" in str(caught.value)
    with pytest.raises(odolab.InputError) as caught:
        odolab.calibrate("radius", trials=1, distance=1000)
    assert "--distance" in str(caught.value)
    with pytest.raises(odolab.InputError):
        odolab.calibrate("radius", trials=1, no_such_option=1)
    with pytest.raises(odolab.InputError) as caught:
        odolab.drive("turtlebot3_world", [{"straight_m": 1.0, "stop_by": "feel"}])
    assert caught.value.key == "steps[0].stop_by" and caught.value.line == 2
    with pytest.raises(odolab.InputError):
        odolab.Mapper(preset="octomap")
    with pytest.raises(odolab.InputError):
        odolab.scan("no_such_world", (0.0, 0.0, 0.0))
    with pytest.raises(odolab.InputError):
        odolab.score(np.zeros((3, 3), dtype=np.int8), "turtlebot3_world")  # no resolution


def test_long_calls_release_the_gil():
    ticks = 0
    done = threading.Event()

    def work():
        odolab.calibrate("radius", trials=4, distance=5, jobs=1)
        done.set()

    worker = threading.Thread(target=work)
    started = time.monotonic()
    worker.start()
    while not done.is_set():
        time.sleep(0.005)
        ticks += 1
    worker.join()
    elapsed = time.monotonic() - started
    # With the GIL held for the whole call this thread could not have run at all.
    assert elapsed < 0.1 or ticks >= 5, (elapsed, ticks)


@pytest.mark.parametrize("call", [
    "odolab.calibrate('radius', trials=200, distance=50, jobs=1)",
    "odolab.Simulator('turtlebot3_world').step(36000.0)",
    "odolab.drive('empty', [{'wait_s': 36000.0}], max_duration=36001)",
])
def test_ctrl_c_raises_keyboard_interrupt(call):
    code = textwrap.dedent(f"""
        import sys, odolab
        print("ready", flush=True)
        try:
            {call}
        except KeyboardInterrupt:
            print("KeyboardInterrupt", flush=True)
            sys.exit(0)
        print("finished", flush=True)
    """)
    process = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    assert process.stdout.readline().strip() == "ready"
    time.sleep(0.5)
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=60)
    assert process.returncode == 0, err
    assert out.strip() == "KeyboardInterrupt", (out, err)


def test_help_is_useful():
    doc = odolab.__doc__
    for name in ("scan", "drive", "Simulator", "Mapper", "score", "calibrate", "sweep",
                 "InputError"):
        assert name in doc
        assert getattr(odolab, name).__doc__, name
    assert "base_link" in odolab.Simulator.__doc__ and "m/s" in odolab.Simulator.command.__doc__
    assert "NaN" in odolab.LaserScan.__doc__
    assert issubclass(odolab.InputError, ValueError)
    assert "turtlebot3_world" in odolab.worlds() and "waffle_pi" in odolab.robots()
    assert "lab_loop" in odolab.scripts()
