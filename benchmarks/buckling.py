#!/usr/bin/python3
"""The wrinkles of a Neo-Hookean capsule in shear at eps = 0.075, with and
without bending, against membrane and grid refinement (issue 31).

Runs prm/bending/nh_shear_eps0.075_buckling.prm and variants of it (E_b,
membrane level, cells) into RESULTS/NAME, then measures the wrinkles on each
membrane output with t in the window: r(direction) about the centroid is
fitted by real spherical harmonics up to degree LMAX (least squares on the
nodes, which sample the sphere nearly uniformly), and the power per degree
P_l = sum_m a_lm^2 is averaged over the window. The smooth sheared shape
lives in degrees <= 6 at this deformation (D about 0.17: its degree-8 power
is measured below 3e-6 on the wrinkle-free E_b = 1e-3 run), so the band
l >= 8 is the wrinkles: their rms amplitude sqrt(sum P_l / 4 pi) and their
power-weighted mean degree. A run whose spectrum is in the store is not
repeated unless --force. Usage:
  benchmarks/buckling.py [--exe build/capsule-ft] [--results DIR]
                         [--store DIR] [--figure PNG] [--only NAME ...]
                         [--force]
"""
import argparse
import csv
import math
import os
import re
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CASE = os.path.join(ROOT, "prm", "bending", "nh_shear_eps0.075_buckling.prm")
sys.path.insert(0, os.path.join(HERE, "study"))
from capsule_csv import read_table  # noqa: E402
from parameter_text import with_overrides  # noqa: E402

LMAX = 30
BAND = 8
WINDOW = (10., 20.)

# name: (E_b, icosphere level, cells per side[, time step]).
RUNS = {
    "eb0_l4_c64": (0., 4, 64),
    "eb0_l5_c64": (0., 5, 64),
    "eb0_l4_c96": (0., 4, 96),
    "eb0_l5_c96": (0., 5, 96),
    "eb1e-4_l4_c64": (1e-4, 4, 64),
    "eb1e-4_l5_c64": (1e-4, 5, 64),
    "eb1e-4_l4_c96": (1e-4, 4, 96),
    "eb1e-4_l5_c96": (1e-4, 5, 96),
    "eb1e-4_l4_c64_dt2.5e-3": (1e-4, 4, 64, 2.5e-3),
    "eb1e-5_l5_c96": (1e-5, 5, 96),
    "eb3e-5_l4_c64": (3e-5, 4, 64),
    "eb3e-5_l5_c64": (3e-5, 5, 64),
    "eb3e-5_l5_c96": (3e-5, 5, 96),
    "eb3e-4_l4_c64": (3e-4, 4, 64),
    "eb3e-4_l5_c64": (3e-4, 5, 64),
    "eb1e-3_l4_c64": (1e-3, 4, 64),
    "eb3e-5_l5_c128": (3e-5, 5, 128),
    "eb1e-5_l5_c128": (1e-5, 5, 128),
    "eb1e-4_l5_c128": (1e-4, 5, 128),
    "eb3e-5_l5_c160": (3e-5, 5, 160),
    "eb3e-5_l6_c128": (3e-5, 6, 128),
    "eb1e-5_l6_c128": (1e-5, 6, 128),
    "eb1e-4_l6_c128": (1e-4, 6, 128),
    "eb1e-5_l6_c160": (1e-5, 6, 160),
    "eb3e-5_l6_c160": (3e-5, 6, 160),
}


def parameter_file(folder, e_b, level, cells, time_step=5e-3):
    with open(CASE) as f:
        text = f.read()
    return with_overrides(text, (("/Output folder", folder),
                                 ("Membrane/Bending modulus", f"{e_b:g}"),
                                 ("Membrane/Icosphere level", str(level)),
                                 ("Fluid/Cells", f"{cells}, {cells}, {cells}"),
                                 ("Fluid/Time step", f"{time_step:g}")), CASE)


def read_points(path):
    with open(path) as f:
        text = f.read()
    block = re.search(r"<Points>.*?>(.*?)</DataArray>", text, re.S).group(1)
    return np.array(block.split(), dtype=float).reshape(-1, 3)


