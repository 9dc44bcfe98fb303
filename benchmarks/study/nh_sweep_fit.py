#!/usr/bin/env python3
"""The whole NH sweep of benchmarks/study/nh_sweep.runs, extrapolated (issue
30's goal: the sweep in under an hour on two cores, an error bar <= 1%).

Per epsilon: steady D_xy and theta/pi at h = 10R/64 and 10R/96 in the
10R x 20R x 10R box, and D_xy at h -> 0 through both with an order p
between 1 and 1.5 (the orders the three-grid studies observed at eps
0.15-0.6 and the five-grid one at 0.0375 lie there: 1.11-1.5), the middle
of that interval with its half-width as the grid's error bar, but not
below FLOOR: where the grid errors of opposite sign cancel (eps 0.3) two
grids see no slope, and the three-grid fits there (order 1, and
D0 + a h + b h^2) lie up to 0.23% below the two-grid midpoint. Then the
x period's correction to the unbounded problem where it was measured
(x_period_fit.py: D at L -> inf over D at L = 10R, h = 10R/64, L -> inf
the largest period run, 40R or 80R, where the walls screen what lies
beyond; x_period_fit.x_limit gives its bar), carried to h -> 0
where the 20R period also ran at 10R/96 (x_period_fit.scaled_to_grid),
and the walls and
z period, within YZ of the box study's unbounded estimate (doc/validation.md),
all added.
The three-grid extrapolation of stokes_fit.py (64, 96, 128) is printed
beside it where a 128-cell run exists: the store's own ns_e*_128 (the two
smallest eps) or, with --check GRID_STORE, stokes_grid.runs' sg_e*_128.
At eps 0.0375 the 128-cell run's membrane buckles after gamma_dot t = 2.5,
so there the three grids are compared over the plateau [1.5, 2.5]. The
wall time is the sum over the runs of steps times time per step.
Usage: nh_sweep_fit.py STORE [--x-period X_STORE GRID_STORE]
                       [--check GRID_STORE]
"""
import argparse
import os

from capsule_csv import summary_value, window_mean
from stokes_fit import extrapolate, observed_order, two_grid
from x_period_fit import scaled_to_grid, tail

EPSILONS = ("0.0375", "0.075", "0.15", "0.3", "0.6")
ORDERS = (1., 1.5)
FLOOR = 3e-3
YZ = 1e-3
# Where the 128-cell run's membrane buckles after the plateau (its 2562
# nodes then coarser than the grid; theta falls, D rises): the three grids
# are compared over the plateau before it.
PLATEAU = {"0.0375": (1.5, 2.5)}


def linear_quadratic(d, h):
    """D0 of D = D0 + a h + b h^2 through three grids: errors of two orders
    and either sign, as where they cancel (eps 0.3)."""
    (d0, d1, d2), (h0, h1, h2) = d, h
    b = ((d0 - d1) / (h0 - h1) - (d1 - d2) / (h1 - h2)) / (h0 - h2)
    a = (d1 - d2) / (h1 - h2) - b * (h1 + h2)
    return d2 - a * h2 - b * h2 * h2


def two_grid_interval(d64, d96):
    """The h -> 0 values through 10R/64 and 10R/96 at the ORDERS' ends, their
    middle and half-width, the half-width at least FLOOR of the middle."""
    ends = [two_grid(d64, d96, p) for p in ORDERS]
    mid = 0.5 * (ends[0] + ends[1])
    return ends, mid, max(0.5 * abs(ends[0] - ends[1]), FLOOR * mid)


