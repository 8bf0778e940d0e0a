"""odolab from Python, measured: scans/s into odolab.Mapper against the lab's own Python way
(scikit-image's line per beam, as the ROB521 starter code), on the same scans at the same poses,
and the simulator's real-time factor under a Python control loop at 30 Hz.

Run: PYTHONPATH=build/python python3 tools/python/bench_python.py [--repetitions 5] [--quick]
Prints a Markdown table (medians of the repetitions, one process, one core for the mapper).
"""
import argparse
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "examples"))

import odolab  # noqa: E402
from student_mapper import StudentMapper  # noqa: E402


def median_time(repetitions, work):
    times = []
    for _ in range(repetitions):
        start = time.perf_counter()
        work()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--quick", action="store_true", help="a short check that it runs")
    args = parser.parse_args()
    reps = 1 if args.quick else args.repetitions
    rec = odolab.drive("turtlebot3_world", "lab_loop", seed=1)
    scans = rec.scans[:20] if args.quick else rec.scans
    poses = [s.true_lidar_pose for s in scans]

    def odolab_mapper(preset):
        def work():
            mapper = odolab.Mapper(preset, resolution=0.05, size=(7.0, 7.0), origin=(-3.0, -3.5, 0))
            for scan, pose in zip(scans, poses):
                mapper.insert(scan, pose)
        return work

    def student():
        mapper = StudentMapper((-3.0, -3.5))
        for scan, pose in zip(scans, poses):
            mapper.insert(scan, pose)

    rows = []
    t_student = median_time(reps, student)
    for name, work in (("odolab.Mapper('default').insert", odolab_mapper("default")),
                       ("odolab.Mapper('lab').insert", odolab_mapper("lab"))):
        t = median_time(reps, work)
        rows.append((name, f"{len(scans) / t:,.0f} scans/s", f"{t_student / t:,.0f}x"))
    rows.append(("skimage.draw.line per beam (the starter code's way)",
                 f"{len(scans) / t_student:,.0f} scans/s", "1x"))

    simulated = 5.0 if args.quick else 60.0

    def control_loop():
        sim = odolab.Simulator("turtlebot3_world", seed=1)
        steps = int(round(simulated * 30))
        for i in range(steps):
            sim.command(0.0, 0.5)  # turning on the spot: no wall in reach
            sim.step(1 / 30)

    t = median_time(reps, control_loop)
    rows.append(("odolab.Simulator, Python loop at 30 Hz, LiDAR on",
                 f"{simulated / t:,.0f}x real time", ""))
    print(f"{len(scans)} scans of lab_loop (360 beams, 5 cm cells), {reps} repetitions, medians\n")
    print("| what | speed | vs the starter code's way |")
    print("|---|---|---|")
    for row in rows:
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
