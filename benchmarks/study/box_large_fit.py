#!/usr/bin/env python3
"""The box at eps 0.9 and 1.2 (benchmarks/study/box_large.runs): per epsilon
the mean D_xy and theta/pi over t in [10, 15] and [15, 20] at h = 10R/64 in
the 10R x 20R x 10R box (bl_e*_base, large_eps.runs' le_e*_64 sampled every
0.1) and with one size changed at a time; then, per window, each size's
correction to the unbounded problem with the decay laws measured at smaller
eps (box_fit.py: D - D_inf ~ s^-3 for the walls' half-gap and the vorticity
period; the x period through 10R, 20R, 40R, whose 40R value the walls
leave as the limit, x_period_fit.x_limit) and their sum. The factor is
the two windows' mean: the shape still swings slowly (by about +-0.5%), and a box that
shifts the swing's phase moves one window's mean against the other's, so
half their difference is part of the bar. The three-grid limits of
doc/validation.md (h -> 0 in the 10R x 20R x 10R box) are multiplied by it.
Usage: box_large_fit.py STORE
"""
import os
import sys

from capsule_csv import window_mean
from x_period_fit import x_limit

WINDOWS = ((10., 15.), (15., 20.))
# h -> 0 in the 10R x 20R x 10R box (doc/validation.md, "To steady state on
# three grids": the [15, 20] means at 10R/64, 96, 128, order 1 and observed).
LIMITS = {"0.9": (0.585, 0.589), "1.2": (0.625, 0.631)}
BOXES = {"x20": ("20, 20, 10", "x period 20R"),
         "x40": ("40, 20, 10", "x period 40R"),
         "y30": ("10, 30, 10", "walls +-15R"),
         "z20": ("10, 20, 20", "z period 20R")}


def window_means(path, window):
    """Mean D_xy and theta/pi over @p window, or None if the run is missing
    or shorter."""
    if not os.path.exists(path):
        return None
    d = window_mean(path, window)
    return None if d is None else (d, window_mean(path, window, "theta/pi"))


def cubic_tail(near, far, s_near, s_far):
    """D at s -> inf of D = D_inf + c s^-3 through two sizes."""
    r = (s_far / s_near)**3
    return far + (far - near) / (r - 1.)


def correction(base, runs):
    """The relative corrections of x, walls and z to the unbounded problem
    and the relative bars of the x period's limit and of the walls' and z
    period's tails, from one window's means."""
    x_inf, x_bar = x_limit([base, runs["x20"], runs["x40"]])
    y_inf = cubic_tail(base, runs["y30"], 10., 15.)
    z_inf = cubic_tail(base, runs["z20"], 10., 20.)
    # The walls' and z period's tails beyond the larger box each taken as
    # large as itself (the s^-3 law was fitted at eps 0.15 and 0.6 only).
    yz_bar = abs(y_inf - runs["y30"]) + abs(z_inf - runs["z20"])
    return ([v / base - 1. for v in (x_inf, y_inf, z_inf)],
            (x_bar / base, yz_bar / base))


def main(store):
    print("| eps | box (x, y, z) | changed | D_xy [10, 15] | [15, 20] | "
          "theta/pi [15, 20] | against 10, 20, 10 ([10, 15]; [15, 20]) |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for eps in LIMITS:
        path = lambda k: os.path.join(store, f"bl_e{eps}_{k}.csv")
        base = [window_means(path("base"), w) for w in WINDOWS]
        if None in base:
            continue
        runs = {k: [window_means(path(k), w) for w in WINDOWS] for k in BOXES}
        print(f"| {eps} | 10, 20, 10 | - | {base[0][0]:.5f} | {base[1][0]:.5f} "
              f"| {base[1][1]:.4f} | - |")
        for k, (box, what) in BOXES.items():
            if None in runs[k]:
                continue
            change = "; ".join(f"{100 * (r[0] / b[0] - 1):+.2f}%"
                               for r, b in zip(runs[k], base))
            print(f"| {eps} | {box} | {what} | {runs[k][0][0]:.5f} | "
                  f"{runs[k][1][0]:.5f} | {runs[k][1][1]:.4f} | {change} |")
        if any(None in v for v in runs.values()):
            print(f"eps {eps}: series incomplete")
            continue
        per_window = [correction(base[i][0], {k: v[i][0] for k, v in runs.items()})
                      for i in range(len(WINDOWS))]
        parts = [0.5 * (a + b) for a, b in zip(per_window[0][0], per_window[1][0])]
        totals = [sum(c[0]) for c in per_window]
        factor = 1. + sum(parts)
        bar = max(sum(c[1]) for c in per_window) + 0.5 * abs(totals[0] -
                                                             totals[1])
        lo, hi = (factor * v for v in LIMITS[eps])
        print(f"eps {eps}: x period {100 * parts[0]:+.2f}%, walls "
              f"{100 * parts[1]:+.2f}%, z period {100 * parts[2]:+.2f}% (the "
              f"two windows' mean; their totals {100 * totals[0]:+.2f}% and "
              f"{100 * totals[1]:+.2f}%); the 10R x 20R x 10R box to unbounded "
              f"x {factor:.4f} +- {100 * bar:.2f}%; h -> 0 {LIMITS[eps][0]:.3f}-"
              f"{LIMITS[eps][1]:.3f} -> unbounded {lo:.4f}-{hi:.4f}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(*sys.argv[1:])
