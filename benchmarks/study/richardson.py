#!/usr/bin/env python3
"""Grid extrapolation of the drift-free D_xy/epsilon (drift_fit.py) from
three runs on finer and finer grids (32, 64, 128 or 64, 96, 128 cells,
with the membrane edge at the same fraction of h): the observed order p of
D = D0 + C h^p through the three values (h from 'Fluid/Cells' in x), the
Richardson limit D0, and the first-order limit from the two finer grids,
against the first-order theory of the runs' law.
Usage: benchmarks/study/richardson.py STORE COARSE,MEDIUM,FINE [...]
"""
import os
import sys

from capsule_csv import summary_overrides
from drift_fit import fit, theory


def main():
    store = sys.argv[1]
    print("| runs | D/eps (coarse, medium, fine) | order p | Richardson limit "
          "| / theory | first-order limit (medium, fine) | / theory |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for triple in sys.argv[2:]:
        names = triple.split(",")
        values, spacings = [], []
        for name in names:
            e = summary_overrides(os.path.join(store, name + ".summary"))
            eps = float(e["Membrane/Capillary number"])
            values.append(fit(os.path.join(store, name + ".csv"), eps)[0])
            spacings.append(1. / float(e["Fluid/Cells"].split(",")[0]))
        d1, d2, d3 = values
        h1, h2, h3 = spacings
        exact = theory(e)
        first = d3 - (d2 - d3) * h3 / (h2 - h3)
        ratio = (d1 - d2) / (d2 - d3) if d2 != d3 else -1
        # (h1^p - h2^p) / (h2^p - h3^p) grows with p: bisection.
        shape = lambda p: (h1 ** p - h2 ** p) / (h2 ** p - h3 ** p)
        if ratio > 0 and shape(0.05) < ratio < shape(8.):
            lo, hi = 0.05, 8.
            for _ in range(100):
                mid = 0.5 * (lo + hi)
                lo, hi = (mid, hi) if shape(mid) < ratio else (lo, mid)
            p = 0.5 * (lo + hi)
            limit = d3 - (d2 - d3) * h3 ** p / (h2 ** p - h3 ** p)
            p_text = f"{p:.2f} | {limit:.3f} | {limit / exact:.3f}"
        else:
            p_text = "not monotone | | "
        print(f"| {triple} | {d1:.3f}, {d2:.3f}, {d3:.3f} | {p_text} | "
              f"{first:.3f} | {first / exact:.3f} |")


if __name__ == "__main__":
    main()
