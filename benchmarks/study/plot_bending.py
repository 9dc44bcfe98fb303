#!/usr/bin/env python3
"""The capsule with bending in shear (benchmarks/study/bending_shear.runs,
doc/bending.md): our D_profile(t) against the steady values of the
published curves, and a table of the runs.

The published values are the means over the last unit of time of the D(t)
curves that Huet & Wachs' Basilisk test 'bending_shear' plots
(sandbox/huet/tests/lagrangian_caps/data/bending_shear/*.csv, digitized by
them from each paper's figure; their own run is their output.txt, mean over
t in [4, 5]). All are NH, Ca = 0.05 (eps = 0.15 with G_s = E_s/3) and
kappa/(E_s R^2) = 0.0375. D is (r_max - r_min)/(r_max + r_min) in the shear
plane, our D_profile.
Usage: plot_bending.py STORE OUTPUT.png
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from capsule_csv import read_columns, summary_value  # noqa: E402

PUBLISHED = [
    ("Pozrikidis 2001 (boundary elements; curve to t = 1.8)", 0.1430),
    ("Le 2009", 0.1636),
    ("Le 2010", 0.1456),
    ("Huang et al. 2012", 0.1643),
    ("Zhu & Brandt 2015", 0.1536),
    ("Guckenberger et al. 2016 (methods C/S)", 0.1334),
    ("Huet & Wachs 2023 (their run)", 0.1489),
]

RUNS = [
    ("hw_cot_4_48", "cotangent, 2562 nodes, 48^3"),
    ("hw_jue_4_48", "Juelicher, 2562 nodes, 48^3"),
    ("hw_fit_4_48", "fitted, 2562 nodes, 48^3"),
    ("hw_fit_5_48", "fitted, 10242 nodes, 48^3"),
    ("hw_fit_5_48_dt", "fitted, 10242 nodes, 48^3, half the time step"),
    ("hw_fit_4_64", "fitted, 2562 nodes, 64^3"),
    ("hw_fit_5_64", "fitted, 10242 nodes, 64^3"),
    ("ub_fit_4_64", "fitted, 10R x 20R x 10R, h = 10R/64"),
    ("ub_fit_4_96", "fitted, 10R x 20R x 10R, h = 10R/96"),
    ("hw_cot_4_48_current", "cotangent, current-area NH force, 48^3"),
    ("hw_cot_5_48", "cotangent, 10242 nodes, 48^3"),
    ("hw_cot_4_64", "cotangent, 2562 nodes, 64^3"),
    ("hw_cot_5_64", "cotangent, 10242 nodes, 64^3"),
    ("ub_cot_4_64", "cotangent, 10R x 20R x 10R, h = 10R/64"),
    ("ub_cot_4_96", "cotangent, 10R x 20R x 10R, h = 10R/96"),
    ("hw_cot_4_48_c2", "c0 R = 2, 2562 nodes, 48^3"),
    ("ub_cot_4_64_c2", "c0 R = 2, 10R x 20R x 10R, h = 10R/64"),
]


def steady(t, d, start):
    values = [v for s, v in zip(t, d) if s >= start]
    return sum(values) / len(values)


def main(store, output):
    fig, (ax, zoom) = plt.subplots(1, 2, figsize=(12, 6.5))
    print("| run | D_profile over [4.8, 6] | D_xy | theta/pi | V/V0 - 1 | s/step |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name, label in RUNS:
        csv = os.path.join(store, name + ".csv")
        summary = os.path.join(store, name + ".summary")
        if not os.path.exists(summary):
            continue
        t, d = read_columns(csv, "t", "D_profile")
        # The fitted scheme's runs dashed: the colour cycle repeats.
        style = "--" if label.startswith("fitted") else "-"
        for a in (ax, zoom):
            a.plot(t, d, style, label=label)
        print(f"| {label} | {steady(t, d, 4.8):.4f} | "
              f"{summary_value(summary, 'steady D_xy'):.4f} | "
              f"{summary_value(summary, 'steady theta/pi'):.4f} | "
              f"{summary_value(summary, 'volume drift V/V0 - 1'):.1e} | "
              f"{summary_value(summary, 'time per step'):.3f} |")
    styles = ["--", "-.", ":", (0, (5, 1)), (0, (3, 1, 1, 1)), (0, (1, 2)),
              (0, (8, 2))]
    for (label, value), style in zip(PUBLISHED, styles):
        zoom.axhline(value, color="k", linestyle=style, linewidth=0.8,
                     label=f"{label}: {value:.4f}")
    ax.set_xlim(0, 6)
    ax.set_ylim(0, 0.18)
    zoom.set_xlim(1, 6)
    zoom.set_ylim(0.125, 0.175)
    for a in (ax, zoom):
        a.set_xlabel("t [1/gamma_dot]")
        a.set_ylabel("D_profile")
    ax.set_title("NH, eps 0.15, E_b 0.1125 (Ca 0.05, kappa/(E_s R^2) 0.0375)",
                 fontsize=9)
    zoom.set_title("steady state; black: published (their last unit of time)",
                   fontsize=9)
    ax.legend(fontsize=7, loc="lower right")
    zoom.legend(fontsize=6, loc="upper center", bbox_to_anchor=(0.5, -0.12),
                ncol=2)
    fig.tight_layout()
    fig.savefig(output, dpi=120)


if __name__ == "__main__":
    main(*sys.argv[1:3])
