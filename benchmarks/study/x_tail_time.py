#!/usr/bin/env python3
"""How the x period's effect builds up in time (issue 30): for runs that
differ only in the x period, each twice the one before (10R, 20R, 40R,
80R), a column of their capsule.csv at a few times, the change from each
period to the next and each change over the one before (a tail decaying
as L^-p gives 2^-p; the instantaneous images of a rigid-like capsule give
about 0.22, p 2.2). A run that stops earlier leaves its columns out from
where it ends.
Usage: x_tail_time.py COLUMN TIME,TIME,... RUN.csv RUN.csv [RUN.csv ...]
"""
import sys

from capsule_csv import read_columns


def value_at(t, v, time):
    """@p v at the sample nearest @p time, or None past the run's end."""
    if time > t[-1] + 1e-9:
        return None
    return v[min(range(len(t)), key=lambda k: abs(t[k] - time))]


def main(column, times, *paths):
    runs = [read_columns(p, "t", column) for p in paths]
    times = [float(s) for s in times.split(",")]
    n = len(runs)
    print(f"| t | {column} per period | " +
          " | ".join(f"change {k + 1}" for k in range(n - 1)) + " | " +
          " | ".join(f"change {k + 2} / {k + 1}" for k in range(n - 2)) + " |")
    print("| --- " * (2 * n - 1) + "|")
    for time in times:
        v = [value_at(t, x, time) for t, x in runs]
        v = v[:v.index(None)] if None in v else v
        steps = [b - a for a, b in zip(v, v[1:])]
        cells = [" / ".join(f"{x:.5f}" for x in v)]
        cells += [f"{100 * s / a:+.3f}%" for s, a in zip(steps, v)]
        cells += ["-"] * (n - 1 - len(steps))
        cells += [f"{b / a:.2f}" if a else "-" for a, b in zip(steps, steps[1:])]
        cells += ["-"] * (n - 2 - max(0, len(steps) - 1))
        print(f"| {time:g} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
