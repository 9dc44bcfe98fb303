#!/usr/bin/env python3
"""The staggered grid's kernels (benchmarks/study/kernels_staggered.runs
against the cosine rows of staggered.runs): V/V0 - 1 against time in shear
(epsilon = 0.15, 96 cells) and planar extension (64 and 96 cells),
D_xy/epsilon against time at epsilon = 0.02 (Re = 0.01, 128 cells), where
the cosine kernel drifts and the B-splines do not, and the drift-free
D_xy/epsilon over its first-order theory against h/a for the small-eps
series (64, 96, 128 cells) with their Richardson limits.
Usage: plot_kernels.py STORE_DC STORE_ST OUT.png   (both stores may be one)
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_grids import series  # noqa: E402
from capsule_csv import summary_overrides  # noqa: E402
from drift_fit import fit, theory  # noqa: E402


def find(stores, name):
    for store in stores:
        s = series(store, name)
        if s is not None:
            return s
    return None


def main():
    stores, out = sys.argv[1:3], sys.argv[3]
    panels = [
        ("shear, $\\epsilon$ = 0.15, 96 cells: V/V0 - 1", 2,
         [("st_e0.15_96", "cosine, Euler", "tab:red", "-"),
          ("st_e0.15_96_ab2", "cosine, AB2", "tab:red", "--"),
          ("dc_e0.15_96", "divergence-conforming, Euler", "tab:blue", "-"),
          ("dc_e0.15_96_ab2", "divergence-conforming, AB2", "tab:blue", "--")]),
        ("planar extension, $\\epsilon$ = 0.12: V/V0 - 1", 2,
         [("st_ext_64", "cosine, 64 cells", "tab:red", "-"),
          ("st_ext_96", "cosine, 96 cells", "tab:red", "--"),
          ("bs_ext_64", "cubic B-spline, 64 cells", "tab:orange", "-"),
          ("dc_ext_64", "divergence-conforming, 64 cells", "tab:blue", "-"),
          ("dc_ext_96", "divergence-conforming, 96 cells", "tab:blue", "--")]),
        ("$\\epsilon$ = 0.02, Re = 0.01: $D_{xy}/\\epsilon$", 1,
         [("st_nh02_128_l4", "cosine, 128 cells", "tab:red", "-"),
          ("st_nh02_64_l3", "cosine, 64 cells", "tab:red", ":"),
          ("bs_nh02_64_l3", "cubic B-spline, 64 cells", "tab:orange", ":"),
          ("dc_nh02_64_l3", "divergence-conforming, 64 cells", "tab:blue", ":"),
          ("dc_nh02_128_l4", "divergence-conforming, 128 cells", "tab:blue",
           "-")]),
    ]
    fig, axes = plt.subplots(1, 4, figsize=(22, 5))
    for ax, (title, what, lines) in zip(axes, panels):
        for name, label, colour, style in lines:
            s = find(stores, name)
            if s is None:
                continue
            t, d, v = s
            if what == 2:
                ax.plot(t, [100 * x for x in v], style, color=colour,
                        label=label)
            else:
                ax.plot(t, [x / 0.02 for x in d], style, color=colour,
                        label=label)
        if what == 1:
            ax.axhline(25 / 12, color="k", lw=0.8, label="25/12")
            ax.set_ylim(2.0, 2.5)
            ax.set_ylabel("$D_{xy}/\\epsilon$")
        else:
            ax.axhline(0, color="k", lw=0.5)
            ax.set_ylabel("V/V0 - 1 [%]")
        ax.set_xlabel("$\\dot\\gamma t$")
        ax.set_title(title)
        ax.legend(fontsize=8)
    convergence(axes[3], stores)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def convergence(ax, stores):
    series = [("st_nh02_{}", "NH, eps 0.02, cosine", "tab:red"),
              ("dc_nh02_{}", "NH, eps 0.02", "tab:blue"),
              ("dc_nh01_{}", "NH, eps 0.01", "tab:cyan"),
              ("dc_sk1_02_{}", "Skalak C = 1, eps 0.02", "tab:green"),
              ("dc_sk10_02_{}", "Skalak C = 10, eps 0.02", "tab:purple")]
    grids = [("64_l3", 64), ("96_f12", 96), ("128_l4", 128)]
    for pattern, label, colour in series:
        h, r = [], []
        for suffix, cells in grids:
            for store in stores:
                base = os.path.join(store, pattern.format(suffix))
                if os.path.exists(base + ".summary"):
                    e = summary_overrides(base + ".summary")
                    eps = float(e["Membrane/Capillary number"])
                    h.append(10 / cells)
                    r.append(fit(base + ".csv", eps)[0] / theory(e))
                    break
        if len(h) < 3:
            continue
        # D = D0 + C h^p through the three points (bisection on p).
        ratio = (r[0] - r[1]) / (r[1] - r[2])
        lo, hi = 0.1, 4.
        for _ in range(60):
            p = 0.5 * (lo + hi)
            g = (h[0] ** p - h[1] ** p) / (h[1] ** p - h[2] ** p)
            lo, hi = (p, hi) if g < ratio else (lo, p)
        c = (r[1] - r[2]) / (h[1] ** p - h[2] ** p)
        limit = r[2] - c * h[2] ** p
        ax.plot(h, r, "o", color=colour,
                label=f"{label}: p {p:.2f}, limit {limit:.3f}")
        grid = [h[0] * k / 50 for k in range(51)]
        ax.plot(grid, [limit + c * x ** p for x in grid], ":", color=colour)
    ax.axhline(1, color="k", lw=0.8)
    ax.set_xlim(left=0)
    ax.set_xlabel("h / a")
    ax.set_ylabel("drift-free $D_{xy}/\\epsilon$ / first-order theory")
    ax.set_title("divergence-conforming unless noted; Re = 0.01, edge ~ h")
    ax.legend(fontsize=7)


if __name__ == "__main__":
    main()
