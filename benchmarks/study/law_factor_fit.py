#!/usr/bin/env python3
"""The law's factor in the sweep's own set-up (issue 30): NH with our force
(Membrane/Force area = reference) against the current-area convention of
the boundary-integral and front-tracking references (= current), the runs
*_current of benchmarks/study/nh_sweep.runs beside the runs they pair with
(Stokes path, the 10R x 20R x 10R box, h = 10R/64 and 10R/96). At eps 0.0375
and 0.075 both carry E_b = 0.002 (their zero-bending finest grids buckle;
bending_limit_fit.py) and are compared over bending_limit_fit's window, at
the larger eps over the summaries' steady window [4.8, 6].
Per eps: the factor D(reference) / D(current) and the change of theta/pi
on both grids, and the factor at h -> 0 extrapolated linearly in h with its
change from 10R/96 as the bar (as bending_limit_fit.py treats E_b's ratio);
with GRID_STORE, a third grid where it ran (factors()).
Usage: law_factor_fit.py STORE [GRID_STORE]
"""
import os
import sys

from bending_limit_fit import FIT_WINDOW, WINDOWS, window
from capsule_csv import summary_value
from stokes_fit import extrapolate, two_grid

EPSILONS = ("0.0375", "0.075", "0.15", "0.3", "0.6")


def steady(store, name, column):
    """@p column of run @p name over its eps's window: bending_limit_fit's
    for the bending runs, else the summary's steady value; None if the run
    is missing or does not reach the window."""
    if not os.path.exists(os.path.join(store, name + ".summary")):
        return None
    eps = name.split("_")[1][1:]
    if eps in FIT_WINDOW:
        value = window(store, name, WINDOWS[FIT_WINDOW[eps]], column)
        return None if value != value else value
    return summary_value(os.path.join(store, name + ".summary"),
                         f"steady {column}")


def factors(store, grid=None):
    """Per eps with both pairs: (D and theta/pi of ours and current per grid,
    the factor per grid, its h -> 0 limit and bar). Where a 10R/128 pair
    exists (ns_e*_128_current beside GRID_STORE's sg_e*_128, the same
    settings; at the bending eps ns_e*_128_eb0.002 and its _current, both
    in STORE, read when GRID_STORE is given): where the three factors change monotonically, the limit is
    linear through 96 and 128 and the bar the larger of its change from
    10R/128 and from the 64/96 limit; where they do not, the middle of the
    three with their range as the bar."""
    found = {}
    for eps in EPSILONS:
        base = f"ns_e{eps}_{{}}" + ("_eb0.002" if eps in FIT_WINDOW else "")
        d, th = {}, {}
        for n in (64, 96):
            pair = [(store, base.format(n)), (store, base.format(n) + "_current")]
            d[n] = [steady(*run, "D_xy") for run in pair]
            th[n] = [steady(*run, "theta/pi") for run in pair]
        if any(v is None for n in d for v in d[n] + th[n]):
            continue
        if eps in FIT_WINDOW:
            fine = [(store, base.format(128)),
                    (store, base.format(128) + "_current")]
        else:
            fine = [(grid, f"sg_e{eps}_128"),
                    (store, f"ns_e{eps}_128_current")]
        if grid and all(steady(*run, "D_xy") is not None for run in fine):
            d[128] = [steady(*run, "D_xy") for run in fine]
            th[128] = [steady(*run, "theta/pi") for run in fine]
        factor = {n: d[n][0] / d[n][1] for n in d}
        limit = two_grid(factor[64], factor[96], 1.)
        bar = abs(limit - factor[96])
        if 128 in factor:
            f = [factor[n] for n in (64, 96, 128)]
            if (f[1] - f[0]) * (f[2] - f[1]) > 0:
                coarse = limit
                limit = extrapolate(f, [10. / n for n in (64, 96, 128)], 1.)
                bar = max(abs(limit - f[2]), abs(limit - coarse))
            else:
                # The grids see no trend (the changes alternate): the
                # middle of the three, their whole range as the bar.
                limit, bar = 0.5 * (max(f) + min(f)), max(f) - min(f)
        found[eps] = (d, th, factor, limit, bar)
    return found


def main(store, grid=None):
    print("| eps | window | D_xy ours / current, 64 cells | 96 cells "
          "| 128 cells | factor 64 / 96 / 128 | factor at h -> 0 | theta/pi "
          "ours - current, 64 / 96 / 128 |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for eps, (d, th, factor, limit, bar) in factors(store, grid).items():
        span = (f"[{WINDOWS[FIT_WINDOW[eps]][0]:g}, "
                f"{WINDOWS[FIT_WINDOW[eps]][1]:g}], E_b 0.002"
                if eps in FIT_WINDOW else "[4.8, 6]")
        fine = f"{d[128][0]:.5f} / {d[128][1]:.5f}" if 128 in d else "-"
        print(f"| {eps} | {span} | {d[64][0]:.5f} / {d[64][1]:.5f} | "
              f"{d[96][0]:.5f} / {d[96][1]:.5f} | {fine} | " +
              " / ".join(f"{factor[n]:.4f}" for n in factor) +
              f" | {limit:.4f} +- {bar:.4f} | " +
              " / ".join(f"{th[n][0] - th[n][1]:+.4f}" for n in th) + " |")


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    main(*sys.argv[1:])
