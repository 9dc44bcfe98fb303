#!/usr/bin/env python3
"""The Stokes path against the projection method at Re 0.01
(benchmarks/study/stokes.runs, the reference set-up at a/Delta 8): D_xy
against time at eps = 0.6 for every time step of each, and the table of
the steady D_xy (mean over t in [4, 5]) and of the wall time to t = 5.
Usage: plot_stokes.py STOKES_STORE REFERENCE_STORE OUT.png
"""
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from capsule_csv import read_columns, summary_value



def main(stokes, reference, out):
    runs = []  # (label, csv, summary, dt, stokes)
    for name in sorted(os.listdir(stokes)):
        m = re.match(r"(st|ns)_e0\.6_dt(.*)\.csv$", name)
        if m:
            base = os.path.join(stokes, name[:-4])
            runs.append((m.group(1), float(m.group(2)), base))
    runs.append(("ns", 2e-3, os.path.join(reference, "ref_e0.6_64_current")))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    print("regime         dt      steady D_xy   wall s to t=5")
    for kind, dt, base in sorted(runs):
        t, d = read_columns(base + ".csv", "t", "D_xy")
        steady = summary_value(base + ".summary", "steady D_xy")
        wall = summary_value(base + ".summary", "time per step") * \
            summary_value(base + ".summary", "steps")
        label = ("Stokes" if kind == "st" else "Re 0.01") + \
            f", $\\dot\\gamma\\Delta t$ {dt:g}"
        ax.plot(t, d, "-" if kind == "st" else "--", label=label)
        print(f"{'Stokes' if kind == 'st' else 'Re 0.01':10s} {dt:8.0e}   "
              f"{steady:.6f}      {wall:7.1f}")
    ax.set_xlabel(r"$\dot\gamma t$")
    ax.set_ylabel(r"$D_{xy}$")
    ax.set_ylim(0.40, 0.52)
    ax.set_xlim(1, 5)
    ax.set_title(r"NH, $\varepsilon$ = 0.6, box 8R, $a/\Delta$ 8 "
                 "(force area = current)")
    ax.legend(fontsize=8, ncol=2)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
