#!/usr/bin/env python3
"""The relative viscosity of the random suspensions against the spacing,
from the table benchmarks/suspension_viscosity_spacing.sh writes, with the
two limits it gives (linear on the two finest grids, a + b Delta^p through
the three): doc/suspension_viscosity_spacing.png.
Usage: benchmarks/plot_suspension_spacing.py [TABLE.md] [OUT.png]"""
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

table = sys.argv[1] if len(sys.argv) > 1 else \
    "doc/benchmarks/suspension_viscosity_spacing.md"
out = sys.argv[2] if len(sys.argv) > 2 else "doc/suspension_viscosity_spacing.png"

rows = {}
for line in open(table):
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if len(cells) < 5:
        continue
    try:
        phi, resolution, mu = float(cells[0]), float(cells[2]), float(cells[3])
    except ValueError:
        continue
    rows.setdefault(phi, []).append((1. / resolution, mu - 1.))

plt.figure(figsize=(5.5, 4))
for phi, points in sorted(rows.items()):
    h, e = np.array(sorted(points)).T
    # Linear through the two finest, and a + b h^p through the three.
    linear = e[0] - (e[1] - e[0]) * h[0] / (h[1] - h[0])
    ratio = (e[2] - e[1]) / (e[1] - e[0])
    f = lambda p: (h[2]**p - h[1]**p) / (h[1]**p - h[0]**p) - ratio
    lo, hi = 0.2, 4.
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(lo) * f(mid) > 0 else (lo, mid)
    p = 0.5 * (lo + hi)
    b = (e[1] - e[0]) / (h[1]**p - h[0]**p)
    a = e[0] - b * h[0]**p
    line, = plt.plot(h, e, "o", label=f"φ = {phi:.3f}")
    s = np.linspace(0, h[-1], 50)
    plt.plot(s, a + b * s**p, "-", color=line.get_color(), lw=1,
             label=f"  a + bΔ^{p:.2f}: μ_r − 1 → {a:.3f}")
    plt.plot([0, h[1]], [linear, e[1]], "--", color=line.get_color(), lw=1,
             label=f"  linear, two finest: → {linear:.3f}")
plt.xlim(left=0)
plt.xlabel("Δ / R")
plt.ylabel("μ_r − 1 (particle stress)")
plt.title("capsules ε 0.1, Stokes shear, 10R slab", fontsize=9)
plt.legend(fontsize=7)
plt.tight_layout()
plt.savefig(out, dpi=120)
print(f"wrote {out}")
