#!/usr/bin/python3
"""The optical-tweezers stretch of a red cell against Mills et al. (2004).

Runs prm/rbc/tweezers.prm and variants of it (membrane level, Skalak C,
contact diameter, volume held or not, the in-plane law and its modulus),
keeps each run's stretch.csv in the store, and draws D_A and D_T against the
force next to the experiments' mean and scatter
(benchmarks/data/mills2004_tweezers.csv) and a published model's curves
(Zavodszky et al. 2017, HemoCell: benchmarks/data/zavodszky2017_tweezers.csv),
converting with R = 3.91 um and
each run's G_s (5.3 uN/m, as the case file, unless the run sets another:
then its forces in units of G_s R and its E_b = kappa/(G_s R^2) are
recomputed for the same forces in pN and the same kappa). A run whose CSV is
in the store is not repeated unless --force. Usage:
  benchmarks/tweezers.py [--exe build/capsule-ft] [--store DIR]
                         [--figure PNG] [--only NAME ...] [--force]
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CASE = os.path.join(ROOT, "prm", "rbc", "tweezers.prm")
sys.path.insert(0, os.path.join(HERE, "study"))
from capsule_csv import read_rows  # noqa: E402
from parameter_text import with_overrides  # noqa: E402

CASE_G_S = 5.3          # uN/m
LENGTH_UNIT_UM = 3.91   # R
KAPPA = 2e-19           # J, the case file's
# Mills et al.'s forces (pN), as the case file lists them in units of G_s R.
FORCES_PN = (0, 16, 19.5, 30.6, 38, 46.6, 67.6, 87.6, 108.8, 130, 151,
             172.8, 193)


def force_unit_pn(g_s):
    """G_s R in pN for G_s in uN/m."""
    return g_s * 1e-6 * LENGTH_UNIT_UM * 1e-6 * 1e12


# name: (label, {"Subsection/Entry": value} overriding the case file[, G_s
# in uN/m]).
RUNS = {
    "level3": ("642 nodes", {"Membrane/Icosphere level": "3"}),
    "level4": ("2562 nodes (the case file)", {}),
    "level5": ("10242 nodes", {"Membrane/Icosphere level": "5"}),
    "c100": ("Skalak C = 100", {"Membrane/Skalak C": "100"}),
    "contact1": ("contact diameter 1 R (3.9 um)",
                 {"Stretch/Contact diameter": "1"}),
    "contact0.25": ("contact diameter 0.25 R (1 um)",
                    {"Stretch/Contact diameter": "0.25"}),
    "free_volume": ("volume free", {"Stretch/Keep volume": "false"}),
    "bonded": ("bonded contact, 642 nodes",
               {"Membrane/Icosphere level": "3",
                "Stretch/Bonded contact": "true"}),
    "no_bending": ("no bending, 642 nodes",
                   {"Membrane/Icosphere level": "3",
                    "Membrane/Bending modulus": "0"}),
    "reference_bending": ("bending about the reference shape",
                          {"Membrane/Preferred curvature": "reference shape"}),
    "reference_bending_stiff": ("bending about the reference shape, "
                                "kappa x 10",
                                {"Membrane/Preferred curvature":
                                 "reference shape",
                                 "Membrane/Bending modulus": "0.0247"}),
    "stiff_bending": ("kappa x 10, 642 nodes",
                      {"Membrane/Icosphere level": "3",
                       "Membrane/Bending modulus": "0.0247"}),
    # The models fitted to the experiments: Mills et al.'s own law and
    # modulus; Skalak with Dimitrakopoulos (2012)'s G_s = 2.5 uN/m (the C
    # of our case file: his is not known here).
    "yeoh": ("Yeoh, C_3 = G_s/30, G_s = 5.3 (Mills et al.)",
             {"Membrane/Constitutive law": "yeoh"}),
    "skalak_gs2.5": ("Skalak C = 10, G_s = 2.5 (Dimitrakopoulos)", {}, 2.5),
    # G_s as the one parameter fitted to the experiments' means.
    "skalak_gs3": ("Skalak C = 10, G_s = 3", {}, 3.0),
    "skalak_gs3.5": ("Skalak C = 10, G_s = 3.5", {}, 3.5),
    "skalak_gs4": ("Skalak C = 10, G_s = 4", {}, 4.0),
    "skalak_gs4.5": ("Skalak C = 10, G_s = 4.5", {}, 4.5),
}
# The modulus series (level4 is G_s = 5.3).
SERIES = ("skalak_gs2.5", "skalak_gs3", "skalak_gs3.5", "skalak_gs4",
          "skalak_gs4.5", "level4")
# The runs drawn in the left panel; the others are in the store and in
# doc/rbc.md's table.
PLOTTED = ("level3", "level4", "level5", "c100", "contact1", "contact0.25",
           "bonded")
# The laws compared in the right panel.
LAWS = ("level4", "yeoh", "skalak_gs2.5")


def modulus(name):
    return RUNS[name][2] if len(RUNS[name]) > 2 else CASE_G_S


def overrides(name):
    """The run's entries, with the forces and E_b for its G_s."""
    entries = dict(RUNS[name][1])
    g_s = modulus(name)
    if g_s != CASE_G_S:
        unit = force_unit_pn(g_s)
        entries["Stretch/Forces"] = ", ".join(f"{f / unit:.4g}"
                                              for f in FORCES_PN)
        entries["Membrane/Bending modulus"] = (
            f"{KAPPA / (g_s * 1e-6 * (LENGTH_UNIT_UM * 1e-6) ** 2):.4g}")
    return entries


