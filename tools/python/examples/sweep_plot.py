"""How unequal wheels bias the lab's radius estimate: an odolab.sweep plotted with matplotlib.

The left wheel's true radius varies around the right one's (0.033 m); the robot's software
keeps the nominal 0.033 m. For each left radius the radius experiment (10 m straight) runs
--trials times; the plot shows the estimate's bias against the mean true radius, with its 95 %
confidence interval and the bias the closed form predicts.

Run: PYTHONPATH=build/python python3 tools/python/examples/sweep_plot.py --out sweep_radius.png
"""
import argparse
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import odolab  # noqa: E402

LEFT_RADII = [0.0325, 0.03275, 0.033, 0.03325, 0.0335]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="sweep_radius.png")
    parser.add_argument("--trials", type=int, default=4)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        result = odolab.sweep("radius", {"robot.wheel_radius_left": LEFT_RADII}, folder,
                              trials=args.trials)
    points = result["points"]
    left = [float(p["values"]["robot.wheel_radius_left"]) * 1000 for p in points]
    bias = [p["bias_m"] * 1e6 for p in points]
    low = [(p["mean_m"] - p["ci95_lo_m"]) * 1e6 for p in points]
    high = [(p["ci95_hi_m"] - p["mean_m"]) * 1e6 for p in points]
    predicted = [p["predicted_bias_m"] * 1e6 for p in points]
    for p, b in zip(points, bias):
        print(f"left radius {p['values']['robot.wheel_radius_left']} m: bias {b:+.1f} um "
              f"({100 * p['relative_bias']:+.3f} %), {p['trials']} trials")
    plt.figure(figsize=(6, 4))
    plt.errorbar(left, bias, yerr=[low, high], fmt="o", capsize=3, label="simulated (95 % CI)")
    plt.plot(left, predicted, "--", label="closed-form prediction (geometry, no slip)")
    plt.axhline(0, color="grey", linewidth=0.5)
    plt.xlabel("left wheel's true radius (mm); right 33 mm")
    plt.ylabel("radius estimate's bias (um)")
    plt.title(f"radius experiment, 10 m, {args.trials} trials per point")
    plt.legend()
    plt.savefig(args.out, dpi=100, bbox_inches="tight")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
