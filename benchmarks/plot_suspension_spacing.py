#!/usr/bin/env python3
"""The relative viscosity of the random suspensions against the spacing,
from the table benchmarks/suspension_viscosity_spacing.sh writes, with the
two limits it gives (linear on the two finest grids, a + b Delta^p through
the three): doc/suspension_viscosity_spacing.png.
Usage: benchmarks/plot_suspension_spacing.py [TABLE.md] [OUT.png]"""
import sys

import numpy as np


def extrapolate(h, e):
    """The limits Delta -> 0 of e(h) on three grids, h from coarse to fine:
    linear through the two finest, and (p, a, b) of a + b h^p through the
    three (None if no p in (0.2, 4) fits)."""
    h, e = np.asarray(h, dtype=float), np.asarray(e, dtype=float)
    linear = e[2] - (e[1] - e[2]) * h[2] / (h[1] - h[2])
    # The ratio of the differences fixes p.
    ratio = (e[0] - e[1]) / (e[1] - e[2])
    f = lambda p: (h[0]**p - h[1]**p) / (h[1]**p - h[2]**p) - ratio
    lo, hi = 0.2, 4.
    if f(lo) * f(hi) >= 0:
        return linear, None
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(lo) * f(mid) > 0 else (lo, mid)
    p = 0.5 * (lo + hi)
    b = (e[1] - e[2]) / (h[1]**p - h[2]**p)
    return linear, (p, e[2] - b * h[2]**p, b)


def main():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    table = sys.argv[1] if len(sys.argv) > 1 else \
        "doc/benchmarks/suspension_viscosity_spacing.md"
    out = sys.argv[2] if len(sys.argv) > 2 else \
        "doc/suspension_viscosity_spacing.png"
    rows = {}
    for line in open(table):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 5:
            continue
        try:
            phi, resolution, mu = (float(cells[0]), float(cells[2]),
                                   float(cells[3]))
        except ValueError:
            continue
        rows.setdefault(phi, []).append((1. / resolution, mu - 1.))

    plt.figure(figsize=(5.5, 4))
    for phi, points in sorted(rows.items()):
        h, e = np.array(sorted(points, reverse=True)).T
        linear, fit = extrapolate(h, e)
        line, = plt.plot(h, e, "o", label=f"φ = {phi:.3f}")
        if fit is not None:
            p, a, b = fit
            s = np.linspace(0, h[0], 50)
            plt.plot(s, a + b * s**p, "-", color=line.get_color(), lw=1,
                     label=f"  a + bΔ^{p:.2f}: μ_r − 1 → {a:.3f}")
        plt.plot([0, h[1]], [linear, e[1]], "--", color=line.get_color(),
                 lw=1, label=f"  linear, two finest: → {linear:.3f}")
    plt.xlim(left=0)
    plt.xlabel("Δ / R")
    plt.ylabel("μ_r − 1 (particle stress)")
    plt.title("capsules ε 0.1, Stokes shear, 10R slab", fontsize=9)
    plt.legend(fontsize=7)
    plt.tight_layout()
    plt.savefig(out, dpi=120)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
