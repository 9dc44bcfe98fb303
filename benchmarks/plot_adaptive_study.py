"""Table and plot of benchmarks/adaptive_study.sh runs.

Usage: plot_adaptive_study.py STORE TABLE.md PLOT.png
Reads STORE/NAME.summary and STORE/NAME.csv of every run stored so far:
a table of the mesh (cells at the start), ranks, time per step, total
time, D_xy at the end, theta/pi, V/V0 - 1, and D_xy(t) of every run on one
plot (left) with the final D_xy against the total wall time (right).
"""
import csv
import glob
import os
import re
import sys


def summary(path):
    values = {"cells": "", "ranks": "1"}
    with open(path) as f:
        for line in f:
            m = re.search(r"fluid (\d+) cells", line)
            if m:
                values["cells"] = m.group(1)
            m = re.search(r"fluid (\d+) x (\d+) x (\d+) cells", line)
            if m:
                values["cells"] = str(int(m.group(1)) * int(m.group(2)) *
                                      int(m.group(3)))
            for key, label in (("per_step", "time per step"),
                               ("steps", "steps"), ("ranks", "ranks"),
                               ("period", "tank-treading period")):
                if line.startswith(label):
                    values[key] = line[len(label):].split()[0]
    return values


def series(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    head = rows[0]
    col = {name.split(" [")[0]: i for i, name in enumerate(head)}
    return [(float(r[col["t"]]), float(r[col["D_xy"]]),
             float(r[col["theta/pi"]]), float(r[col["V/V0"]]))
            for r in rows[1:]]


def main(store, table, plot):
    runs = []
    for path in sorted(glob.glob(os.path.join(store, "*.summary"))):
        name = os.path.basename(path)[:-len(".summary")]
        s = summary(path)
        rows = series(os.path.join(store, name + ".csv"))
        total = float(s.get("per_step", "nan")) * float(s.get("steps", "nan"))
        runs.append((name, s, rows, total))
    with open(table, "w") as out:
        out.write("| run | cells (start) | ranks | s/step | total s | t end "
                  "| D_xy | theta/pi | V/V0 - 1 | period |\n")
        out.write("|---|---|---|---|---|---|---|---|---|---|\n")
        for name, s, rows, total in runs:
            t, d, theta, v = rows[-1]
            out.write(f"| {name} | {s['cells']} | {s['ranks']} | "
                      f"{float(s['per_step']):.3f} | {total:.0f} | {t:g} | "
                      f"{d:.4f} | {theta:.4f} | {v - 1:+.2e} | "
                      f"{s.get('period', 'n/a')} |\n")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing: no plot (python3-matplotlib)")
        return
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    common = min(rows[-1][0] for _, _, rows, _ in runs)
    for name, s, rows, total in runs:
        left.plot([r[0] for r in rows], [r[1] for r in rows], label=name)
        at = min(rows, key=lambda r: abs(r[0] - common))
        wall = total * at[0] / rows[-1][0]
        right.plot(wall, at[1], "o")
        right.annotate(name, (wall, at[1]), fontsize=7, xytext=(4, 2),
                       textcoords="offset points")
    left.set_xlabel("gamma_dot t")
    left.set_ylabel("D_xy")
    left.legend(fontsize=7)
    right.set_xlim(left=0)
    right.set_xlabel(f"wall time to gamma_dot t = {common:g} [s]")
    right.set_ylabel(f"D_xy at gamma_dot t = {common:g}")
    right.set_title("accuracy against cost", fontsize=9)
    fig.tight_layout()
    fig.savefig(plot, dpi=110)


if __name__ == "__main__":
    main(*sys.argv[1:4])