def real_harmonics(u):
    """Orthonormal real spherical harmonics up to LMAX at unit vectors u,
    by the standard recurrences, and the degree of each column."""
    x, phi = u[:, 2], np.arctan2(u[:, 1], u[:, 0])
    s = np.sqrt(np.maximum(0., 1. - x * x))
    p = {(0, 0): np.full(len(x), 1. / math.sqrt(4. * math.pi))}
    for m in range(1, LMAX + 1):
        p[m, m] = -math.sqrt((2 * m + 1) / (2. * m)) * s * p[m - 1, m - 1]
    for m in range(LMAX):
        p[m + 1, m] = math.sqrt(2 * m + 3) * x * p[m, m]
    for m in range(LMAX + 1):
        for l in range(m + 2, LMAX + 1):
            a = math.sqrt((4. * l * l - 1.) / (l * l - m * m))
            b = math.sqrt(((l - 1.) ** 2 - m * m) / (4. * (l - 1.) ** 2 - 1.))
            p[l, m] = a * (x * p[l - 1, m] - b * p[l - 2, m])
    columns, degrees = [], []
    for l in range(LMAX + 1):
        columns.append(p[l, 0])
        degrees.append(l)
        for m in range(1, l + 1):
            columns += [math.sqrt(2.) * p[l, m] * np.cos(m * phi),
                        math.sqrt(2.) * p[l, m] * np.sin(m * phi)]
            degrees += [l, l]
    return np.array(columns).T, np.array(degrees)


def power_spectrum(path):
    d = read_points(path)
    d -= d.mean(axis=0)
    r = np.linalg.norm(d, axis=1)
    basis, degrees = real_harmonics(d / r[:, None])
    coefficients = np.linalg.lstsq(basis, r, rcond=None)[0]
    return np.array([np.sum(coefficients[degrees == l] ** 2)
                     for l in range(LMAX + 1)])


def window_spectrum(folder):
    """P_l averaged over the membrane outputs in WINDOW (membrane.pvd gives
    each file's time)."""
    with open(os.path.join(folder, "membrane.pvd")) as f:
        entries = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"',
                             f.read())
    files = [os.path.join(folder, name) for t, name in entries
             if WINDOW[0] - 1e-9 <= float(t) <= WINDOW[1] + 1e-9]
    if not files:
        sys.exit(f"{folder}: no membrane output in t = {WINDOW}")
    return np.mean([power_spectrum(f) for f in files], axis=0), len(files)


def tau_min(folder):
    """The most compressive tension over G_s, averaged over the window."""
    c = read_table(os.path.join(folder, "capsule.csv"))
    values = [v for s, v in zip(c["t"], c["tau_min"])
              if WINDOW[0] <= s <= WINDOW[1]]
    return float(np.mean(values))


