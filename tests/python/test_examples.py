"""The README's Python tour: each example script runs, and says what the lab's formulas and the
truth say it should. Also `cmake --install`: the module and the CLI work from an install."""
import os
import pathlib
import re
import subprocess
import sys

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "tools" / "python" / "examples"


def run_example(name, *args):
    result = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)],
                            capture_output=True, text=True, cwd=REPO, timeout=600)
    assert result.returncode == 0, result.stderr
    return result.stdout


def number(pattern, text):
    match = re.search(pattern, text)
    assert match, (pattern, text)
    return float(match.group(1))


def test_calibrate_by_hand_recovers_radius_and_separation():
    out = run_example("calibrate_by_hand.py")
    r = number(r"wheel radius: ([0-9.]+) m", out)
    b = number(r"wheel separation: ([0-9.]+) m", out)
    # The lab's arithmetic on a normal floor: slip shortens the run by a few tenths of a percent
    # (README "Calibration"); the separation is within a millimetre.
    assert r == pytest.approx(0.033, rel=0.005) and r < 0.033
    assert b == pytest.approx(0.287, abs=0.001)
    assert number(r"formula gives ([0-9.]+) m", out) == pytest.approx(b / 2, abs=2e-6)


def test_student_mapper_matches_odolabs_lab_mapper(tmp_path):
    png = tmp_path / "map.png"
    out = run_example("student_mapper.py", "--png", png)
    student = number(r"student's map: occupied F1 \(1 cell\) ([0-9.]+)", out)
    ours = number(r"odolab Mapper\('lab'\): occupied F1 \(1 cell\) ([0-9.]+)", out)
    same = number(r"same class as odolab's .*: ([0-9.]+) %", out)
    # Two implementations of the lab's mapper (skimage's line in Python, odolab's Bresenham in
    # C++) on the same scans and poses: the same map but for rounding at a few beam ends.
    assert same >= 99.5
    assert student == pytest.approx(ours, abs=0.01) and student > 0.75
    assert png.stat().st_size > 10000


def test_sweep_plot_shows_the_unequal_wheel_bias(tmp_path):
    png = tmp_path / "sweep.png"
    out = run_example("sweep_plot.py", "--out", png, "--trials", 2)
    biases = [float(b) for b in re.findall(r"bias ([+-][0-9.]+) um", out)]
    assert len(biases) == 5
    # Unequal wheels curve the path: the bias grows with the mismatch on either side.
    assert biases[0] < biases[1] < biases[2] and biases[4] < biases[3] < biases[2]
    assert png.stat().st_size > 10000


def test_cmake_install_gives_a_working_module_and_cli(tmp_path):
    build = pathlib.Path(os.environ["PYTHONPATH"].split(os.pathsep)[0]).parent
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", str(build), "--prefix", str(prefix)], check=True,
                   capture_output=True)
    site = next(prefix.glob("lib/python3*/dist-packages"))
    assert list(site.glob("odolab*.so"))
    assert (prefix / "share" / "odolab" / "worlds" / "turtlebot3_world.yaml").exists()
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    env["ODOLAB_WORLDS"] = str(prefix / "share" / "odolab" / "worlds")
    code = ("import odolab; s = odolab.scan('turtlebot3_world', (0.5, 0, 0)); "
            "print(odolab.__file__, len(s))")
    result = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                            text=True, cwd=tmp_path)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith(str(site)) and result.stdout.split()[-1] == "360"
    cli = subprocess.run([str(prefix / "bin" / "odolab"), "scan", "--world", "turtlebot3_world",
                          "--pose", "0.5,0,0"], env=env, capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
