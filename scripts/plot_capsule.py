#!/usr/bin/env python3
"""Plots capsule.csv of a 'capsule in flow' run: D_xy(t), theta(t)/pi,
L/B/W(t) and V/V0(t), into capsule.png beside it. Without matplotlib it
says so and exits 0: the run itself is done."""
import csv
import os
import sys


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else "results/quickstart"
    path = os.path.join(folder, "capsule.csv")
    with open(path) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], [[float(v) for v in r] for r in rows[1:]]
    if not data:
        print(f"plot_capsule: {path} has no rows")
        return 1
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_capsule: matplotlib is missing (apt-get install "
              "python3-matplotlib); no plot written.")
        return 0
    col = {name.split(" ")[0]: i for i, name in enumerate(header)}
    t = [r[col["t"]] for r in data]
    fig, ax = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    ax[0][0].plot(t, [r[col["D_xy"]] for r in data])
    ax[0][0].set_ylabel("D_xy = (L-B)/(L+B)")
    ax[0][1].plot(t[1:], [r[col["theta/pi"]] for r in data][1:])
    ax[0][1].set_ylabel("theta / pi")
    for name in ("L", "B", "W"):
        ax[1][0].plot(t, [r[col[name]] for r in data], label=name)
    ax[1][0].set_ylabel("semi-axes / R")
    ax[1][0].legend()
    ax[1][1].plot(t, [r[col["V/V0"]] for r in data])
    ax[1][1].set_ylabel("V / V0")
    for a in ax[1]:
        a.set_xlabel("gamma_dot t")
    for a in ax.flat:
        a.grid(alpha=0.3)
    fig.tight_layout()
    out = os.path.join(folder, "capsule.png")
    fig.savefig(out + ".partial.png", dpi=100)
    os.replace(out + ".partial.png", out)
    print(f"plot_capsule: wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
