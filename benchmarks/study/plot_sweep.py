#!/usr/bin/env python3
"""The paper's Fig. 5 (NH, lambda = 1, D_xy and theta against time for
several eps) redrawn with our Stokes path at h = 10R/96 in the box
10R x 20R x 10R: the runs of stokes_sweep.runs (sw_e*_96) and, for eps 0.15
and 0.6, of stokes_grid.runs (sg_e*_96). Prints the steady values with L,
B, W (R), the compressive area fraction and V/V0 at the end, and marks the
small-deformation limit 25 eps / 12.
Usage: plot_sweep.py SWEEP_STORE GRID_STORE OUT.png
"""
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from capsule_csv import read_columns, summary_value



def main(sweep, grid, out):
    runs = {}
    for store, prefix in ((sweep, "sw"), (grid, "sg")):
        for name in os.listdir(store):
            m = re.match(prefix + r"_e([0-9.]+)_96\.csv$", name)
            if m:
                runs[float(m.group(1))] = os.path.join(store, name)
    fig, (ax_d, ax_t) = plt.subplots(1, 2, figsize=(11, 4.2))
    print("| eps | steady D_xy | steady theta/pi | 25 eps/12 | L, B, W at the"
          " end (R) | compressive area fraction at the end | V/V0 - 1 at"
          " the end |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for eps in sorted(runs):
        csv = runs[eps]
        t, d, th, L, B, W, v, comp = read_columns(
            csv, "t", "D_xy", "theta/pi", "L", "B", "W", "V/V0",
            "compressive_area_fraction")
        summary = csv[:-4] + ".summary"
        dss = summary_value(summary, "steady D_xy")
        tss = summary_value(summary, "steady theta/pi")
        line, = ax_d.plot(t, d, label=f"ε = {eps:g}")
        # theta is undefined for the sphere: from D_xy 0.01 on.
        shown = [k for k, dk in enumerate(d) if dk > 0.01]
        ax_t.plot([t[k] for k in shown], [th[k] for k in shown],
                  color=line.get_color())
        if eps <= 0.075:
            ax_d.axhline(25 * eps / 12, color=line.get_color(), ls=":",
                         lw=0.8)
        theory = f"{25 * eps / 12:.4f}" if eps <= 0.075 else "-"
        print(f"| {eps:g} | {dss:.4f} | {tss:.4f} | {theory} | "
              f"{L[-1]:.3f}, {B[-1]:.3f}, {W[-1]:.3f} | {comp[-1]:.3f} | "
              f"{v[-1] - 1:+.1e} |")
    ax_d.set_xlabel("γ̇t")
    ax_d.set_ylabel("D_xy")
    ax_d.legend(fontsize=8)
    ax_d.set_title("NH, λ = 1, Stokes, h = 10R/96 (dotted: 25ε/12)",
                   fontsize=9)
    ax_t.set_xlabel("γ̇t")
    ax_t.set_ylabel("θ/π")
    ax_t.set_title("inclination", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
