"""Table and plot of benchmarks/adaptive_study.sh runs.

Usage: plot_adaptive_study.py STORE TABLE.md PLOT.png
Reads STORE/NAME.summary and STORE/NAME.csv of every run stored so far:
a table of the mesh (cells at the start), ranks, time per step, total
time, D_xy at the end, theta/pi, V/V0 - 1, and D_xy(t) of every run on one
plot (left: one colour per capillary number, one line style per mesh)
and, per capillary number, D_xy against that of its finest mesh at the
earliest end time of its runs, over the wall time to it (right).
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
    # One colour per capillary number, one line style per mesh.
    eps = sorted({name.split("_")[0] for name, _, _, _ in runs},
                 key=lambda e: float(e[3:]))
    meshes = sorted({name.split("_", 1)[1] for name, _, _, _ in runs})
    styles = ["-", "--", ":", "-.", (0, (5, 1)), (0, (1, 3)), (0, (3, 1, 1, 1))]
    # Right: per capillary number, D_xy at the earliest end time of its
    # runs (those to gamma_dot t >= 2; shorter ones are timings) against
    # the run with the most cells, and the wall time to that time.
    def at(rows, time):
        return min(rows, key=lambda r: abs(r[0] - time))
    for e in eps:
        group = [r for r in runs if r[0].split("_")[0] == e and
                 r[2][-1][0] >= 2]
        if len(group) < 2:
            continue
        common = min(rows[-1][0] for _, _, rows, _ in group)
        finest = max(group, key=lambda r: int(r[1]["cells"] or 0))
        reference = at(finest[2], common)[1]
        for name, s, rows, total in group:
            point = at(rows, common)
            wall = total * point[0] / rows[-1][0]
            error = 100 * (point[1] / reference - 1)
            colour = f"C{eps.index(e) % 10}"
            right.plot(wall, error, "o", color=colour)
            right.annotate(f"{name} (t {common:g})", (wall, error),
                           fontsize=6, xytext=(4, 2),
                           textcoords="offset points")
    for name, s, rows, total in runs:
        e, mesh = name.split("_", 1)
        colour = f"C{eps.index(e) % 10}"
        left.plot([r[0] for r in rows], [r[1] for r in rows], label=name,
                  color=colour, linestyle=styles[meshes.index(mesh) %
                                                 len(styles)])
    left.set_xlabel("gamma_dot t")
    left.set_ylabel("D_xy")
    left.legend(fontsize=6, ncol=2)
    right.set_xlim(left=0)
    right.set_xscale("symlog", linthresh=100)
    right.set_xlabel("wall time to that time [s]")
    right.set_ylabel("D_xy against the finest mesh of its eps [%]")
    right.set_title("accuracy against cost (D_xy at the earliest end time "
                    "of each eps's runs)", fontsize=8)
    fig.tight_layout()
    fig.savefig(plot, dpi=110)


if __name__ == "__main__":
    main(*sys.argv[1:4])
