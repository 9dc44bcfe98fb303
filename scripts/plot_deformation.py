#!/usr/bin/env python3
"""Plots deformation.csv of a membrane demonstration run: D_xy and theta/pi
against the amplitude, and the tension range. Writes deformation.png beside
the CSV. Without matplotlib it says so and exits 0: the run itself is done."""
import csv
import os
import sys


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else "results/quickstart"
    path = os.path.join(folder, "deformation.csv")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print(f"plot_deformation: {path} has no rows")
        return 1
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_deformation: matplotlib is missing (apt-get install "
              "python3-matplotlib); no plot written.")
        return 0
    a = [float(r["amplitude"]) for r in rows]
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    ax[0].plot(a, [float(r["D_xy"]) for r in rows], "o-")
    ax[0].set_xlabel("amplitude a")
    ax[0].set_ylabel("D_xy = (L-B)/(L+B)")
    ax[1].plot(a[1:], [float(r["theta/pi"]) for r in rows][1:], "o-")
    ax[1].set_xlabel("amplitude a")
    ax[1].set_ylabel("theta / pi")
    ax[2].plot(a, [float(r["tau_max/G_s"]) for r in rows], "o-", label="max")
    ax[2].plot(a, [float(r["tau_min/G_s"]) for r in rows], "s-", label="min")
    ax[2].set_xlabel("amplitude a")
    ax[2].set_ylabel("principal tension / G_s")
    ax[2].legend()
    for axis in ax:
        axis.grid(alpha=0.3)
    fig.tight_layout()
    out = os.path.join(folder, "deformation.png")
    fig.savefig(out + ".partial.png", dpi=100)
    os.replace(out + ".partial.png", out)
    print(f"plot_deformation: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
