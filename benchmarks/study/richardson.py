#!/usr/bin/env python3
"""Grid extrapolation of the drift-free D_xy/epsilon (drift_fit.py) from
three runs whose spacing halves from one to the next (32, 64, 128 cells
with the membrane edge at the same fraction of h): the observed order
p = log2((D1 - D2) / (D2 - D3)), the Richardson limit D3 - (D2 - D3) /
(2^p - 1), and the first-order limit 2 D3 - D2, against the first-order
theory of the runs' law.
Usage: benchmarks/study/richardson.py STORE COARSE,MEDIUM,FINE [...]
"""
import math
import os
import sys

from drift_fit import fit, overrides, theory


def main():
    store = sys.argv[1]
    print("| runs | D/eps (h, h/2, h/4) | order p | Richardson limit "
          "| / theory | first-order limit (h/2, h/4) | / theory |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for triple in sys.argv[2:]:
        names = triple.split(",")
        values = []
        for name in names:
            e = overrides(os.path.join(store, name + ".summary"))
            eps = float(e["Membrane/Capillary number"])
            values.append(fit(os.path.join(store, name + ".csv"), eps)[0])
        d1, d2, d3 = values
        exact = theory(e)
        first = 2 * d3 - d2
        if (d1 - d2) * (d2 - d3) > 0:
            p = math.log2((d1 - d2) / (d2 - d3))
            limit = d3 - (d2 - d3) / (2 ** p - 1)
            p_text = f"{p:.2f} | {limit:.3f} | {limit / exact:.3f}"
        else:
            p_text = "not monotone | | "
        print(f"| {triple} | {d1:.3f}, {d2:.3f}, {d3:.3f} | {p_text} | "
              f"{first:.3f} | {first / exact:.3f} |")


if __name__ == "__main__":
    main()
