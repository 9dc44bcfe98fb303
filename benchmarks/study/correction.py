#!/usr/bin/env python3
"""The correction of prm/converged/ to the unbounded Stokes problem, from
the runs of benchmarks/study/correction.runs (h = 10R/64): per eps the
steady D_xy and theta/pi of the converged files' problem (Re 0.1, box
10R x 10R x 5R), of the same box in Stokes flow and of Stokes flow in the
box 20R x 20R x 10R, and the factors between them. Then each converged
file's extrapolated D_xy (its header) times the whole factor, next to the
Stokes-path estimate of doc/validation.md where there is one.
Usage: correction.py STORE
"""
import os
import sys

from capsule_csv import summary_value

# The converged files' h -> 0 estimates (their headers) and the Stokes
# path's unbounded estimates (doc/validation.md, "NH near the unbounded
# limit"), where measured.
CONVERGED = {"0.0375": (0.0777, 0.0786), "0.075": (0.1566, 0.1566),
             "0.15": (0.2736, 0.2782), "0.3": (0.4061, 0.4069),
             "0.6": (0.538, 0.543)}
STOKES_PATH = {"0.15": "0.2717 +- 0.002", "0.3": "0.3983 +- 0.004",
               "0.6": "0.5274 +- 0.003"}



def main(store):
    print("| eps | D_xy Re 0.1, 10x10x5 | Stokes, 10x10x5 | Stokes, 20x20x10 |"
          " Re 0.1 -> Stokes | box -> 20x20x10 | whole | theta/pi Re 0.1 ->"
          " Stokes 20x20x10 | converged h -> 0 x whole | Stokes path |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for eps in CONVERGED:
        names = [f"cr_e{eps}_{tag}.summary" for tag in
                 ("re0.1", "stokes", "stokes_20")]
        files = [os.path.join(store, n) for n in names]
        if not all(os.path.exists(f) for f in files):
            continue
        d = [summary_value(f, "steady D_xy") for f in files]
        th = [summary_value(f, "steady theta/pi") for f in files]
        re, box, whole = d[1] / d[0], d[2] / d[1], d[2] / d[0]
        lo, hi = (whole * c for c in CONVERGED[eps])
        corrected = f"{lo:.4f}" if abs(hi - lo) < 5e-5 else \
            f"{lo:.4f}-{hi:.4f}"
        print(f"| {eps} | {d[0]:.5f} | {d[1]:.5f} | {d[2]:.5f} | "
              f"{100 * (re - 1):+.2f}% | {100 * (box - 1):+.2f}% | "
              f"{100 * (whole - 1):+.2f}% | {th[0]:.4f} -> {th[2]:.4f} | "
              f"{corrected} | {STOKES_PATH.get(eps, '-')} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
