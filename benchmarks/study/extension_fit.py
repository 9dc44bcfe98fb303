#!/usr/bin/env python3
"""Planar extension (benchmarks/study/extension.runs): per run D_xy at
gamma_dot t = 1.2 and 2 (sampled by every run), the largest sample and
when, the value at the end, L/B/W at t = 2, the most compressive tension
and the compressive area fraction at t = 2 and at the end, V/V0 - 1 at the
end; then D at t = 1.2 and 2 through h = 10R/64, 96, 128 (observed order
and the limit with it and with order 1), and the box's and the time step's
share: the walls' half-gap H = 5R, 7.5R, 10R fitted to D = D_inf + c H^-p
(p observed), the z period's change from 5R to 10R. With OUT.png, D_xy and
the most compressive tension against time. Runs continued to gamma_dot
t = 16 (NAME_t16) print D_xy late in the run and its drift.
Usage: extension_fit.py STORE [OUT.png]
"""
import os
import sys

from capsule_csv import read_columns
from stokes_fit import extrapolate, observed_order

COLUMNS = ("t", "D_xy", "L", "B", "W", "V/V0", "tau_min",
           "compressive_area_fraction")


def series(store, name):
    path = os.path.join(store, name + ".csv")
    if not os.path.exists(path):
        return None
    return dict(zip(COLUMNS, read_columns(path, *COLUMNS)))


def at(s, key, t):
    """@p key at the sample nearest to @p t."""
    k = min(range(len(s["t"])), key=lambda i: abs(s["t"][i] - t))
    return s[key][k]


def peak(s):
    k = max(range(len(s["t"])), key=lambda i: s["D_xy"][i])
    return s["D_xy"][k], s["t"][k]


