#!/usr/bin/env python3
"""Figure of the images' field (issue 30): left, one capsule's disturbance
strain rate along the flow, |e_xy(d)| from image_field.py's axis profile of
an 80R box between walls at +-H, with the channel's first even
Papkovich-Fadle mode (only its complex amplitude fitted, from 1.6H on);
right, the x period's second doubling of D_xy over its first in time,
against the ratio of the images' strain S_e(20R)/S_e(10R) from the fields
of a box of x period 40R or more.
Usage: plot_image_field.py OUT.png --profile LABEL AXIS.csv H [--profile ...]
           --ratio LABEL AXIS_40R.csv RUN_10R.csv RUN_20R.csv RUN_40R.csv
           [--ratio ...]
"""
import argparse

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from capsule_csv import read_columns  # noqa: E402
from image_field import fit_fadle  # noqa: E402
from image_response import COMPONENTS, sums_at  # noqa: E402


def last_profile(path):
    t, d, e = (np.asarray(c) for c in read_columns(path, "t", "d", "e_xy"))
    use = t == t.max()
    return t.max(), d[use], e[use]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out")
    parser.add_argument("--profile", nargs=3, action="append", default=[])
    parser.add_argument("--ratio", nargs=5, action="append", default=[])
    args = parser.parse_args()
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for label, path, half_width in args.profile:
        t, d, e = last_profile(path)
        period, start = 2 * d.max(), 1.6 * float(half_width)
        line, = left.semilogy(d, abs(e), label=f"{label}, γ̇t {t:g}")
        fit = fit_fadle(d, e, period, float(half_width), start)[1]
        x = np.linspace(start, period / 2, 200)
        left.semilogy(x, abs(fit(x)), "--", color=line.get_color(), lw=1)
    left.plot([], [], "k--", lw=1, label="Papkovich–Fadle mode, k = (4.212 + 2.251i)/2H")
    for L in (10, 20, 40):
        left.axvline(L, color="0.8", lw=0.8, zorder=0)
    left.set_xlabel("distance along the flow d / R")
    left.set_ylabel("|e_xy| of one capsule on its axis / γ̇")
    left.set_ylim(1e-7, 1)
    left.set_title("one capsule's strain along the flow")
    left.legend(fontsize=8)
    for label, axis, *runs in args.ratio:
        profile = [np.asarray(c) for c in read_columns(axis, "t", "d", *COMPONENTS)]
        period = 2 * profile[1].max()
        times = sorted(set(profile[0]))
        strain = [sums_at(profile, s, 20., period)[0] /
                  sums_at(profile, s, 10., period)[0] for s in times]
        series = [read_columns(p, "t", "D_xy") for p in runs]
        end = min(s[0][-1] for s in series)
        tt = np.asarray([x for x in series[0][0] if x <= end])
        v = [np.interp(tt, s[0], s[1]) for s in series]
        with np.errstate(invalid="ignore", divide="ignore"):
            ratio = (v[2] - v[1]) / (v[1] - v[0])
        use = tt >= 0.3
        line, = right.plot(tt[use], ratio[use], label=f"{label}: D_xy's doublings")
        right.plot(times, strain, "o", color=line.get_color(),
                   label=f"{label}: images' strain S_e(20R)/S_e(10R)")
    right.set_xlabel("γ̇t")
    right.set_ylabel("(20R → 40R) / (10R → 20R)")
    right.set_ylim(0, 1)
    right.set_title("second doubling over the first")
    right.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)


if __name__ == "__main__":
    main()
