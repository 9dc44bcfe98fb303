#!/usr/bin/env python3
"""The Stokes grid series of benchmarks/study/stokes_grid.runs: per
epsilon the steady D_xy and theta/pi at h = 10R/64, 10R/96, 10R/128 in the
10R x 20R x 10R box, the observed order, and the extrapolation to h -> 0
(Richardson with the observed order, and with order 1; the error bar of
the finest grid is the larger distance), then the box's effects at 96 and
64 cells (the paper's box; the x period doubled to 20R). A 96-cell run missing from STORE is taken from SWEEP_STORE
(stokes_sweep.runs, the same settings sampled every 20 steps). --prefix
names another series of the same form (runs PREFIX_eEPS_CELLS, e.g. skg1 and
skg10 of skalak_grid.runs).
Usage: stokes_fit.py STORE [SWEEP_STORE] [--prefix sg]
"""
import argparse
import os

from capsule_csv import summary_value

CELLS = (64, 96, 128)



def observed_order(d, h):
    """p with (d0 - d1)/(d1 - d2) = (h0^p - h1^p)/(h1^p - h2^p)."""
    ratio = (d[0] - d[1]) / (d[1] - d[2])
    lo, hi = 0.05, 6.
    f = lambda p: (h[0]**p - h[1]**p) / (h[1]**p - h[2]**p) - ratio
    if f(lo) * f(hi) > 0:
        return None
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(lo) * f(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def two_grid(d64, d96, p):
    """D at h -> 0 through h = 10R/64 and 10R/96 with order p (p = 1: the
    linear extrapolation the fits use for ratios measured on both grids)."""
    return d96 + (d96 - d64) / ((96. / 64.)**p - 1.)


def extrapolate(d, h, p):
    return d[2] + (d[2] - d[1]) / ((h[1] / h[2])**p - 1.)


def main(store, sweep=None, prefix="sg"):
    h = [10. / n for n in CELLS]
    for eps in ("0.0375", "0.075", "0.15", "0.3", "0.6"):
        files = [os.path.join(store, f"{prefix}_e{eps}_{n}.summary")
                 for n in CELLS]
        if sweep and not os.path.exists(files[1]):
            files[1] = os.path.join(sweep, f"sw_e{eps}_96.summary")
        if not all(os.path.exists(f) for f in files):
            continue
        d = [summary_value(f, "steady D_xy") for f in files]
        th = [summary_value(f, "steady theta/pi") for f in files]
        p = observed_order(d, h)
        d1 = extrapolate(d, h, 1.)
        # Below 0.5 the differences are too small for an order (the grid
        # errors of opposite sign at small and large eps nearly cancel).
        if p is not None and p < 0.5:
            print(f"eps {eps}: observed order {p:.2f} not used")
            p = None
        dp = extrapolate(d, h, p) if p else d1
        bar = max(abs(d1 - d[2]), abs(dp - d[2]))
        print(f"eps {eps}: D_xy " + ", ".join(f"{x:.5f}" for x in d) +
              "; theta/pi " + ", ".join(f"{x:.4f}" for x in th))
        print(f"   observed order {p:.2f}" if p else "   no order",
              f"; h -> 0: {dp:.4f} (order {p:.2f})" if p else "",
              f", {d1:.4f} (order 1); finest grid {100 * (d[2] / dp - 1):+.2f}%"
              f", error bar of the finest +-{100 * bar / d[2]:.1f}%")
        for tag, what in (("_96_paperbox", "paper box 10 x 10 x 5 at 96"),
                          ("_64_x20", "x period 20R at 64"),
                          ("_96_x20", "x period 20R at 96")):
            f = os.path.join(store, f"{prefix}_e{eps}{tag}.summary")
            if os.path.exists(f):
                ref = d[1] if "96" in tag else d[0]
                v = summary_value(f, "steady D_xy")
                print(f"   {what}: {v:.5f} ({100 * (v / ref - 1):+.2f}% "
                      "against 10 x 20 x 10)")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("store")
    parser.add_argument("sweep", nargs="?")
    parser.add_argument("--prefix", default="sg")
    args = parser.parse_args()
    main(args.store, args.sweep, args.prefix)