def estimate(store, eps, x_period=None):
    """The two-grid estimate of one eps, or None if a run is missing: a dict
    with the 64/96-cell D_xy and theta/pi (d, th), the h -> 0 interval
    (ends), its middle and half-width (mid, half), the runs' one-rank
    compute in seconds, and, where x_period = (X_STORE, GRID_STORE) has the
    runs, the x-period factor and its bar (factor, x_bar), the relative
    change its carrying to h -> 0 made (x_carry, where it was carried) and
    the unbounded value with its whole bar (unbounded, bar)."""
    files = [os.path.join(store, f"ns_e{eps}_{n}.summary") for n in (64, 96)]
    if not all(os.path.exists(f) for f in files):
        return None
    d = [summary_value(f, "steady D_xy") for f in files]
    e = {"files": files, "d": d,
         "th": [summary_value(f, "steady theta/pi") for f in files],
         "seconds": sum(summary_value(f, "steps") *
                        summary_value(f, "time per step") for f in files)}
    e["ends"], e["mid"], e["half"] = two_grid_interval(d[0], d[1])
    measured = tail(*x_period, eps) if x_period else None
    if measured:
        dx, _, limit, x_bar = measured
        e["factor"] = limit / dx[0]
        e["x_bar"] = x_bar / limit
        # The 20R period at 10R/96 (stokes_grid.runs' sg_e*_96_x20, the
        # sweep's own 96-cell run but for x), where it ran: the correction
        # carried to h -> 0.
        check = [files[1],
                 os.path.join(x_period[1], f"sg_e{eps}_96_x20.summary")]
        if all(os.path.exists(f) for f in check):
            d96 = [summary_value(f, "steady D_xy") for f in check]
            at64 = e["factor"]
            e["factor"], e["x_bar"], _ = scaled_to_grid(
                e["factor"], e["x_bar"], dx[1] / dx[0] - 1, d96[1] / d96[0] - 1)
            e["x_carry"] = abs(e["factor"] - at64) / abs(at64 - 1)
        e["unbounded"] = e["mid"] * e["factor"]
        e["bar"] = e["half"] * e["factor"] + (e["x_bar"] + YZ) * e["unbounded"]
    return e


def main(args):
    print("| eps | D_xy 64 / 96 | theta/pi 64 / 96 | h -> 0 (p 1 to 1.5) "
          "| grid bar | x period correction | unbounded estimate | bar (grid, "
          "x, y and z) "
          "| three grids (64, 96, 128) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    seconds = 0.
    for eps in EPSILONS:
        e = estimate(args.store, eps, args.x_period)
        if e is None:
            continue
        d, th, ends, mid, half = e["d"], e["th"], e["ends"], e["mid"], e["half"]
        files = e["files"]
        seconds += e["seconds"]
        row = (f"| {eps} | {d[0]:.5f} / {d[1]:.5f} | {th[0]:.4f} / "
               f"{th[1]:.4f} | {min(ends):.4f}-{max(ends):.4f} | "
               f"+-{100 * half / mid:.2f}% |")
        if "unbounded" in e:
            row += (f" {100 * (e['factor'] - 1):+.2f}% +- "
                    f"{100 * e['x_bar']:.2f}% | "
                    f"{e['unbounded']:.4f} | +-{e['bar']:.4f} "
                    f"(+-{100 * e['bar'] / e['unbounded']:.2f}%) |")
        else:
            row += " not measured | - | - |"
        check = " |"
        own = os.path.join(args.store, f"ns_e{eps}_128.summary")
        f128 = own if os.path.exists(own) else (
            os.path.join(args.check, f"sg_e{eps}_128.summary")
            if args.check else None)
        if f128 and os.path.exists(f128):
            d3 = d + [summary_value(f128, "steady D_xy")]
            if eps in PLATEAU:
                d3 = [window_mean(f[:-len(".summary")] + ".csv", PLATEAU[eps])
                      for f in files + [f128]]
            h = [10. / n for n in (64, 96, 128)]
            p = observed_order(d3, h)
            values = [extrapolate(d3, h, 1.), linear_quadratic(d3, h)]
            if p is not None and p >= 0.5:
                values.append(extrapolate(d3, h, p))
            check = (f" {min(values):.4f}-{max(values):.4f}" +
                     (f" (observed order {p:.2f})" if p and p >= 0.5 else
                      " (no order; order 1)") +
                     (f" over [{PLATEAU[eps][0]:g}, {PLATEAU[eps][1]:g}]: "
                      + " / ".join(f"{x:.5f}" for x in d3)
                      if eps in PLATEAU else "") + " |")
        print(row + check)
    print(f"\ncompute: {seconds / 60:.1f} min summed over the runs "
          "(steps x time per step, each on one rank)")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("store")
    parser.add_argument("--x-period", nargs=2, metavar=("X_STORE", "GRID_STORE"))
    parser.add_argument("--check", metavar="GRID_STORE")
    main(parser.parse_args())
