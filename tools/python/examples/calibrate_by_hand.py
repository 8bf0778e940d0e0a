"""The lab's two calibration calculations, written as a student writes them, on odolab.drive.

1. Wheel radius: drive 10 m straight, measure the distance x with a tape, and
   r = 2 x / (dphi_r + dphi_l), the wheels' rotations from their encoder ticks.
2. Wheel separation: turn 10 times on the spot (a laser pointer on the wall says when a turn is
   complete), so dtheta = 10 * 2 pi, and b = r (dphi_r - dphi_l) / dtheta.

Run: PYTHONPATH=build/python python3 tools/python/examples/calibrate_by_hand.py [--seed N]
"""
import argparse
import math

import numpy as np

import odolab

TICKS_PER_REV = 4096  # turtlebot3 firmware: TICK2RAD = 2 pi / 4096


def wheel_rotations(encoders):
    """(dphi_left, dphi_right) in rad over a recording, from int32 counters that may wrap."""
    ticks = encoders[:, 1:].astype(np.int64)
    steps = np.diff(ticks, axis=0)
    steps = (steps + 2**31) % 2**32 - 2**31  # a wrap-around is a small step the other way
    return steps.sum(axis=0) * 2 * math.pi / TICKS_PER_REV


def estimate_radius(seed):
    rec = odolab.drive("calibration_hall", [{"straight_m": 10.0, "speed_mps": 0.2}], seed=seed)
    start, end = rec.truth[0, 1:3], rec.truth[-1, 1:3]
    x = float(np.hypot(*(end - start)))  # the tape measure (exact here)
    dphi_l, dphi_r = wheel_rotations(rec.encoders)
    r = 2 * x / (dphi_r + dphi_l)
    true = rec.config["robot"]["true"]
    return r, (true["wheel_radius_left_m"] + true["wheel_radius_right_m"]) / 2, x


def estimate_separation(seed, r):
    turns = 10
    rec = odolab.drive("calibration_hall",
                       [{"rotate_turns": turns, "yaw_rate_rps": 1.0, "stop_by": "truth"}],
                       seed=seed)
    dphi_l, dphi_r = wheel_rotations(rec.encoders)
    dtheta = turns * 2 * math.pi  # the laser pointer: back on the mark after 10 turns
    b = r * (dphi_r - dphi_l) / dtheta
    return b, rec.config["robot"]["true"]["wheel_separation_m"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=1)
    seed = parser.parse_args().seed
    r, r_true, x = estimate_radius(seed)
    print(f"drove x = {x:.4f} m")
    print(f"wheel radius: {r:.6f} m (true {r_true:.6f} m, {100 * (r / r_true - 1):+.3f} %)")
    b, b_true = estimate_separation(seed, r)
    print(f"wheel separation: {b:.6f} m (true {b_true:.6f} m, {100 * (b / b_true - 1):+.3f} %)")
    # The 2022 report's formula divides by 2 dtheta: that is the half-track, b / 2.
    print(f"the 2022 report's formula gives {b / 2:.6f} m: half the separation")


if __name__ == "__main__":
    main()
