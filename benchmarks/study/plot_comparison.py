#!/usr/bin/env python3
"""The paper's Figs. 6 and 7 redrawn from the runs of comparison.runs (the
Stokes path in the box 10R x 20R x 10R, 2562 nodes): steady D_xy and theta
against eps for NH at lambda = 0.2, 1, 5 and Skalak C = 1, 10 (Fig. 6), the
tracked node's orbit and the tank-treading period against eps and against
D_xy (Fig. 7). Prints the table of doc/validation.md: per run D_xy, theta,
L/B/W and the compressive area fraction at the end, the period, V/V0 - 1,
and where a 96-cell twin exists (to t = 6) the grid's change over its
window. The small-deformation
lines: 5 (2 + 3C) eps / (4 (1 + 2C)) (25 eps / 12 for NH, Barthes-Biesel
1980) and the rigid sphere's period 4 pi.
Usage: plot_comparison.py STORE FIG6.png FIG7.png
"""
import math
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from capsule_csv import read_columns, summary_value

# name prefix -> (label, small-deformation slope D_xy / eps)
FAMILIES = {
    "nh": ("NH, λ = 1", 25 / 12),
    "l0.2": ("NH, λ = 0.2", 25 / 12),
    "l5": ("NH, λ = 5", 25 / 12),
    "sk1": ("SK, C = 1", 5 * 5 / (4 * 3)),
    "sk10": ("SK, C = 10", 5 * 32 / (4 * 21)),
}


def optional(summary, key):
    try:
        return summary_value(summary, key)
    except (KeyError, ValueError):
        return None


def read(store):
    runs = {}
    for name in sorted(os.listdir(store)):
        m = re.match(r"(nh|l0\.2|l5|sk1|sk10)_e([0-9.]+)_(64|96)\.summary$",
                     name)
        if not m:
            continue
        summary = os.path.join(store, name)
        csv = summary[:-len(".summary")] + ".csv"
        t, d, L, B, W, v, comp, x, y = read_columns(
            csv, "t", "D_xy", "L", "B", "W", "V/V0",
            "compressive_area_fraction", "tracked_x", "tracked_y")
        runs[(m.group(1), float(m.group(2)), int(m.group(3)))] = {
            "D": summary_value(summary, "steady D_xy"),
            "theta": summary_value(summary, "steady theta/pi"),
            "ttp": optional(summary, "tank-treading period"),
            "LBW": (L[-1], B[-1], W[-1]), "comp": comp[-1],
            "dV": v[-1] - 1, "t_end": t[-1], "orbit": (x, y),
            "series": (t, d)}
    return runs