def parameter_file(overrides, folder):
    with open(CASE) as f:
        text = f.read()
    return with_overrides(text, [("/Output folder", folder)] +
                          list(overrides.items()), CASE)


def run(name, overrides, exe, store):
    with tempfile.TemporaryDirectory() as scratch:
        folder = os.path.join(scratch, "out")
        prm = os.path.join(scratch, name + ".prm")
        with open(prm, "w") as f:
            f.write(parameter_file(overrides, folder))
        start = time.time()
        done = subprocess.run([exe, prm], capture_output=True, text=True)
        seconds = time.time() - start
        sys.stdout.write(done.stdout)
        if done.returncode != 0:
            sys.exit(f"{name} failed:\n{done.stderr}")
        shutil.copy(os.path.join(folder, "stretch.csv"),
                    os.path.join(store, name + ".csv"))
        shutil.copy(prm, os.path.join(store, name + ".prm"))
    rows = read_rows(os.path.join(store, name + ".csv"))
    iterations = sum(int(r["iterations"]) for r in rows)
    print(f"{name}: {seconds:.1f} s for {len(rows)} forces, {iterations} "
          f"iterations, {1e3 * seconds / iterations:.2f} ms per iteration")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--exe", default=os.path.join(ROOT, "build",
                                                      "capsule-ft"))
    parser.add_argument("--store", default=os.path.join(
        ROOT, "doc", "benchmarks", "tweezers"))
    parser.add_argument("--figure", default=os.path.join(ROOT, "doc",
                                                         "tweezers.png"))
    parser.add_argument("--only", nargs="+", default=list(RUNS))
    parser.add_argument("--force", action="store_true")
    args = parser.parse_args()
    os.makedirs(args.store, exist_ok=True)
    for name in args.only:
        if args.force or not os.path.exists(
                os.path.join(args.store, name + ".csv")):
            run(name, overrides(name), args.exe, args.store)

    experiment = read_rows(os.path.join(HERE, "data", "mills2004_tweezers.csv"))
    model = read_rows(os.path.join(HERE, "data", "zavodszky2017_tweezers.csv"))
    results = {name: read_rows(os.path.join(args.store, name + ".csv"))
               for name in RUNS
               if os.path.exists(os.path.join(args.store, name + ".csv"))}
    for name in LAWS:
        rows = results.get(name)
        if not rows:
            continue
        unit = force_unit_pn(modulus(name))
        print(f"\n{RUNS[name][0]}\nF (pN) | D_A (um) exp. mean [range] | "
              "ours | D_T (um) exp. mean [range] | ours")
        for e, r in zip(experiment, rows):
            cells = []
            for key, column in (("DA", "D_A/R"), ("DT", "D_T/R")):
                ours = float(r[column]) * LENGTH_UNIT_UM
                low, high = float(e[key + "_low"]), float(e[key + "_high"])
                inside = "" if math.isnan(low) else (
                    " in" if low <= ours <= high else " OUT")
                cells.append(f"{e[key + '_mean']} [{e[key + '_low']}, "
                             f"{e[key + '_high']}] | {ours:.2f}{inside}")
            print(f"{float(r['F/(G_s R)']) * unit:6.1f} | "
                  + " | ".join(cells))

    # The case file against the published model at the loaded forces: where
    # each lies against the scatter.
    print("\nF (pN) | D_A ours, Zavodszky et al. | D_T ours, Zavodszky et al. "
          "| D_T upper end of the scatter")
    ours = results.get("level4", [])[1:]
    for e, m, r in zip(experiment[1:], model, ours):
        print(f"{float(m['force_pN']):6.1f} | "
              f"{float(r['D_A/R']) * LENGTH_UNIT_UM:.2f}, {m['DA']} | "
              f"{float(r['D_T/R']) * LENGTH_UNIT_UM:.2f}, {m['DT']} | "
              f"{e['DT_high']}")

    # The modulus series: how many loaded forces each diameter has inside the
    # scatter, and the misfit to the means in units of the scatter's
    # half-width (root mean square over both diameters and the 12 loaded
    # forces).
    print("\nSkalak C = 10, G_s (uN/m) | D_A inside | D_T inside | misfit")
    for name in SERIES:
        rows = results.get(name)
        if not rows:
            continue
        inside, squares = {"DA": 0, "DT": 0}, []
        for e, r in zip(experiment[1:], rows[1:]):
            for key, column in (("DA", "D_A/R"), ("DT", "D_T/R")):
                ours = float(r[column]) * LENGTH_UNIT_UM
                low, high = float(e[key + "_low"]), float(e[key + "_high"])
                inside[key] += low <= ours <= high
                squares.append(((ours - float(e[key + "_mean"]))
                                / (0.5 * (high - low))) ** 2)
        print(f"{modulus(name):4.1f} | {inside['DA']}/{len(rows) - 1} | "
              f"{inside['DT']}/{len(rows) - 1} | "
              f"{math.sqrt(sum(squares) / len(squares)):.2f}")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(14, 5.5), sharey=True)
    for ax in axes:
        for key, colour in (("DA", "tab:red"), ("DT", "tab:blue")):
            F = [float(e["force_pN"]) for e in experiment]
            mean = [float(e[key + "_mean"]) for e in experiment]
            low = [float(e[key + "_low"]) for e in experiment]
            high = [float(e[key + "_high"]) for e in experiment]
            ax.errorbar(F, mean, yerr=[[m - l for m, l in zip(mean, low)],
                                       [h - m for m, h in zip(mean, high)]],
                        fmt="o", color=colour, capsize=3, mfc="white",
                        label=("axial" if key == "DA" else "transverse")
                        + ", Mills et al. 2004")
    for ax in axes:
        for key, colour in (("DA", "tab:red"), ("DT", "tab:blue")):
            ax.plot([float(m["force_pN"]) for m in model],
                    [float(m[key]) for m in model], "s", color="k", ms=4,
                    mfc=colour, label=None if key == "DA" else
                    "Zavodszky et al. 2017 (HemoCell)")
    styles = {"level3": ":", "level4": "-", "level5": "--", "c100": "-.",
              "contact1": (0, (5, 1, 1, 1)), "contact0.25": (0, (1, 2)),
              "bonded": (0, (3, 1, 1, 1, 1, 1)),
              "yeoh": "--", "skalak_gs2.5": "-."}
    for ax, names in zip(axes, (PLOTTED, LAWS)):
        for name in names:
            rows = results.get(name)
            if not rows:
                continue
            unit = force_unit_pn(modulus(name))
            F = [float(r["F/(G_s R)"]) * unit for r in rows]
            for column, colour in (("D_A/R", "tab:red"),
                                   ("D_T/R", "tab:blue")):
                ax.plot(F, [float(r[column]) * LENGTH_UNIT_UM for r in rows],
                        linestyle=styles[name], color=colour, lw=1.2,
                        label=RUNS[name][0] if column == "D_A/R" else None)
        ax.set_xlabel("stretching force (pN)")
        ax.legend(fontsize=8, ncol=2, loc="upper left")
        ax.set_ylim(3, 23.5)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("diameter (um)")
    axes[0].set_title("Skalak C = 10, G_s = 5.3 uN/m, kappa = 2e-19 J: "
                      "discretization and contact", fontsize=10)
    axes[1].set_title("The in-plane law, 2562 nodes, kappa = 2e-19 J",
                      fontsize=10)
    fig.tight_layout()
    fig.savefig(args.figure, dpi=120)
    print(f"\nwrote {args.figure}")


if __name__ == "__main__":
    main()
