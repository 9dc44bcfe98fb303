#!/usr/bin/env python3
"""The x period's effect, drawn (issue 30; doc/validation.md, "The x period
matters too"). Left: the steady D_xy against the x period L (10R to 80R,
walls at +-10R, z period 10R, h = 10R/64) relative to the largest period
run, NH at every eps of x_period.runs and lambda = 5 (viscosity_ratio.runs,
over gamma_dot t in [15, 20]; its 80R run ends at 10, so its 80R point is
drawn over [8, 10], with the other periods over the same window). Right:
each doubling's change of D_xy against time, for NH at eps 0.6 and lambda =
5: the first two build up as the capsule deforms, the third (40R -> 80R)
stays at zero.
Usage: plot_x_period.py X_STORE GRID_STORE VR_STORE OUT.png
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from capsule_csv import read_columns, window_mean  # noqa: E402
from x_period_fit import runs  # noqa: E402

PERIODS = (10, 20, 40, 80)
LAMBDA5 = "vr_l5_e0.6_64_dt2e-2"


def lambda5_paths(vr):
    return [os.path.join(vr, LAMBDA5 + ("" if L == 10 else f"_x{L}") + ".csv")
            for L in PERIODS]


def nh_paths(x_store, grid, eps):
    files = runs(x_store, grid, eps)
    return [f[:-len(".summary")] + ".csv" for f in files] if files else []


def doublings(paths):
    """The sample times common to all runs (after the start, where D_xy is
    still 0) and per pair of successive periods the relative change of
    D_xy at them."""
    series = [dict(zip(*read_columns(p, "t", "D_xy"))) for p in paths
              if os.path.exists(p)]
    times = sorted(t for t in set.intersection(*(set(s) for s in series))
                   if t > 0.)
    return times, [[100 * (b[t] / a[t] - 1) for t in times]
                   for a, b in zip(series, series[1:])]


def main(x_store, grid, vr, out):
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.6))
    for k, eps in enumerate(("0.0375", "0.075", "0.15", "0.3", "0.6")):
        paths = nh_paths(x_store, grid, eps)
        if not paths:
            continue
        d = [window_mean(p, (4.8, 6.)) for p in paths]
        left.plot(PERIODS[:len(d)], [100 * (x / d[-1] - 1) for x in d], "o-",
                  color=f"C{k}", label=f"NH, eps {eps} ([4.8, 6])")
    paths = [p for p in lambda5_paths(vr) if os.path.exists(p)]
    for window, line in (((15., 20.), "s-"), ((8., 10.), "s--")):
        d = [window_mean(p, window) for p in paths]
        d = [x for x in d if x is not None]
        left.plot(PERIODS[:len(d)], [100 * (x / d[-1] - 1) for x in d], line,
                  color="k", label=f"NH lambda 5, eps 0.6 ([{window[0]:g}, "
                  f"{window[1]:g}])")
    left.set_xscale("log", base=2)
    left.set_xticks(PERIODS, [f"{L}R" for L in PERIODS])
    left.axhline(0., color="0.6", lw=0.8)
    left.set_xlabel("x period L (walls at +-10R, z period 10R)")
    left.set_ylabel("D_xy / D_xy(largest L) - 1 (%)")
    left.set_title("steady D_xy against the x period, h = 10R/64")
    left.legend(fontsize=8)

    for paths, label, colour in (
            (nh_paths(x_store, grid, "0.6"), "NH, eps 0.6", "C4"),
            (lambda5_paths(vr), "NH lambda 5, eps 0.6", "k")):
        times, steps = doublings(paths)
        for j, (step, style) in enumerate(zip(steps, ("-", "--", ":"))):
            right.plot(times, step, style, color=colour,
                       label=f"{label}: {PERIODS[j]}R -> {PERIODS[j + 1]}R")
    right.axhline(0., color="0.6", lw=0.8)
    right.set_xlabel("gamma_dot t")
    right.set_ylabel("change of D_xy per doubling (%)")
    right.set_title("how each doubling's effect builds up in time")
    right.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
