#!/usr/bin/env python3
"""Do the images' strain and vorticity account for the x period's doublings?
(issue 30)

Reading: the change of a capsule's COLUMN (D_xy) when the x period doubles
from L to 2L is minus its response to the images that doubling removes,
whose strain rate, extension along the flow and vorticity at the capsule's
centre are S_e(L), S_xx(L) and S_w(L) (image_field.py): change(L) =
-(a S_e + c S_xx + b S_w), the sensitivities a, c, b those of the capsule
at that time. Without --uniform, c is left out (S_xx, like S_w, is large
at 10R and nearly nil from 20R on, so the doublings alone cannot tell them
apart) and a, b are fitted by least squares on the sets named by --fit;
the other sets' doublings are predicted from them. --uniform BASE.csv
PERTURBED.csv DELTA adds a run whose shear rate relative to the membrane
(the capillary number) is 1 + DELTA times the base's: a uniform strain
rate DELTA/2 and vorticity -DELTA/2 at the same time t give D_pert - D_base
+ DELTA t dD_base/dt (the time scale's share), one more equation, and c.

A set is an axis profile (image_field.py's CSV, from a box whose x period is
at least twice the set's largest L) and the capsule.csv of the runs that
differ only in the x period, 10R, 20R, 40R, ... in that order.
Usage: image_response.py COLUMN TIME[,TIME...] --fit LABEL[,LABEL...]
           --set LABEL AXIS.csv RUN_10R.csv RUN_20R.csv [...] [--set ...]
           [--uniform BASE.csv PERTURBED.csv DELTA]
"""
import argparse

import numpy as np

from capsule_csv import read_columns
from image_field import odd_sum

COMPONENTS = ("e_xy", "e_xx", "w_z")


def sums_at(axis, time, L, period):
    """S_e, S_xx, S_w at L of the axis profile's output nearest @p time."""
    t, d, *fields = axis
    use = t == t[np.argmin(abs(t - time))]
    return [odd_sum(d[use], f[use], L, period) for f in fields]


def value_at(run, time):
    return float(np.interp(time, *run))


def slope_at(run, time, half=0.2):
    return (value_at(run, time + half) - value_at(run, time - half)) / (2 * half)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("column")
    parser.add_argument("times")
    parser.add_argument("--fit", required=True)
    parser.add_argument("--set", nargs="+", action="append", required=True)
    parser.add_argument("--uniform", nargs=3)
    args = parser.parse_args()
    sets = []
    for label, axis_path, *runs in args.set:
        axis = [np.asarray(c) for c in
                read_columns(axis_path, "t", "d", *COMPONENTS)]
        series = [read_columns(p, "t", args.column) for p in runs]
        sets.append((label, axis, 2 * axis[1].max(), series))
    fitted = args.fit.split(",")
    # Which sensitivities: a, b (columns 0, 2) or a, c, b.
    use = [0, 1, 2] if args.uniform else [0, 2]
    names = [("a", "c", "b")[k] for k in use]
    for time in (float(s) for s in args.times.split(",")):
        rows = []
        for label, axis, period, series in sets:
            for n in range(len(series) - 1):
                L = 10.0 * 2 ** n
                if 2 * L > period + 1e-9:
                    break
                s = sums_at(axis, time, L, period)
                base = value_at(series[n], time)
                rows.append((label, L, s, value_at(series[n + 1], time) - base, base))
        A = [[-r[2][k] for k in use] for r in rows if r[0] in fitted]
        y = [r[3] for r in rows if r[0] in fitted]
        if args.uniform:
            base_run, perturbed_run = (read_columns(p, "t", args.column)
                                       for p in args.uniform[:2])
            delta = float(args.uniform[2])
            uniform = (value_at(perturbed_run, time) - value_at(base_run, time)
                       + delta * time * slope_at(base_run, time))
            A.append([0.5 * delta, 0.0, -0.5 * delta])
            y.append(uniform)
        k = np.linalg.lstsq(np.array(A), np.array(y), rcond=None)[0]
        print(f"t {time:g}: " + ", ".join(f"{n} {v:+.3f}" for n, v in zip(names, k)) +
              f" (b/a {k[-1] / k[0]:+.2f}) fitted on {args.fit}" +
              (f" and the uniform shear rate ({100 * uniform / value_at(base_run, time):+.4f}%"
               f" for {100 * delta:g}%)" if args.uniform else ""))
        print("| set | doubling | " + " | ".join(f"S_{c}" for c in COMPONENTS) +
              " | measured | model | strain alone (a S_e) |")
        print("| --- " * 7 + "|")
        for label, L, s, change, base in rows:
            model = -sum(v * s[j] for v, j in zip(k, use))
            print(f"| {label}{' (fit)' if label in fitted else ''} | {L:g}R -> {2 * L:g}R | " +
                  " | ".join(f"{x:+.3e}" for x in s) +
                  f" | {100 * change / base:+.4f}% | {100 * model / base:+.4f}% | "
                  f"{-100 * k[0] * s[0] / base:+.4f}% |")


if __name__ == "__main__":
    main()
