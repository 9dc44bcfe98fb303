#!/usr/bin/env python3
"""NH at small eps, h -> 0 through a small bending modulus (issue 30).

Without bending the finest grids of nh_sweep.runs leave their plateau (at
eps 0.0375 the 128-cell run after gamma_dot t = 2.5, at 0.075 after t ~ 4:
the compressive instability, which finer grids resolve first), so three
grids cannot be compared at steady state. With E_b = 0.002 all stay
steady. Per eps this script measures E_b's own effect where E_b = 0 is
steady (64 and 96 cells, the same window; E_b = 0.001 too where it was
run), extrapolates the E_b = 0.002 series in h (the finest three grids:
order 1 and their observed order, the interval's middle and half its
width), and divides the bending out: D(h -> 0, E_b = 0) = D(h -> 0,
E_b = 0.002) times the ratio D(E_b = 0) / D(E_b = 0.002) at 64 and 96
cells extrapolated linearly in h, its change from 96 cells as its error
bar. Then the x period, measured with the same bending at 10R/64 (the
runs ns_e*_64_eb0.002, _x20, _x40 of X_STORE: D at L -> inf over D at
10R, L -> inf the 40R run, where the walls screen what lies beyond, with
x_period_fit.x_limit's bar; carried to h -> 0 with the 20R period at
10R/96, x_period_fit.scaled_to_grid), and the walls and z period
(+-0.1%) as nh_sweep_fit.py does.
Windows: gamma_dot t in [2, 3] and [3, 4], before the zero-bending runs
leave their plateau; each eps is fitted over one of them (FIT_WINDOW).
Usage: bending_limit_fit.py STORE [--eps 0.0375 0.075] [--cells 64 96 128]
                            [--x-period X_STORE]
(--cells: the grids of the E_b = 0.002 series, default all four; the
x-period runs are read from STORE unless X_STORE is given.)
"""
import argparse
import os

from capsule_csv import summary_value, window_mean
from stokes_fit import extrapolate, observed_order, two_grid
from x_period_fit import scaled_to_grid, x_limit

WINDOWS = ((2., 3.), (3., 4.))
# The window each eps is fitted over: eps 0.0375 is steady from t = 2 (its
# 160-cell run ends at 3); at 0.075 D still rises by 0.1% from [2, 3] to
# [3, 4], before its zero-bending 128-cell run leaves the plateau (t ~ 4).
FIT_WINDOW = {"0.0375": 0, "0.075": 1}
YZ = 1e-3
CELLS = (64, 96, 128, 160)


def window(store, name, span, column="D_xy"):
    """Mean of @p column over @p span in run @p name (NaN if it ends before)."""
    v = window_mean(os.path.join(store, name + ".csv"), span, column)
    return float("nan") if v is None else v


def x_period(store, eps, k):
    """The x period's factor D(L -> inf) / D(10R) with E_b = 0.002 over
    window @p k and its bar, or None if a run is missing; prints the series.
    Measured at 10R/64 through 10R, 20R and 40R (x_period_fit.x_limit);
    where the 20R period also ran at 10R/96, carried to
    h -> 0 by x_period_fit.scaled_to_grid, as E_b's ratio is."""
    names = [f"ns_e{eps}_64_eb0.002{s}" for s in ("", "_x20", "_x40")]
    if not all(os.path.exists(os.path.join(store, n + ".csv")) for n in names):
        return None
    d = [window(store, n, WINDOWS[k]) for n in names]
    limit, bar = x_limit(d)
    factor, bar = limit / d[0], bar / limit
    print("x period with E_b 0.002 (64 cells): 10R / 20R / 40R "
          + " / ".join(f"{x:.5f}" for x in d) +
          f", L -> inf {limit:.5f} ({100 * (factor - 1):+.2f}% +- "
          f"{100 * bar:.2f}%)")
    check = [window(store, f"ns_e{eps}_96_eb0.002{s}", WINDOWS[k])
             for s in ("", "_x20")]
    if all(x == x for x in check):  # not NaN: both runs reach the window
        step64, step96 = d[1] / d[0] - 1, check[1] / check[0] - 1
        factor, bar, at96 = scaled_to_grid(factor, bar, step64, step96)
        print(f"  10R -> 20R {100 * step64:+.2f}% at 64 cells, "
              f"{100 * step96:+.2f}% at 96: the correction {100 * (at96 - 1):+.2f}% "
              f"at 96, {100 * (factor - 1):+.2f}% at h -> 0")
    return factor, bar


