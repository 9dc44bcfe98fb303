#!/usr/bin/env python3
"""The x period's tail (benchmarks/study/x_period.runs): per epsilon the
steady D_xy and theta/pi with the x period L = 10R, 20R, 40R and, where it
ran, 80R (walls at +-10R, z period 10R, h = 10R/64), the changes from one
period to the next, D at L -> inf (x_limit) and the 10R and 20R boxes
against it. The 10R and 20R runs of eps 0.15, 0.3 and 0.6 are
stokes_grid.runs' sg_e*_64 and sg_e*_64_x20 (the same settings), read from
GRID_STORE.
Usage: x_period_fit.py STORE GRID_STORE
"""
import os
import sys

from capsule_csv import summary_value
from stokes_fit import two_grid


# Beyond 40R the x period no longer acts: between the walls at +-10R the
# row of images is screened beyond about two channel widths. 40R -> 80R
# changes D_xy by -0.001% (NH at eps 0.15, 0.3 and 0.6 over [4.8, 6], NH
# lambda = 5 at eps 0.6 at every time to gamma_dot t 10) where 20R -> 40R changed
# it by +0.10% to +0.48%: at most 0.01 of that step. Where 80R did not run,
# the 40R value is the limit with a tenth of the 20R -> 40R step as its bar,
# or the whole step where the two steps do not fall as a tail does (a slow
# wander of the shape that the box shifts, eps 0.9 and 1.2).
SCREENED = 0.1


def runs(store, grid, eps):
    """The summaries of L = 10, 20, 40 and, where it ran, 80 for @p eps, or
    None if one of the first three is missing."""
    own = [os.path.join(store, f"xp_e{eps}_x{L}.summary")
           for L in (10, 20, 40, 80)]
    from_grid = [os.path.join(grid, f"sg_e{eps}_64.summary"),
                 os.path.join(grid, f"sg_e{eps}_64_x20.summary")]
    files = [own[i] if os.path.exists(own[i]) else from_grid[i]
             for i in range(2)] + own[2:]
    if not all(os.path.exists(f) for f in files[:3]):
        return None
    return files if os.path.exists(files[3]) else files[:3]


def x_limit(d):
    """D at an infinite x period and its bar from D at 10R, 20R, 40R and
    optionally 80R (@p d): the largest period's value, its bar the 40R ->
    80R step where 80R ran, else SCREENED times the 20R -> 40R step, or that
    whole step where it is not smaller than the first and of its sign."""
    if len(d) > 3:
        return d[3], abs(d[3] - d[2])
    first, second = d[1] - d[0], d[2] - d[1]
    tail = first * second > 0 and abs(second) < abs(first)
    return d[2], (SCREENED if tail else 1.) * abs(second)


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
    """D_xy and theta/pi at L = 10R, 20R, 40R (and 80R where it ran), D at
    L -> inf and its bar (x_limit), or None if a run is missing."""
    files = runs(store, grid, eps)
    if files is None:
        return None
    d = [summary_value(f, "steady D_xy") for f in files]
    th = [summary_value(f, "steady theta/pi") for f in files]
    return (d, th) + x_limit(d)


def main(store, grid):
    print("| eps | D_xy, x period 10R / 20R / 40R / 80R | theta/pi 10R / 40R "
          "| 10R -> 20R | 20R -> 40R | 40R -> 80R | D at L -> inf | 10R box / "
          "20R box against it |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for eps in ("0.0375", "0.075", "0.15", "0.3", "0.6"):
        measured = tail(store, grid, eps)
        if measured is None:
            continue
        d, th, limit, bar = measured
        steps = [f"{100 * (b / a - 1):+.3f}%" for a, b in zip(d, d[1:])]
        steps += ["not run"] * (3 - len(steps))
        print(f"| {eps} | " + " / ".join(f"{x:.5f}" for x in d) +
              f" | {th[0]:.4f} / {th[2]:.4f} | " + " | ".join(steps) +
              f" | {limit:.5f} +- {bar:.5f} | "
              f"{100 * (d[0] / limit - 1):+.2f}% / "
              f"{100 * (d[1] / limit - 1):+.2f}% |")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