def main(store, fig6, fig7):
    runs = read(store)
    print("| law | eps | D_xy, 64 cells | 96 cells (grid change) | theta/pi |"
          " L, B, W at the end (R) | compressive area fraction | "
          "tank-treading period | V/V0 - 1 | small-deformation D_xy |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    order = list(FAMILIES)
    for (family, eps, cells), r in sorted(
            runs.items(), key=lambda kv: (order.index(kv[0][0]), kv[0][1])):
        if cells != 64:
            continue
        fine = runs.get((family, eps, 96))
        grid = "-"
        if fine:
            # The 64-cell run over the 96-cell run's window [0.8 t, t].
            t, d = r["series"]
            end = fine["t_end"]
            same = [dk for tk, dk in zip(t, d) if 0.8 * end <= tk <= end]
            coarse = sum(same) / len(same)
            grid = (f"{fine['D']:.4f} ({100 * (fine['D'] / coarse - 1):+.2f}%"
                    f" against {coarse:.4f} over the same window)")
        ttp = f"{r['ttp']:.2f}" if r["ttp"] else f"- (t to {r['t_end']:g})"
        L, B, W = r["LBW"]
        theory = f"{FAMILIES[family][1] * eps:.4f}" if eps <= 0.075 else "-"
        print(f"| {FAMILIES[family][0]} | {eps:g} | {r['D']:.4f} | {grid} | "
              f"{r['theta']:.4f} | {L:.3f}, {B:.3f}, {W:.3f} | "
              f"{r['comp']:.3f} | {ttp} | {r['dV']:+.1e} | "
              f"{theory} |")

    fig, axes = plt.subplots(2, 2, figsize=(10, 8))
    panels = ((axes[0][0], axes[0][1], ("nh", "l0.2", "l5")),
              (axes[1][0], axes[1][1], ("nh", "sk1", "sk10")))
    eps_line = [0, 0.15]
    for ax_d, ax_t, families in panels:
        for family in families:
            points = sorted((e, r) for (f, e, c), r in runs.items()
                            if f == family and c == 64)
            if not points:
                continue
            label, slope = FAMILIES[family]
            line, = ax_d.plot([e for e, _ in points],
                              [r["D"] for _, r in points], "o-", label=label)
            ax_d.plot(eps_line, [slope * e for e in eps_line], ":",
                      color=line.get_color(), lw=0.8)
            ax_t.plot([e for e, _ in points], [r["theta"] for _, r in points],
                      "o-", color=line.get_color(), label=label)
        ax_d.set_xlabel("ε")
        ax_d.set_ylabel("steady D_xy")
        ax_d.legend(fontsize=8)
        ax_t.set_xlabel("ε")
        ax_t.set_ylabel("steady θ/π")
        ax_t.axhline(0.25, color="grey", lw=0.6, ls=":")
    axes[0][0].set_title("Fig. 6a: NH, viscosity ratio (dotted: first order;"
                         " λ ≠ 1 over t ∈ [4.8, 6], λ = 5 not steady)",
                         fontsize=8)
    axes[0][1].set_title("Fig. 6b", fontsize=9)
    axes[1][0].set_title("Fig. 6c: Skalak against NH, λ = 1", fontsize=9)
    axes[1][1].set_title("Fig. 6d", fontsize=9)
    fig.suptitle("Stokes path, box 10R × 20R × 10R, h = 10R/64", fontsize=10)
    fig.tight_layout()
    fig.savefig(fig6, dpi=110)

    fig, axes = plt.subplots(2, 2, figsize=(10, 8))
    ax = axes[0][0]
    for (family, eps, cells), r in sorted(runs.items()):
        if family == "nh" and cells == 64:
            x, y = r["orbit"]
            ax.plot(x, y, lw=0.8, label=f"ε = {eps:g}")
    ax.set_aspect("equal")
    ax.set_xlabel("x/R")
    ax.set_ylabel("y/R")
    ax.set_title("Fig. 7a: the node that starts at the top, NH, λ = 1",
                 fontsize=9)
    ax.legend(fontsize=8)
    for ax, families, title in ((axes[0][1], ("nh", "l0.2", "l5"),
                                 "Fig. 7b: NH"),
                                (axes[1][0], ("nh", "sk1", "sk10"),
                                 "Fig. 7c: Skalak against NH, λ = 1")):
        for family in families:
            points = sorted((e, r["ttp"]) for (f, e, c), r in runs.items()
                            if f == family and c == 64 and r["ttp"])
            if points:
                ax.plot([e for e, _ in points], [p for _, p in points], "o-",
                        label=FAMILIES[family][0])
        ax.axhline(4 * math.pi, color="grey", lw=0.6, ls=":")
        ax.set_xlabel("ε")
        ax.set_ylabel("tank-treading period γ̇T")
        ax.set_title(title + " (dotted: rigid sphere 4π)", fontsize=9)
        ax.legend(fontsize=8)
    ax = axes[1][1]
    for family, (label, _) in FAMILIES.items():
        points = sorted((r["D"], r["ttp"]) for (f, e, c), r in runs.items()
                        if f == family and c == 64 and r["ttp"])
        if points:
            ax.plot([d for d, _ in points], [p for _, p in points], "o-",
                    label=label)
    ax.set_xlabel("steady D_xy")
    ax.set_ylabel("tank-treading period γ̇T")
    ax.set_title("Fig. 7d: the period against the deformation", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(fig7, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