def fit(store, eps, cells_used, x_store):
    """Prints the table and the limits of one eps; returns the limit in this
    box and unbounded, each with its bar (bare, bare_bar, unbounded, bar),
    the unbounded pair None if the x-period runs are missing."""
    names = []
    for n in CELLS:
        for suffix, eb in (("", 0.), ("_dt2.5", 0.), ("_eb0.001", 1e-3),
                           ("_eb0.002_dt1.25", 2e-3), ("_eb0.002", 2e-3),
                           ("_eb0.002_n10242", 2e-3)):
            name = f"ns_e{eps}_{n}{suffix}"
            if os.path.exists(os.path.join(store, name + ".csv")):
                names.append((name, n, eb))
    print(f"## eps {eps}\n")
    print("| run | cells | E_b | gamma_dot dt | D_xy [2, 3] | D_xy [3, 4] "
          "| theta/pi [2, 3] | theta/pi [3, 4] |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    d = {}
    for name, n, eb in names:
        dw = [window(store, name, w) for w in WINDOWS]
        tw = [window(store, name, w, "theta/pi") for w in WINDOWS]
        d[name] = dw
        dt = summary_value(os.path.join(store, name + ".summary"),
                           "override Fluid/Time step =")
        print(f"| {name} | {n} | {eb:g} | {dt:g} | "
              f"{dw[0]:.5f} | {dw[1]:.5f} | {tw[0]:.4f} | {tw[1]:.4f} |")

    k = FIT_WINDOW[eps]
    span = f"[{WINDOWS[k][0]:g}, {WINDOWS[k][1]:g}]"
    print(f"\nE_b's effect, D(E_b) / D(0) - 1 over {span}:")
    ratio = {}
    for n in (64, 96):
        zero = d[f"ns_e{eps}_{n}"][k]
        two = d[f"ns_e{eps}_{n}_eb0.002"][k]
        ratio[n] = zero / two
        line = f"  {n} cells: E_b 0.002 {100 * (two / zero - 1):+.3f}%"
        one = d.get(f"ns_e{eps}_{n}_eb0.001")
        if one:
            # D = D0 + a E + b E^2 through the three moduli.
            b = (two - 2 * one[k] + zero) / (2 * 1e-3**2)
            line += (f", E_b 0.001 {100 * (one[k] / zero - 1):+.3f}% "
                     f"(quadratic part {100 * b * 4e-6 / zero:+.3f}% of "
                     "0.002's)")
        print(line)
    print(f"  D(0) / D(0.002): {ratio[64]:.5f} (64), {ratio[96]:.5f} (96)")

    cells = [n for n in cells_used if f"ns_e{eps}_{n}_eb0.002" in d]
    series = [d[f"ns_e{eps}_{n}_eb0.002"][k] for n in cells]
    h = [10. / n for n in cells]
    summaries = [os.path.join(store, f"ns_e{eps}_{n}_eb0.002.summary")
                 for n in cells]
    minutes = sum(summary_value(f, "steps") * summary_value(f, "time per step")
                  for f in summaries) / 60.
    print(f"\nE_b 0.002 over {span}: " + ", ".join(
        f"{x:.5f} ({n})" for x, n in zip(series, cells)) +
        f"; compute {minutes:.1f} min (steps x time per step, one rank each)")
    d3, h3 = series[-3:], h[-3:]
    p = observed_order(d3, h3)
    ends = [extrapolate(d3, h3, 1.)]
    if p is not None and p >= 0.5:
        ends.append(extrapolate(d3, h3, p))
    if len(series) == 4:
        p0 = observed_order(series[:3], h[:3])
        print(f"  observed order {p0:.2f} on {cells[0]}-{cells[2]}")
    for n in cells:
        fine = d.get(f"ns_e{eps}_{n}_eb0.002_n10242")
        if fine:
            print(f"  the membrane at {n} cells: 10242 nodes "
                  f"{fine[k]:.5f}, {100 * (fine[k] / d[f'ns_e{eps}_{n}_eb0.002'][k] - 1):+.3f}% "
                  "against 2562 (not in the limit below)")
    lo, hi = min(ends), max(ends)
    mid = 0.5 * (lo + hi)
    print(f"  finest three ({cells[-3]}-{cells[-1]}): observed order "
          f"{p:.2f}; h -> 0 {lo:.5f} (order 1) to {hi:.5f}")
    r = two_grid(ratio[64], ratio[96], 1.)
    r_bar = abs(r - ratio[96])
    bare = mid * r
    grid_bar = 0.5 * (hi - lo) * r
    bend_bar = mid * r_bar
    print(f"E_b -> 0 (x {r:.5f} +- {r_bar:.5f}): h -> 0 {bare:.5f} "
          f"+- {grid_bar + bend_bar:.5f} (grid {grid_bar:.5f}, "
          f"bending ratio {bend_bar:.5f})")
    measured = x_period(x_store, eps, k)
    if measured is None:
        print(f"unbounded: the x-period runs ns_e{eps}_64_eb0.002_x20/_x40 "
              f"are not in {x_store}\n")
        return {"bare": bare, "bare_bar": grid_bar + bend_bar,
                "unbounded": None, "bar": None}
    x, x_bar = measured
    unbounded = bare * x
    bar = (grid_bar + bend_bar) * x + (x_bar + YZ) * unbounded
    small = 25 * float(eps) / 12
    print(f"unbounded (x period x{x:.4f} +- {x_bar:.4f}, walls and z +-{YZ:g}): "
          f"{unbounded:.5f} +- {bar:.5f} ({100 * bar / unbounded:.2f}%), "
          f"D / (25 eps / 12) = {unbounded / small:.4f}\n")
    return {"bare": bare, "bare_bar": grid_bar + bend_bar,
            "unbounded": unbounded, "bar": bar}


def main(args):
    for eps in args.eps:
        if os.path.exists(os.path.join(args.store,
                                       f"ns_e{eps}_64_eb0.002.csv")):
            fit(args.store, eps, args.cells, args.x_period or args.store)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("store")
    parser.add_argument("--eps", nargs="+", default=["0.0375", "0.075"])
    parser.add_argument("--cells", nargs="+", type=int, default=list(CELLS))
    parser.add_argument("--x-period", metavar="X_STORE")
    main(parser.parse_args())
