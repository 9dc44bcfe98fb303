#!/usr/bin/env python3
"""D_xy / epsilon against time and against epsilon for the small-deformation
runs of a study store (benchmarks/study/small_deformation.runs), with the
first-order theory 25/12 (Neo-Hookean). The left panel shows why a late
average misleads: after the relaxation (a time of order 10 epsilon) D_xy
creeps up at a rate that does not depend on epsilon. The right panel plots
the drift-free value (drift_fit.py: the intercept of a line fitted after the
relaxation) and the value at the end, for the membrane levels of
small_deformation.runs (edge near h/2). The third panel plots the drift-free
value against h / a for each series of one epsilon and one edge / h, with
the first-order extrapolation from 64 and 128 cells to h = 0.
Usage: plot_small_deformation.py STORE OUT.png
"""
import glob
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from capsule_csv import read_columns, summary_overrides
from drift_fit import fit


def load(store):
    runs = {}
    for summary in glob.glob(os.path.join(store, "nh*.summary")):
        name = os.path.basename(summary)[:-len(".summary")]
        overrides = summary_overrides(summary)
        t, d = read_columns(os.path.join(store, name + ".csv"), "t", "D_xy")
        runs[name] = (overrides, t, d)
    return runs


def main():
    store, out = sys.argv[1:3]
    runs = load(store)
    fig, (ax0, ax1, ax2) = plt.subplots(1, 3, figsize=(15, 4.2))
    series, grids = {}, {}
    # The membrane level with the edge near h / 2 on each grid.
    half = {"32": "3", "64": "4", "96": "5", "128": "5"}
    for name, (o, t, d) in sorted(runs.items()):
        if "Fluid/Box extent" in o or o.get("Fluid/Reynolds number") != "0.01":
            continue
        eps = float(o["Membrane/Capillary number"])
        cells = o["Fluid/Cells"].split(",")[0]
        level = o["Membrane/Icosphere level"]
        intercept, _, end = fit(os.path.join(store, name + ".csv"), eps)
        if cells != "96":
            edge = "h/2" if level == half[cells] else "h"
            grids.setdefault((eps, edge), []).append(
                (10 / int(cells), intercept))
        if level != half[cells]:
            continue
        ax0.plot(t, [y / eps for y in d], label=f"{cells}, eps {eps:g}")
        series.setdefault(cells, []).append((eps, intercept, end))
    ax0.axhline(25 / 12, color="k", ls="--", label="25/12")
    ax0.set_xlabel("gamma_dot t")
    ax0.set_ylabel("D_xy / epsilon")
    ax0.set_ylim(1.8, 2.7)
    ax0.legend(fontsize=6, ncol=2)
    for k, (cells, values) in enumerate(sorted(series.items(), key=lambda c: int(c[0]))):
        values.sort()
        ax1.plot([v[0] for v in values], [v[1] for v in values], "o-",
                 color=f"C{k}", label=f"{cells} cells, drift-free")
        ax1.plot([v[0] for v in values], [v[2] for v in values], "x:",
                 color=f"C{k}", label=f"{cells} cells, at t = 1.5")
    ax1.axhline(25 / 12, color="k", ls="--", label="25/12 (Barthes-Biesel)")
    ax1.set_xscale("log")
    ax1.set_xlabel("epsilon")
    ax1.set_ylabel("D_xy / epsilon")
    ax1.legend(fontsize=7)
    for k, ((eps, edge), values) in enumerate(sorted(grids.items())):
        values.sort()
        if len(values) < 2 or values[0][0] != 10 / 128:
            continue  # the extrapolation needs 64 and 128 cells
        (h1, d1), (h2, d2) = values[0], values[1]
        limit = d1 - h1 * (d2 - d1) / (h2 - h1)
        ax2.plot([v[0] for v in values], [v[1] for v in values], "o-",
                 color=f"C{k}", label=f"eps {eps:g}, edge ~ {edge}: "
                 f"limit {limit:.3f}")
        ax2.plot([0, h1], [limit, d1], ":", color=f"C{k}")
    ax2.axhline(25 / 12, color="k", ls="--", label="25/12")
    ax2.set_xlim(left=0)
    ax2.set_xlabel("h / a")
    ax2.set_ylabel("drift-free D_xy / epsilon")
    ax2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    main()
