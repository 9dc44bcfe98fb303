#!/usr/bin/env python3
"""Do the images' strain and vorticity account for the x period's doublings?
(issue 30)

Reading: the change of a capsule's COLUMN (D_xy) when the x period doubles
from L to 2L is the response to the images that doubling removes, whose
strain rate and vorticity at the capsule's centre are S_e(L) and S_w(L)
(image_field.py): change(L) = -(a S_e(L) + b S_w(L)), a and b the capsule's
sensitivities at that time. a and b are fitted by least squares on the sets
named by --fit and the other sets' doublings predicted from them.

A set is an axis profile (image_field.py's CSV, from a box whose x period is
at least twice the set's largest L) and the capsule.csv of the runs that
differ only in the x period, 10R, 20R, 40R, ... in that order.
Usage: image_response.py COLUMN TIME[,TIME...] --fit LABEL[,LABEL...]
           --set LABEL AXIS.csv RUN_10R.csv RUN_20R.csv [...] [--set ...]
"""
import argparse

import numpy as np

from capsule_csv import read_columns
from image_field import odd_sum


def sums_at(axis, time, L, period):
    """S_e(L), S_w(L) of the axis profile's output nearest @p time."""
    t, d, e, w = axis
    nearest = t[np.argmin(abs(t - time))]
    use = t == nearest
    return (odd_sum(d[use], e[use], L, period),
            odd_sum(d[use], w[use], L, period), nearest)


def value_at(run, time):
    t, v = run
    return v[min(range(len(t)), key=lambda k: abs(t[k] - time))]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("column")
    parser.add_argument("times")
    parser.add_argument("--fit", required=True)
    parser.add_argument("--set", nargs="+", action="append", required=True)
    args = parser.parse_args()
    sets = []
    for label, axis_path, *runs in args.set:
        axis = [np.asarray(c) for c in
                read_columns(axis_path, "t", "d", "e_xy", "w_z")]
        period = 2 * axis[1].max()
        series = [read_columns(p, "t", args.column) for p in runs]
        sets.append((label, axis, period, series))
    fitted = args.fit.split(",")
    for time in (float(s) for s in args.times.split(",")):
        rows = []
        for label, axis, period, series in sets:
            for n in range(len(series) - 1):
                L = 10.0 * 2 ** n
                if 2 * L > period + 1e-9:
                    break
                se, sw, t_axis = sums_at(axis, time, L, period)
                change = value_at(series[n + 1], time) - value_at(series[n], time)
                rows.append((label, L, se, sw, change, value_at(series[n], time), t_axis))
        fit_rows = [r for r in rows if r[0] in fitted]
        A = np.array([[-r[2], -r[3]] for r in fit_rows])
        a, b = np.linalg.lstsq(A, np.array([r[4] for r in fit_rows]), rcond=None)[0]
        print(f"t {time:g} (fields at t {rows[0][6]:g}): a {a:+.3f}, b {b:+.3f} "
              f"(b/a {b / a:+.2f}) fitted on {args.fit}")
        print("| set | doubling | S_e | S_w | measured | a S_e + b S_w model | strain alone (a S_e) |")
        print("| --- | --- | --- | --- | --- | --- | --- |")
        for label, L, se, sw, change, base, _ in rows:
            model = -(a * se + b * sw)
            print(f"| {label}{' (fit)' if label in fitted else ''} | {L:g}R -> {2 * L:g}R | "
                  f"{se:+.3e} | {sw:+.3e} | {100 * change / base:+.4f}% | "
                  f"{100 * model / base:+.4f}% | {-100 * a * se / base:+.4f}% |")


if __name__ == "__main__":
    main()
