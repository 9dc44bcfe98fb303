#!/usr/bin/env python3
"""The staggered grid's kernels (benchmarks/study/kernels_staggered.runs
against the cosine rows of staggered.runs): V/V0 - 1 against time in shear
(epsilon = 0.15, 96 cells) and planar extension (64 and 96 cells), and
D_xy/epsilon against time at epsilon = 0.02 (Re = 0.01, 128 cells), where
the cosine kernel drifts and the B-splines do not.
Usage: plot_kernels.py STORE_DC STORE_ST OUT.png   (both stores may be one)
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_grids import series  # noqa: E402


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
    fig, axes = plt.subplots(1, 3, figsize=(17, 5))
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
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
