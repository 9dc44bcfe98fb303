"""D_xy at fixed times against the finest spacing, per series of meshes.

Usage: plot_fixed_time.py STORE EPS TIMES PLOT.png
Reads STORE/epsEPS_adaptiveN_L*.csv and epsEPS_uniformN.csv (runs of
benchmarks/adaptive_study.sh at the default time step) and plots, for each
time in TIMES (comma separated), D_xy against h/R = 10 / (N 2^L) at the
membrane: one line per coarse mesh N and membrane (the band refined, the
far field fixed), the uniform grids as squares. Prints the values it plots. A run
that has not reached a time is left out there (a/Delta = 38.4 runs
shorter); runs with a TAG (another time step) are left out.
"""
import csv
import glob
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def d_xy_at(path, times):
    with open(path) as f:
        rows = [list(map(float, r)) for r in list(csv.reader(f))[1:]]
    found = {}
    for t in times:
        match = [r for r in rows if abs(r[0] - t) < 1e-6]
        if match:
            found[t] = match[0][1]
    return found


def main():
    store, eps, times, plot = sys.argv[1:5]
    times = [float(t) for t in times.split(",")]
    series = {}
    pattern = re.compile(r"eps%s_(adaptive(\d+)_(\d+)|uniform(\d+))(_m\d+)?$"
                         % re.escape(eps))
    for path in sorted(glob.glob(os.path.join(store, "eps%s_*.csv" % eps))):
        name = os.path.basename(path)[:-4]
        m = pattern.match(name)
        if not m:
            continue
        nodes = {"_m5": "10242", "_m6": "40962"}.get(m.group(5), "2562")
        if m.group(2):
            n, level = int(m.group(2)), int(m.group(3))
            label = "coarse %s, band refined, %s nodes" % (m.group(2), nodes)
        else:
            n, level, label = int(m.group(4)), 0, "uniform, %s nodes" % nodes
        h = 10. / (n * 2 ** level)
        values = d_xy_at(path, times)
        series.setdefault(label, []).append((h, name, values))
        print(name, "h/R %.4f" % h,
              " ".join("t=%g: %.5f" % (t, values[t]) for t in times
                       if t in values))
    fig, axes = plt.subplots(1, len(times), figsize=(4.2 * len(times), 4))
    if len(times) == 1:
        axes = [axes]
    for ax, t in zip(axes, times):
        for label, runs in sorted(series.items()):
            points = sorted((h, v[t]) for h, _, v in runs if t in v)
            if not points:
                continue
            hs, ds = zip(*points)
            style = "s" if label.startswith("uniform") else "o-"
            ax.plot(hs, ds, style, label=label)
        # Linear in h from 0: a first-order approach is a straight line
        # and its intercept the limit.
        ax.set_xlim(left=0)
        ax.set_xlabel("finest spacing h / R (a/Delta = R/h)")
        ax.set_ylabel("D_xy at t = %g" % t)
        ax.set_title("eps = %s, t = %g" % (eps, t))
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(plot, dpi=110)


if __name__ == "__main__":
    main()
