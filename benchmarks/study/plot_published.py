#!/usr/bin/env python3
"""Our NH lambda = 1 steady D_xy in unbounded Stokes shear flow against every
published value offline (benchmarks/data/published_nh_shear.csv), per eps:
ours extrapolated to h -> 0 and to the unbounded problem (eps 0.0375 and
0.075 through bending_limit_fit.py, 0.15-0.6 through nh_sweep_fit.py's two
grids), and ours divided by the law's factor (law_factor_fit.py: NH against
the current-area convention the references use), each with its error bar.
Left: D_xy / eps against eps with the small-deformation limit 25/12; right:
each published value against ours in the references' convention, in %.
Prints the table the figure draws.
Usage: plot_published.py NH_STORE X_STORE GRID_STORE OUT.png
(NH_STORE: doc/benchmarks/nh_sweep; X_STORE, GRID_STORE: x_period and
stokes_grid, as nh_sweep_fit.py --x-period takes them.)
"""
import contextlib
import io
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import bending_limit_fit
import law_factor_fit
import nh_sweep_fit
from capsule_csv import read_rows

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data",
                    "published_nh_shear.csv")
MARKERS = {"Huet & Wachs 2023": "s", "Ramanujan & Pozrikidis 1998": "D",
           "Doddi & Bagchi 2008": "^"}


def published():
    """{source: [(eps, D)]} from the data file."""
    found = {}
    for r in read_rows(DATA):
        found.setdefault(r["source"], []).append((float(r["eps"]),
                                                  float(r["D"])))
    return found


def ours(store, x_store, grid_store):
    """{eps: (unbounded, bar)} for every eps whose runs are in the stores."""
    found = {}
    with contextlib.redirect_stdout(io.StringIO()):
        for eps in bending_limit_fit.FIT_WINDOW:
            r = bending_limit_fit.fit(store, eps, bending_limit_fit.CELLS,
                                      store)
            if r and r["unbounded"]:
                found[float(eps)] = (r["unbounded"], r["bar"])
        for eps in nh_sweep_fit.EPSILONS:
            if eps in bending_limit_fit.FIT_WINDOW:
                continue
            e = nh_sweep_fit.estimate(store, eps, (x_store, grid_store))
            if e and "unbounded" in e:
                found[float(eps)] = (e["unbounded"], e["bar"])
    return found


def main(store, x_store, grid_store, out):
    nh = ours(store, x_store, grid_store)
    law = {float(eps): (f, bar) for eps, (_, _, _, f, bar)
           in law_factor_fit.factors(store, grid_store).items()}
    refs = published()
    converted = {}
    for eps, (d, bar) in nh.items():
        if eps in law:
            f, f_bar = law[eps]
            converted[eps] = (d / f, d / f * (bar / d + f_bar / f))

    print("| eps | ours NH, unbounded | law factor | ours / law (the references' "
          "convention) | " + " | ".join(refs) + " |")
    print("| --- | --- | --- | --- | " + " | ".join("---" for _ in refs) + " |")
    for eps in sorted(nh):
        cells = [f"{eps:g}", f"{nh[eps][0]:.4f} +- {nh[eps][1]:.4f}"]
        if eps in converted:
            cells += [f"{law[eps][0]:.4f} +- {law[eps][1]:.4f}",
                      f"{converted[eps][0]:.4f} +- {converted[eps][1]:.4f}"]
        else:
            cells += ["-", "-"]
        for source, values in refs.items():
            match = [d for e, d in values if abs(e - eps) < 1e-9]
            if match and eps in converted:
                cells.append(f"{match[0]:.4f} "
                             f"({100 * (match[0] / converted[eps][0] - 1):+.1f}%)")
            else:
                cells.append(f"{match[0]:.4f}" if match else "-")
        print("| " + " | ".join(cells) + " |")

    fig, (ax_d, ax_r) = plt.subplots(1, 2, figsize=(12, 5.2))
    e = sorted(nh)
    ax_d.errorbar(e, [nh[x][0] / x for x in e], yerr=[nh[x][1] / x for x in e],
                  fmt="o-", color="k", capsize=3,
                  label="ours, NH, h → 0, unbounded")
    c = sorted(converted)
    ax_d.errorbar(c, [converted[x][0] / x for x in c],
                  yerr=[converted[x][1] / x for x in c], fmt="o--",
                  color="tab:blue", mfc="white", capsize=3,
                  label="ours ÷ law factor (current-area convention)")
    for source, values in refs.items():
        ax_d.plot([x for x, _ in sorted(values)],
                  [d / x for x, d in sorted(values)],
                  MARKERS.get(source, "x"), ms=7, mfc="none", label=source)
    ax_d.axhline(25 / 12, ls=":", color="grey",
                 label="25/12 (small deformation)")
    ax_d.set_xlabel("ε = μγ̇R/G_s")
    ax_d.set_ylabel("steady D_xy / ε")
    ax_d.set_xscale("log")
    ax_d.legend(fontsize=8, loc="lower left")
    ax_d.set_title("NH, λ = 1, simple shear, unbounded Stokes flow")

    ax_r.fill_between(c, [-100 * converted[x][1] / converted[x][0] for x in c],
                      [100 * converted[x][1] / converted[x][0] for x in c],
                      color="tab:blue", alpha=0.2,
                      label="our error bar (references' convention)")
    for sign in (-1, 1):
        ax_r.axhline(sign * 2, color="grey", ls=":", lw=1)
    ax_r.plot(c, [100 * (nh[x][0] / converted[x][0] - 1) for x in c], "o-",
              color="k", label="ours, NH (the law's own factor)")
    for source, values in refs.items():
        pts = [(x, 100 * (d / converted[x][0] - 1)) for x, d in sorted(values)
               if x in converted]
        if pts:
            ax_r.plot(*zip(*pts), MARKERS.get(source, "x") + "-", ms=7,
                      mfc="none", label=source)
    ax_r.axhline(0, color="tab:blue", lw=1)
    ax_r.set_xscale("log")
    ax_r.set_xlabel("ε")
    ax_r.set_ylabel("against ours in the references' convention (%)")
    ax_r.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.14),
                ncol=2)
    ax_r.set_title("published − ours (÷ law); ±2% dotted")
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
