#!/usr/bin/env python3
"""NH at eps 0.9 and 1.2 to steady state (benchmarks/study/large_eps.runs):
D_xy and theta/pi against time on the three spacings, and per run the mean
over [15, 20] (which every run reaches), over [22.5, 30] and over the last
half tank-treading period (the shape swings at twice the membrane's turning
frequency, so this window holds one whole swing; only where it starts after
gamma_dot t = 10), the drift of D_xy over
the last 5 units, the tank-treading period and the largest stretched edge; then per eps the observed order and the extrapolation
h -> 0 of the [15, 20] means (stokes_fit.py's formulas).
Usage: plot_large_eps.py STORE OUT.png
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from capsule_csv import read_columns, summary_value
from stokes_fit import extrapolate, observed_order

CELLS = (64, 96, 128)
WINDOWS = ((15., 20.), (22.5, 30.))
TRANSIENT = 10.  # the overshoot and its decay end by gamma_dot t = 10


def mean(t, y, window):
    values = [v for s, v in zip(t, y) if window[0] - 1e-9 <= s <= window[1] + 1e-9]
    return sum(values) / len(values) if values and t[-1] >= window[1] - 1e-9 \
        else None


def slope(t, y, span=5.):
    """Least-squares slope of y over the last @p span units of time."""
    pairs = [(s, v) for s, v in zip(t, y) if s >= t[-1] - span - 1e-9]
    n = len(pairs)
    ms = sum(s for s, _ in pairs) / n
    mv = sum(v for _, v in pairs) / n
    return sum((s - ms) * (v - mv) for s, v in pairs) / \
        sum((s - ms) ** 2 for s, _ in pairs)


def largest_edge(path):
    """'largest X' of the summary's 'membrane edges / h' line."""
    with open(path) as f:
        for line in f:
            if line.startswith("membrane edges / h"):
                return float(line.split("largest")[1].split(",")[0])
    raise KeyError(f"no membrane edges in {path}")


def main(store, out):
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    print("| eps | cells | D_xy [15, 20] | D_xy [22.5, 30] | D_xy, last half "
          "period | theta/pi [15, 20] | dD_xy/dt, last 5 | tank-treading "
          "period | largest edge / h |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    series = {}
    for eps, style in (("0.9", "-"), ("1.2", "--")):
        for n, colour in zip(CELLS, ("C0", "C1", "C2")):
            base = os.path.join(store, f"le_e{eps}_{n}")
            if not os.path.exists(base + ".summary"):
                continue
            t, d, th = read_columns(base + ".csv", "t", "D_xy", "theta/pi")
            axes[0].plot(t, d, style, color=colour,
                         label=f"$\\varepsilon$ {eps}, h = 10R/{n}")
            axes[1].plot(t, th, style, color=colour)
            means = [mean(t, d, w) for w in WINDOWS]
            series.setdefault(eps, {})[n] = means[0]
            try:
                T = summary_value(base + ".summary", "tank-treading period")
                # Only where the half period starts after the transient.
                swing = mean(t, d, (t[-1] - T / 2, t[-1])) \
                    if t[-1] - T / 2 >= TRANSIENT else None
                period = f"{T:.2f}"
            except (KeyError, ValueError):
                period, swing = "-", None
            edge = largest_edge(base + ".summary")
            text = [f"{m:.5f}" if m is not None else "-"
                    for m in means + [swing]]
            print(f"| {eps} | {n} | {text[0]} | {text[1]} | {text[2]} | "
                  f"{mean(t, th, WINDOWS[0]):.4f} | {slope(t, d):+.1e} | "
                  f"{period} | {edge:.2f} |")
    h = [10. / n for n in CELLS]
    for eps, values in series.items():
        if len(values) < 3:
            continue
        d = [values[n] for n in CELLS]
        p = observed_order(d, h)
        d1 = extrapolate(d, h, 1.)
        dp = extrapolate(d, h, p) if p and p >= 0.5 else None
        print(f"eps {eps}: [15, 20] means " + ", ".join(f"{x:.5f}" for x in d)
              + (f"; observed order {p:.2f}, h -> 0 {dp:.4f}" if dp else
                 "; no usable order") + f"; order 1 {d1:.4f}")
    axes[0].set_ylim(0.5, 0.66)
    axes[1].set_ylim(0.07, 0.13)
    axes[0].set_ylabel(r"$D_{xy}$")
    axes[1].set_ylabel(r"$\theta/\pi$")
    for ax in axes:
        ax.set_xlabel(r"$\dot\gamma t$")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("NH, Stokes, box 10R x 20R x 10R: large capillary numbers "
                 "to steady state")
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
