#!/usr/bin/env python3
"""The x period's tail (benchmarks/study/x_period.runs): per epsilon the
steady D_xy and theta/pi with the x period L = 10R, 20R and 40R (walls at
+-10R, z period 10R, h = 10R/64), the observed decay D(L) = D_inf + c L^-p
through the three values, and D_inf against the 10R and 20R boxes. The 10R
and 20R runs of eps 0.15, 0.3 and 0.6 are stokes_grid.runs' sg_e*_64 and
sg_e*_64_x20 (the same settings), read from GRID_STORE.
Usage: x_period_fit.py STORE GRID_STORE
"""
import math
import os
import sys

from capsule_csv import summary_value
from stokes_fit import two_grid


def runs(store, grid, eps):
    """The summaries of L = 10, 20, 40 for @p eps, or None if one is missing."""
    own = [os.path.join(store, f"xp_e{eps}_x{L}.summary") for L in (10, 20, 40)]
    from_grid = [os.path.join(grid, f"sg_e{eps}_64.summary"),
                 os.path.join(grid, f"sg_e{eps}_64_x20.summary")]
    files = [own[i] if os.path.exists(own[i]) else from_grid[i]
             for i in range(2)] + [own[2]]
    return files if all(os.path.exists(f) for f in files) else None


def power_tail(d):
    """The observed p and D at L -> inf of D = D_inf + c L^-p through
    values at L, 2L, 4L; None and the last value if no decaying power law
    passes through them."""
    first, second = d[1] - d[0], d[2] - d[1]
    if first * second > 0 and abs(second) < abs(first):
        p = math.log2(first / second)
        return p, d[2] + second / (2 ** p - 1)
    return None, d[2]


def scaled_to_grid(factor, bar, step64, step96):
    """The x period's factor D(L -> inf) / D(10R), measured at h = 10R/64, at
    h -> 0 where the 20R period also ran at 10R/96: the whole correction
    scaled by the 10R -> 20R step's change from 64 to 96 cells (@p step64,
    @p step96: D(20R) / D(10R) - 1) and extrapolated linearly in h; its
    change from 96 cells added to @p bar. Returns (factor, bar, the factor
    at 96 cells)."""
    at96 = 1 + (factor - 1) * step96 / step64
    at0 = two_grid(factor, at96, 1.)
    return at0, bar + abs(at0 - at96), at96


def tail(store, grid, eps):
    """D_xy and theta/pi at L = 10R, 20R, 40R, the observed p and D at
    L -> inf (power_tail), or None if a run is missing."""
    files = runs(store, grid, eps)
    if files is None:
        return None
    d = [summary_value(f, "steady D_xy") for f in files]
    th = [summary_value(f, "steady theta/pi") for f in files]
    return (d, th) + power_tail(d)


def main(store, grid):
    print("| eps | D_xy, x period 10R / 20R / 40R | theta/pi 10R / 40R | 10R -> 20R "
          "| 20R -> 40R | observed p | D at L -> inf | 10R box / 20R box "
          "against it |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for eps in ("0.0375", "0.075", "0.15", "0.3", "0.6"):
        measured = tail(store, grid, eps)
        if measured is None:
            continue
        d, th, p, limit = measured
        first, second = d[1] - d[0], d[2] - d[1]
        # Not monotone or not decaying: no power law, the 40R value shown.
        fit = f"{p:.2f} | {limit:.5f}" if p else f"- | (40R) {limit:.5f}"
        print(f"| {eps} | " + " / ".join(f"{x:.5f}" for x in d) +
              f" | {th[0]:.4f} / {th[2]:.4f} | {100 * first / d[0]:+.2f}% "
              f"| {100 * second / d[1]:+.2f}% | {fit} | "
              f"{100 * (d[0] / limit - 1):+.2f}% / "
              f"{100 * (d[1] / limit - 1):+.2f}% |")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
