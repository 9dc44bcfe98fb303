#!/usr/bin/python3
"""A red cell in shear: inclination and deformation against strain.

Reads the capsule.csv of each run kept in the store (NAME.csv; the labels
below) and draws theta/pi and D_xy against gamma_dot t, and the angle of a
tracked membrane node about the centroid in the shear plane: a tumbling
cell's node turns with its inclination, a tank-treading one's runs ahead
of it. Prints, per run, the times at which theta passes -pi/2 (flips).
A second figure draws the disc axes of the shape and of the material
(NAME_axes.csv from benchmarks/rbc_axes.py) near the tumbling-to-swinging
transition (lambda = 1, Ca 0.2-0.25) and at Ca 0.1 and 1, at both
resolutions run, R/Delta 8 (NAME) and 12 (NAME_c48, 2562 nodes).
Usage: benchmarks/plot_rbc_shear.py [--store DIR] [--figure PNG]
                                    [--transition PNG]
"""
import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(HERE, "study"))
from capsule_csv import read_table  # noqa: E402
LABELS = {"ca0.1": "Ca 0.1, lambda 5", "ca1": "Ca 1, lambda 5",
          "ca0.1_l1": "Ca 0.1, lambda 1", "ca0.2_l1": "Ca 0.2, lambda 1",
          "ca0.225_l1": "Ca 0.225, lambda 1", "ca0.25_l1": "Ca 0.25, lambda 1",
          "ca0.3_l1": "Ca 0.3, lambda 1", "ca0.5_l1": "Ca 0.5, lambda 1",
          "ca0.7_l1": "Ca 0.7, lambda 1", "ca1_l1": "Ca 1, lambda 1"}
# The runs around the transition at lambda = 1, also run at R/Delta 12.
TRANSITION = ("ca0.2_l1", "ca0.225_l1", "ca0.25_l1")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--store", default=os.path.join(
        ROOT, "doc", "benchmarks", "rbc_shear"))
    parser.add_argument("--figure", default=os.path.join(
        ROOT, "doc", "rbc_shear.png"))
    parser.add_argument("--transition", default=os.path.join(
        ROOT, "doc", "rbc_transition.png"))
    args = parser.parse_args()
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 8), sharex=True)
    names = list(LABELS) + [n + "_c48" for n in TRANSITION]
    for name in names:
        label = (LABELS[name] if name in LABELS else
                 LABELS[name[:-len("_c48")]] + ", R/Delta 12")
        path = os.path.join(args.store, name + ".csv")
        if not os.path.exists(path):
            continue
        c = read_table(path)
        t, theta = c["t"], c["theta/pi"]
        flips = [t[i] for i in range(1, len(t))
                 if theta[i] - theta[i - 1] > 0.5]
        node = [math.atan2(y - cy, x - cx) / math.pi for x, y, cx, cy in
                zip(c["tracked_x"], c["tracked_y"], c["centroid_x"],
                    c["centroid_y"])]
        late = [th for tt, th in zip(t, theta) if tt > 5]
        print(f"{label}: theta passes -pi/2 at gamma_dot t = "
              + (", ".join(f"{f:.2f}" for f in flips) or "never")
              + f"; theta/pi in [{min(late):.3f}, {max(late):.3f}] after "
              f"gamma_dot t = 5; V/V0 at the end {c['V/V0'][-1]:.5f}")
        if name not in LABELS:
            continue
        axes[0].plot(t, theta, label=label)
        axes[1].plot(t, c["D_xy"], label=label)
        axes[2].plot(t, node, label=label)
    axes[0].set_ylabel("theta / pi")
    axes[1].set_ylabel("D_xy")
    axes[2].set_ylabel("tracked node angle / pi")
    axes[2].set_xlabel("gamma_dot t")
    axes[2].set_xlim(0., 30.)  # Ca 0.225's later half: the second figure
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_title("Red cell in shear: Skalak C = 50, E_b = 0.01, "
                      "c0 R = 2.09 (R/Delta 8, 642 nodes)", fontsize=10)
    fig.tight_layout()
    fig.savefig(args.figure, dpi=110)
    print(f"wrote {args.figure}")
    transition(args.store, args.transition, plt)


def transition(store, figure, plt):
    """The disc axis of the shape and of the material (NAME_axes.csv,
    benchmarks/rbc_axes.py) against strain for the runs near the
    transition and the two that bound it, R/Delta 8 solid, 12 dashed."""
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 9), sharex=True)
    for k, name in enumerate(("ca0.1_l1",) + TRANSITION + ("ca1_l1",)):
        for suffix, line in (("", "-"), ("_c48", "--")):
            path = os.path.join(store, name + suffix + "_axes.csv")
            if not os.path.exists(path):
                continue
            c = read_table(path)
            label = LABELS[name] + (", R/Delta 12" if suffix else "")
            for ax, key in zip(axes, ("shape axis angle/pi",
                                      "material axis angle/pi",
                                      "flatness")):
                ax.plot(c["t"], c[key], line, color=f"C{k}", label=label)
    axes[0].set_ylabel("shape's disc axis, angle / pi")
    axes[1].set_ylabel("material's disc axis, angle / pi")
    axes[2].set_ylabel("flatness (least / middle extent)")
    axes[2].set_xlabel("gamma_dot t")
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, ncol=2)
    axes[0].set_title("Red cell, lambda = 1: tumbling turns the shape's "
                      "axis over, swinging keeps it in a range", fontsize=10)
    fig.tight_layout()
    fig.savefig(figure, dpi=110)
    print(f"wrote {figure}")

if __name__ == "__main__":
    main()
