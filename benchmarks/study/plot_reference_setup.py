#!/usr/bin/env python3
"""Our capsule in the octree front-tracking reference's own set-up
(benchmarks/study/reference_setup.runs): the profile deformation against
time at eps = 0.6, 0.3 and 0.15 for both force-area conventions and every grid
in the store, with the published steady values as horizontal lines, and a
table of the means over t in [4, 5].
Usage: plot_reference_setup.py STORE OUT.png
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from capsule_csv import read_columns

# Steady profile D of the published runs, read from the result files the
# authors distribute with their code (Huet & Wachs 2023, JCP 492, 112424:
# the 'high_res' series, mean over the last unit of time) and from their
# digitization of Ramanujan & Pozrikidis 1998 (JFM 361, Fig. 3; the
# inertia-ellipsoid D, mean over the last unit of the digitized curve).
# Their Ca = mu gamma_dot R / E_s with E_s = 3 G_s is our eps / 3.
REFERENCES = {
    "0.6": [("Huet & Wachs 2023 (octree FT)", 0.4958),
            ("Ramanujan & Pozrikidis 1998 (BIM)", 0.5002)],
    "0.3": [("Huet & Wachs 2023 (octree FT)", 0.3813),
            ("Ramanujan & Pozrikidis 1998 (BIM)", 0.3844)],
    "0.15": [("Huet & Wachs 2023 (octree FT)", 0.2625),
             ("Ramanujan & Pozrikidis 1998 (BIM)", 0.2612)],
}


def read(path):
    return list(zip(*read_columns(path, "t", "D_profile")))


def runs(store, eps):
    """(cells, convention, series) for every stored run at eps."""
    found = []
    for name in sorted(os.listdir(store)):
        if not (name.startswith(f"ref_e{eps}_") and name.endswith(".csv")):
            continue
        parts = name[:-4].split("_")[2:]
        if not parts[0].isdigit() or len(parts) > 2 or (
                len(parts) == 2 and parts[1] != "current"):
            continue
        convention = "current" if len(parts) == 2 else "reference"
        found.append((int(parts[0]), convention,
                      read(os.path.join(store, name))))
    return sorted(found)


def main():
    store, out = sys.argv[1:3]
    figure, axes = plt.subplots(1, 3, figsize=(17, 4.8))
    print("| eps | cells (a/Delta) | force area | D_profile, mean t in [4, 5] |")
    print("| --- | --- | --- | --- |")
    for axis, eps in zip(axes, ("0.6", "0.3", "0.15")):
        for cells, convention, s in runs(store, eps):
            late = [d for t, d in s if 4 <= t <= 5 + 1e-9]
            mean = sum(late) / len(late)
            print(f"| {eps} | {cells} ({cells / 8:g}) | {convention} | "
                  f"{mean:.4f} |")
            axis.plot([t for t, _ in s], [d for _, d in s],
                      color="tab:blue" if convention == "reference"
                      else "tab:orange",
                      alpha={64: 0.45, 96: 0.7, 128: 1.0}.get(cells, 1.0),
                      label=f"{cells}$^3$, force area {convention}")
        for (label, value), style in zip(REFERENCES[eps], ("--", ":")):
            axis.axhline(value, color="k", linestyle=style, lw=1,
                         label=f"{label}: {value}")
        axis.set_title(f"$\\epsilon$ = {eps} (their Ca {float(eps) / 3:g}), "
                       "box 8R, walls $\\pm$4R, Re 0.01")
        axis.set_xlabel("$\\dot\\gamma t$")
        axis.set_ylabel("profile D = (r_max - r_min)/(r_max + r_min)")
        axis.grid(alpha=0.3)
        axis.legend(fontsize=7, loc="lower right")
    figure.tight_layout()
    figure.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
