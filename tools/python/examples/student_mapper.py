"""A student's Lab III mapper, fed live by odolab.Simulator and scored against the truth.

The robot drives the lanes of turtlebot3_world under the student's own controller, steering by
the student's own wheel odometry (integrated from the encoder ticks); every LiDAR scan is
placed at that odometry and drawn into a log-odds grid the way the lab's starter code does:
skimage.draw.line per beam, ALPHA = BETA = 1, the last NUM_PTS_OBSTACLE = 3 cells of a beam
occupied. The map is scored with odolab.score and compared, cell by cell, with odolab's own
"lab" mapper given the same scans at the same poses.

Run: PYTHONPATH=build/python python3 tools/python/examples/student_mapper.py [--png map.png]
"""
import argparse
import math

import numpy as np
from skimage.draw import line as ray_trace

import odolab

ALPHA = 1
BETA = 1
MAP_DIM = (7, 7)  # m: the 4 m of the starter code cannot hold the arena's walls
CELL_SIZE = 0.05
NUM_PTS_OBSTACLE = 3
TICKS_PER_REV = 4096
LANES = [(0.55, 0.55), (-0.55, 0.55), (-0.55, -0.55), (0.55, -0.55), (0.55, 0.0)]


class StudentMapper:
    def __init__(self, origin_xy):
        self.width = int(MAP_DIM[0] / CELL_SIZE)
        self.height = int(MAP_DIM[1] / CELL_SIZE)
        self.origin = origin_xy  # world position of cell (0, 0)'s corner
        self.log_odds = np.zeros((self.height, self.width))
        self.seen = np.zeros((self.height, self.width), dtype=bool)

    def cell(self, x, y):
        return (int(math.floor((x - self.origin[0]) / CELL_SIZE)),
                int(math.floor((y - self.origin[1]) / CELL_SIZE)))

    def insert(self, scan, lidar_pose):
        x0, y0, yaw = lidar_pose
        c0, r0 = self.cell(x0, y0)
        for r, angle in zip(scan.ranges, scan.angles):
            if not (scan.range_min <= r <= scan.range_max):  # NaN: no return, skipped
                continue
            c1, r1 = self.cell(x0 + r * math.cos(yaw + angle), y0 + r * math.sin(yaw + angle))
            rr, cc = ray_trace(r0, c0, r1, c1)  # rows are y, as nav_msgs/OccupancyGrid
            inside = (rr >= 0) & (rr < self.height) & (cc >= 0) & (cc < self.width)
            free, hit = slice(None, -NUM_PTS_OBSTACLE), slice(-NUM_PTS_OBSTACLE, None)
            for part, delta in ((free, -BETA), (hit, ALPHA)):
                keep = inside[part]
                self.log_odds[rr[part][keep], cc[part][keep]] += delta
                self.seen[rr[part][keep], cc[part][keep]] = True

    def values(self):
        p = np.exp(self.log_odds) / (1 + np.exp(self.log_odds))
        return np.where(self.seen, np.rint(100 * p), -1).astype(np.int8)


def lidar_pose(base, mount):
    x, y, yaw = base
    mx, my, myaw = mount
    return (x + math.cos(yaw) * mx - math.sin(yaw) * my,
            y + math.sin(yaw) * mx + math.cos(yaw) * my, yaw + myaw)


def run(seed=1):
    sim = odolab.Simulator("turtlebot3_world", seed=seed)
    per_tick = 2 * math.pi * sim.wheel_radius / TICKS_PER_REV
    pose = list(sim.truth_pose)  # the lab resets the odometry at the known start
    last = sim.encoders
    student = StudentMapper((pose[0] - MAP_DIM[0] / 2, pose[1] - MAP_DIM[1] / 2))
    lab = odolab.Mapper("lab", resolution=CELL_SIZE, size=MAP_DIM, origin=(*student.origin, 0.0))
    scans = 0
    for goal in LANES:
        while math.hypot(goal[0] - pose[0], goal[1] - pose[1]) > 0.03:
            error = math.atan2(goal[1] - pose[1], goal[0] - pose[0]) - pose[2]
            error = math.atan2(math.sin(error), math.cos(error))
            sim.command(0.2 if abs(error) < 0.2 else 0.0, max(-1.0, min(1.0, 2.0 * error)))
            out = sim.step(1 / 30)
            for _, left, right in out.encoders:  # the student's odometry, midpoint rule
                dl = (int(left) - last[0]) * per_tick
                dr = (int(right) - last[1]) * per_tick
                last = (int(left), int(right))
                ds, dth = (dl + dr) / 2, (dr - dl) / sim.wheel_separation
                pose[0] += ds * math.cos(pose[2] + dth / 2)
                pose[1] += ds * math.sin(pose[2] + dth / 2)
                pose[2] += dth
            for scan in out.scans:
                at = lidar_pose(pose, sim.lidar_mount)
                student.insert(scan, at)
                lab.insert(scan, at)
                scans += 1
            if sim.time > 300:
                raise RuntimeError("the lanes took more than 300 s")
    return sim, student, lab, scans, pose


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--png", help="also draw the map (matplotlib)")
    args = parser.parse_args()
    sim, student, lab, scans, pose = run(args.seed)
    values = student.values()
    truth = sim.truth_pose
    print(f"drove {sim.time:.1f} s, {scans} scans; odometry end ({pose[0]:.3f}, {pose[1]:.3f}), "
          f"true end ({truth[0]:.3f}, {truth[1]:.3f})")
    ours = odolab.score(values, "turtlebot3_world", resolution=CELL_SIZE,
                        origin=(*student.origin, 0.0))
    theirs = odolab.score(lab, "turtlebot3_world")
    print(f"student's map: occupied F1 (1 cell) {ours['occupied_tol1']['f1']:.4f}")
    print(f"odolab Mapper('lab'): occupied F1 (1 cell) {theirs['occupied_tol1']['f1']:.4f}")
    def classes(v):  # unknown, more likely free, even, more likely occupied
        return np.where(v < 0, -2, np.sign(v.astype(int) - 50))

    same = np.mean(classes(values) == classes(lab.values()))
    print(f"cells in the same class as odolab's (unknown, free, even, occupied): {100 * same:.2f} %")
    if args.png:
        import matplotlib.pyplot as plt
        shown = np.where(values < 0, 50, 100 - values)  # unknown grey, free white, walls black
        plt.imshow(shown, cmap="gray", vmin=0, vmax=100, origin="lower",
                   extent=(student.origin[0], student.origin[0] + MAP_DIM[0],
                           student.origin[1], student.origin[1] + MAP_DIM[1]))
        plt.title(f"student's map at its own odometry: F1 {ours['occupied_tol1']['f1']:.3f}")
        plt.xlabel("x (m)")
        plt.ylabel("y (m)")
        plt.savefig(args.png, dpi=100, bbox_inches="tight")
        print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
