#!/usr/bin/env python3
"""V/V0 - 1 and D_xy against time for the three fluid discretizations of
benchmarks/study/staggered.runs (collocated finite difference, staggered,
collocated finite element), in shear at epsilon = 0.15 and 0.6 and in
planar extension at epsilon = 0.12, 64 cells; and the staggered grid's
leak with Adams-Bashforth 2 nodes against the grid.
Usage: plot_grids.py STORE OUT.png
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from capsule_csv import read_columns


def series(store, name):
    path = os.path.join(store, name + ".csv")
    if not os.path.exists(path):
        return None
    t, d, v = read_columns(path, "t", "D_xy", "V/V0")
    return t, d, [x - 1 for x in v]


def main():
    store, out = sys.argv[1], sys.argv[2]
    cases = [("e0.15_64", "shear, $\\epsilon$ = 0.15"),
             ("e0.6_64", "shear, $\\epsilon$ = 0.6"),
             ("ext_64", "planar extension, $\\epsilon$ = 0.12")]
    grids = [("fd", "collocated, finite difference FFT", "tab:red"),
             ("st", "staggered, FFT", "tab:blue"),
             ("fe", "collocated, finite element", "tab:green")]
    fig, axes = plt.subplots(2, 4, figsize=(18, 8))
    for column, (case, title) in enumerate(cases):
        for prefix, label, colour in grids:
            s = series(store, prefix + "_" + case)
            if s is None:
                continue
            axes[0, column].plot(s[0], s[1], color=colour, label=label)
            axes[1, column].plot(s[0], [100 * v for v in s[2]], color=colour,
                                 label=label)
        axes[0, column].set_title(title + ", 64 x 64 x 32")
        axes[0, column].set_ylabel("$D_{xy}$")
        axes[1, column].set_ylabel("V/V0 - 1 [%]")
        axes[1, column].set_xlabel("$\\dot\\gamma t$")
        axes[1, column].axhline(0, color="k", lw=0.5)
    axes[0, 0].legend(fontsize=8)
    for name, label, style in [("st_e0.15_48_ab2", "48 cells", ":"),
                               ("st_e0.15_64_ab2", "64 cells", "-"),
                               ("st_e0.15_96_ab2", "96 cells", "--"),
                               ("st_e0.15_64", "64 cells, forward Euler", "-."),
                               ("st_e0.15_64_dt1e-3",
                                "64 cells, forward Euler, dt/2", (0, (1, 3)))]:
        s = series(store, name)
        if s is None:
            continue
        axes[1, 3].plot(s[0], [100 * v for v in s[2]], "k", ls=style,
                        label=label)
    axes[1, 3].set_title("staggered, $\\epsilon$ = 0.15: the leak left")
    axes[1, 3].set_xlabel("$\\dot\\gamma t$")
    axes[1, 3].set_ylabel("V/V0 - 1 [%] (Adams-Bashforth 2 unless noted)")
    axes[1, 3].axhline(0, color="k", lw=0.5)
    axes[1, 3].legend(fontsize=8)
    axes[0, 3].axis("off")
    fig.tight_layout()
    fig.savefig(out, dpi=90)


if __name__ == "__main__":
    main()
