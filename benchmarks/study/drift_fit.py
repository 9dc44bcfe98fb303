#!/usr/bin/env python3
"""The drift-free deformation and the drift of small-deformation runs: for
each run of a study store with epsilon <= 0.05, a straight line fitted to
D_xy/epsilon over t in [0.75, end] (epsilon <= 0.02) or [1, end] (larger
epsilon), after the membrane's relaxation. Prints the intercept (the
drift-free D_xy/epsilon), the slope (D_xy/epsilon per unit time) and the
drift dD_xy/dt, against the first-order theory of the run's law.
Usage: benchmarks/study/drift_fit.py STORE [STORE ...]
"""
import glob
import os
import sys

from capsule_csv import read_columns, summary_overrides


def theory(entries):
    """Barthes-Biesel's D_xy / epsilon: 25/12 (NH), (5/4)(2+3C)/(1+2C)."""
    if entries.get("Membrane/Constitutive law") == "skalak":
        c = float(entries.get("Membrane/Skalak C", "1"))
        return 1.25 * (2 + 3 * c) / (1 + 2 * c)
    return 25 / 12


def fit(csv_path, eps):
    rows = list(zip(*read_columns(csv_path, "t", "D_xy")))
    start = 1.0 if eps > 0.03 else 0.75
    points = [(t, d / eps) for t, d in rows if t >= start - 1e-9]
    n = len(points)
    mt = sum(p[0] for p in points) / n
    md = sum(p[1] for p in points) / n
    slope = (sum((p[0] - mt) * (p[1] - md) for p in points) /
             sum((p[0] - mt) ** 2 for p in points))
    return md - slope * mt, slope, rows[-1][1] / eps


def main():
    print("| run | law | epsilon | cells | level | dt | drift-free D/eps "
          "| / theory | dD/dt | D/eps at end |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for store in sys.argv[1:]:
        for summary in sorted(glob.glob(os.path.join(store, "*.summary"))):
            name = os.path.basename(summary)[:-len(".summary")]
            e = summary_overrides(summary)
            eps = float(e.get("Membrane/Capillary number", "nan"))
            if not eps <= 0.05:
                continue
            b, a, end = fit(os.path.join(store, name + ".csv"), eps)
            law = e.get("Membrane/Constitutive law", "neo-hookean")
            if law == "skalak":
                law += " C " + e.get("Membrane/Skalak C", "1")
            print(f"| {name} | {law} | {eps:g} | "
                  f"{e.get('Fluid/Cells', '').split(',')[0]} | "
                  f"{e.get('Membrane/Icosphere level', '')} | "
                  f"{e.get('Fluid/Time step', '')} | {b:.3f} | "
                  f"{b / theory(e):.3f} | {a * eps:.2e} | {end:.3f} |")


if __name__ == "__main__":
    main()