def plot(data, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    styles = {"ex_e0.18_64": ("C0", "-", "10R/64"),
              "ex_e0.18_96": ("C1", "-", "10R/96"),
              "ex_e0.18_128": ("C2", "-", "10R/128"),
              "ex_e0.18_64_w10": ("C0", "--", "10R/64, walls +-10R"),
              "ex_e0.18_64_z10": ("C0", ":", "10R/64, z period 10R"),
              "ex_e0.18_64_n10242": ("C3", "-", "10R/64, 10242 nodes"),
              "ex_e0.18_96_eb0.002": ("C1", "-.", "10R/96, E_b 0.002")}
    for name, (colour, line, label) in styles.items():
        # A run continued to gamma_dot t = 16 replaces its shorter twin.
        s = data.get(name + "_t16") or data.get(name)
        if s is None:
            continue
        left.plot(s["t"], s["D_xy"], color=colour, linestyle=line, label=label)
        right.plot(s["t"][1:], [-v for v in s["tau_min"][1:]],
                   color=colour, linestyle=line)
    left.set_xlabel("gamma_dot t")
    left.set_ylabel("D_xy")
    left.set_title("NH, eps 0.18, planar extension, Re 0.01")
    left.legend(fontsize=8)
    right.set_xlabel("gamma_dot t")
    right.set_ylabel("- tau_min (mu gamma_dot R)")
    right.set_yscale("log")
    right.set_title("the most compressive tension")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def main(store, out=None):
    names = sorted(f[:-4] for f in os.listdir(store) if f.endswith(".csv"))
    print("| run | D_xy t = 1.2 | t = 2 | largest (t) | end (t) | L, B, W at t = 2 "
          "| tau_min t = 2 / end | compressive fraction t = 2 / end "
          "| V/V0 - 1 end |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    data = {}
    for name in names:
        s = series(store, name)
        data[name] = s
        d_peak, t_peak = peak(s)
        print(f"| {name} | {at(s, 'D_xy', 1.2):.4f} | {at(s, 'D_xy', 2):.4f} | "
              f"{d_peak:.4f} ({t_peak:g}) | {s['D_xy'][-1]:.4f} "
              f"({s['t'][-1]:g}) | {at(s, 'L', 2):.3f}, {at(s, 'B', 2):.3f}, "
              f"{at(s, 'W', 2):.3f} | {at(s, 'tau_min', 2):.2f} / "
              f"{s['tau_min'][-1]:.2f} | "
              f"{at(s, 'compressive_area_fraction', 2):.3f} / "
              f"{s['compressive_area_fraction'][-1]:.3f} | "
              f"{s['V/V0'][-1] - 1:+.1e} |")
    for eps in ("0.18", "0.12"):
        grids = [data.get(f"ex_e{eps}_{n}") for n in (64, 96, 128)]
        if any(g is None for g in grids):
            continue
        h = [10. / n for n in (64, 96, 128)]
        for what, values in (
                ("D at t = 1.2", [at(g, "D_xy", 1.2) for g in grids]),
                ("D at t = 2", [at(g, "D_xy", 2) for g in grids])):
            p = observed_order(values, h)
            first = extrapolate(values, h, 1.)
            text = (f"observed order {p:.2f}, h -> 0 "
                    f"{extrapolate(values, h, p):.4f}" if p else
                    "no observed order")
            print(f"eps {eps}, {what}: " +
                  ", ".join(f"{v:.4f}" for v in values) +
                  f" at 10R/64, 96, 128; {text}; order 1: {first:.4f}")
        base = data.get(f"ex_e{eps}_64")
        for tag, what in (("w7.5", "walls +-7.5R"), ("w10", "walls +-10R"),
                          ("z10", "z period 10R"), ("dt1e-3", "half the step")):
            other = data.get(f"ex_e{eps}_64_{tag}")
            if other is not None:
                print(f"eps {eps}, {what}: D at t = 1.2 "
                      f"{100 * (at(other, 'D_xy', 1.2) / at(base, 'D_xy', 1.2) - 1):+.2f}%, "
                      f"t = 2 "
                      f"{100 * (at(other, 'D_xy', 2) / at(base, 'D_xy', 2) - 1):+.2f}% "
                      "against the paper's box at 10R/64")
        walls = [data.get(f"ex_e{eps}_64{tag}") for tag in ("", "_w7.5", "_w10")]
        z10 = data.get(f"ex_e{eps}_64_z10")
        if any(w is None for w in walls) or z10 is None:
            continue
        for t in (1.2, 2.):
            d = [at(w, "D_xy", t) for w in walls]
            # D = D_inf + c H^-p through H = 5, 7.5, 10: observed_order
            # takes the sizes as its h, so 1/H.
            p = observed_order(d, [1. / 5., 1. / 7.5, 1. / 10.])
            if p is None:
                print(f"eps {eps}, t = {t:g}: walls without a decaying power")
                continue
            d_inf = extrapolate(d, [1. / 5., 1. / 7.5, 1. / 10.], p)
            z = at(z10, "D_xy", t) / d[0] - 1.
            print(f"eps {eps}, t = {t:g}: walls H^-{p:.2f}, D at H -> inf "
                  f"{d_inf:.4f} ({100 * (d_inf / d[0] - 1):+.2f}% against "
                  f"+-5R); z period 10R {100 * z:+.2f}%; the paper's box to "
                  f"unbounded x {d_inf / d[0] + z:.4f} (the z period's "
                  "tail beyond 10R not measured)")
    for name in (n for n in names if n.endswith("_t16")):
        s = data[name]
        d = [at(s, "D_xy", t) for t in (8, 12, 14, 16)]
        print(f"{name}: D_xy " + ", ".join(f"{v:.4f}" for v in d) +
              f" at gamma_dot t = 8, 12, 14, 16; over [12, 16] "
              f"{100 * (d[3] / d[1] - 1) / 4:+.2f}% per strain unit; "
              f"tau_min at 16 {at(s, 'tau_min', 16):.2f}")
    if out:
        plot(data, out)

if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    main(*sys.argv[1:])