def band_measures(spectrum):
    l = np.arange(LMAX + 1)
    band = l >= BAND
    rms = math.sqrt(np.sum(spectrum[band]) / (4. * math.pi))
    mean = float(np.sum(l[band] * spectrum[band]) / np.sum(spectrum[band]))
    return rms, mean


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--exe", default=os.path.join(ROOT, "build",
                                                      "capsule-ft"))
    parser.add_argument("--results", default=os.path.join(ROOT, "results",
                                                          "buckling"))
    parser.add_argument("--store", default=os.path.join(
        ROOT, "doc", "benchmarks", "buckling"))
    parser.add_argument("--figure", default=os.path.join(ROOT, "doc",
                                                         "buckling.png"))
    parser.add_argument("--only", nargs="+", default=list(RUNS))
    parser.add_argument("--force", action="store_true")
    args = parser.parse_args()
    os.makedirs(args.store, exist_ok=True)
    eps = 0.075
    for name in args.only:
        stored = os.path.join(args.store, name + ".csv")
        if os.path.exists(stored) and not args.force:
            continue
        folder = os.path.join(args.results, name)
        if args.force or not os.path.exists(os.path.join(folder,
                                                         "summary.txt")):
            os.makedirs(args.results, exist_ok=True)
            prm = os.path.join(args.results, name + ".prm")
            with open(prm, "w") as f:
                f.write(parameter_file(folder, *RUNS[name]))
            if subprocess.run([args.exe, prm]).returncode != 0:
                sys.exit(f"{name} failed")
        spectrum, shapes = window_spectrum(folder)
        with open(stored, "w") as f:
            f.write(f"# {name}: P_l averaged over {shapes} shapes in t = "
                    f"{WINDOW}; tau_min/G_s {tau_min(folder) * eps:.4f}\n")
            f.write("l,P_l [R^2]\n")
            for l, p in enumerate(spectrum):
                f.write(f"{l},{p:.6e}\n")

    results = {}
    for name in RUNS:
        path = os.path.join(args.store, name + ".csv")
        if os.path.exists(path):
            with open(path) as f:
                header = f.readline()
                rows = list(csv.reader(f))[1:]
            results[name] = (np.array([float(r[1]) for r in rows]),
                             float(header.rsplit(" ", 1)[1]))
    print(f"run | E_b | nodes | cells | tau_min/G_s | wrinkle rms (R), "
          f"l >= {BAND} | mean degree | (3/E_b)^(1/4)")
    for name, (spectrum, tension) in results.items():
        e_b, level, cells = RUNS[name][:3]
        rms, mean = band_measures(spectrum)
        theory = f"{(3. / e_b) ** 0.25:.1f}" if e_b > 0 else "-"
        print(f"{name} | {e_b:g} | {10 * 4 ** level + 2} | {cells}^3 | "
              f"{tension:.3f} | {rms:.2e} | {mean:.1f} | {theory}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 5, figsize=(23, 4.8))
    panels = (("no bending", [n for n in RUNS if RUNS[n][0] == 0.]),
              ("E_b = 1e-4", [n for n in RUNS if RUNS[n][0] == 1e-4
                              and len(RUNS[n]) == 3]),
              ("E_b at 10242 nodes, 96^3 to 160^3",
               [n for n in RUNS
                if RUNS[n][1:] in ((5, 96), (5, 128), (5, 160))]))
    even = np.arange(0, LMAX + 1, 2)
    for ax, (title, names) in zip(axes, panels):
        for name in names:
            if name not in results:
                continue
            e_b, level, cells = RUNS[name][:3]
            label = (f"E_b {e_b:g}, {cells}^3" if title.startswith("E_b at")
                     else f"{10 * 4 ** level + 2} nodes, {cells}^3")
            ax.semilogy(even[2:], results[name][0][even][2:], "o-", ms=3,
                        label=label)
        ax.axvline(BAND - 0.5, color="grey", lw=0.8, ls=":")
        ax.set_ylim(3e-9, 1e-2)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("spherical-harmonic degree l")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel(f"P_l (R^2), mean over t = {WINDOW[0]:g}-"
                       f"{WINDOW[1]:g}")
    # The mean degree against E_b, wrinkled runs only, with the classical
    # buckling degree of a sphere (3/E_b)^(1/4) for the slope.
    ax = axes[3]
    for (level, cells), marker in (((4, 64), "s"), ((5, 64), "^"),
                                   ((5, 96), "o"), ((5, 128), "D"),
                                   ((5, 160), "v"), ((6, 128), "P"),
                                   ((6, 160), "X")):
        points = sorted((RUNS[n][0], band_measures(results[n][0])[1])
                        for n in results if len(RUNS[n]) == 3
                        and RUNS[n][1:] == (level, cells)
                        and RUNS[n][0] > 0
                        and band_measures(results[n][0])[0] > 3e-3)
        if points:
            ax.loglog(*zip(*points), marker + "-", ms=5,
                      label=f"{10 * 4 ** level + 2} nodes, {cells}^3")
    e_b = np.logspace(-5, -4, 10)
    ax.loglog(e_b, 0.85 * (3. / e_b) ** 0.25, "k--", lw=0.8,
              label="0.85 (3/E_b)^(1/4)")
    ax.set_xlabel("E_b")
    ax.set_ylabel(f"mean degree, l >= {BAND}")
    ax.set_title("wrinkle degree against the bending modulus", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    # The mean degree against the grid, one line per E_b and membrane
    # (10242 nodes solid, 40962 dashed): whether the wavelength settles as
    # the fluid's spacing and the membrane's edges fall.
    ax = axes[4]
    moduli = sorted({RUNS[n][0] for n in results if RUNS[n][0] > 0})
    for e_b, colour in zip(moduli, plt.rcParams["axes.prop_cycle"]
                           .by_key()["color"]):
        for level, style in ((5, "o-"), (6, "s--")):
            points = sorted((4. / RUNS[n][2],
                             band_measures(results[n][0])[1])
                            for n in results if len(RUNS[n]) == 3
                            and RUNS[n][0] == e_b and RUNS[n][1] == level
                            and band_measures(results[n][0])[0] > 3e-3)
            if points and (len(points) > 1 or level == 6):
                ax.plot(*zip(*points), style, ms=5, color=colour,
                        mfc="white" if level == 6 else colour,
                        label=f"E_b {e_b:g}, {10 * 4 ** level + 2} nodes")
    ax.set_xlim(left=0.)
    ax.set_xlabel("fluid spacing h / R (the 4R box)")
    ax.set_ylabel(f"mean degree, l >= {BAND}")
    ax.set_title("wrinkle degree against the grid and the membrane",
                 fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.suptitle("Wrinkles of a NH capsule in shear, eps = 0.075 (odd "
                 "degrees vanish: the shape is centrally symmetric)",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(args.figure, dpi=110)
    print(f"wrote {args.figure}")


if __name__ == "__main__":
    main()
