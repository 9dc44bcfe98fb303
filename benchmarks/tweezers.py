#!/usr/bin/python3
"""The optical-tweezers stretch of a red cell against Mills et al. (2004).

Runs prm/rbc/tweezers.prm and variants of it (membrane level, Skalak C,
contact diameter, volume held or not), keeps each run's stretch.csv in the
store, and draws D_A and D_T against the force next to the experiments'
mean and scatter (benchmarks/data/mills2004_tweezers.csv), converting with
G_s = 5.3 uN/m and R = 3.91 um as the case file does. A run whose CSV is in
the store is not repeated unless --force. Usage:
  benchmarks/tweezers.py [--exe build/capsule-ft] [--store DIR]
                         [--figure PNG] [--only NAME ...] [--force]
"""
import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
CASE = os.path.join(ROOT, "prm", "rbc", "tweezers.prm")
FORCE_UNIT_PN = 5.3e-6 * 3.91e-6 * 1e12  # G_s R
LENGTH_UNIT_UM = 3.91                     # R

# name: (label, {"Subsection/Entry": value}) overriding the case file.
RUNS = {
    "level3": ("642 nodes", {"Membrane/Icosphere level": "3"}),
    "level4": ("2562 nodes (the case file)", {}),
    "level5": ("10242 nodes", {"Membrane/Icosphere level": "5"}),
    "c100": ("Skalak C = 100", {"Membrane/Skalak C": "100"}),
    "contact1": ("contact diameter 1 R (3.9 um)",
                 {"Stretch/Contact diameter": "1"}),
    "free_volume": ("volume free", {"Stretch/Keep volume": "false"}),
    "bonded": ("bonded contact, 642 nodes",
               {"Membrane/Icosphere level": "3",
                "Stretch/Bonded contact": "true"}),
    "no_bending": ("no bending, 642 nodes",
                   {"Membrane/Icosphere level": "3",
                    "Membrane/Bending modulus": "0"}),
    "stiff_bending": ("kappa x 10, 642 nodes",
                      {"Membrane/Icosphere level": "3",
                       "Membrane/Bending modulus": "0.0247"}),
}
# The runs drawn; the others are in the store and in doc/rbc.md's table.
PLOTTED = ("level3", "level4", "level5", "c100", "contact1", "bonded")


def parameter_file(overrides, folder):
    with open(CASE) as f:
        text = f.read()
    text = re.sub(r"^set Output folder\s*=.*$", f"set Output folder = {folder}",
                  text, flags=re.M)
    for key, value in overrides.items():
        section, entry = key.split("/")
        block = re.search(rf"subsection {section}\n(.*?)\nend", text, re.S)
        line = re.compile(rf"^(\s*set {re.escape(entry)}\s*=).*$", re.M)
        if block is None:
            sys.exit(f"{CASE} has no subsection {section}")
        body = block.group(1)
        if line.search(body):
            body = line.sub(lambda m: f"{m.group(1)} {value}", body)
        else:
            body += f"\n  set {entry} = {value}"

        text = text.replace(block.group(1), body)
    return text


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
    rows = read(os.path.join(store, name + ".csv"))
    iterations = sum(int(r["iterations"]) for r in rows)
    print(f"{name}: {seconds:.1f} s for {len(rows)} forces, {iterations} "
          f"iterations, {1e3 * seconds / iterations:.2f} ms per iteration")


def read(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f
                                   if not line.startswith("#")))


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
            run(name, RUNS[name][1], args.exe, args.store)

    experiment = read(os.path.join(HERE, "data", "mills2004_tweezers.csv"))
    results = {name: read(os.path.join(args.store, name + ".csv"))
               for name in RUNS
               if os.path.exists(os.path.join(args.store, name + ".csv"))}
    reference = results.get("level4")
    if reference:
        print("\nF (pN) | D_A (um) exp. mean [range] | ours | D_T (um) exp. "
              "mean [range] | ours")
        for e, r in zip(experiment, reference):
            cells = []
            for key, column in (("DA", "D_A/R"), ("DT", "D_T/R")):
                ours = float(r[column]) * LENGTH_UNIT_UM
                low, high = float(e[key + "_low"]), float(e[key + "_high"])
                inside = "" if math.isnan(low) else (
                    " in" if low <= ours <= high else " OUT")
                cells.append(f"{e[key + '_mean']} [{e[key + '_low']}, "
                             f"{e[key + '_high']}] | {ours:.2f}{inside}")
            print(f"{float(r['F/(G_s R)']) * FORCE_UNIT_PN:6.1f} | "
                  + " | ".join(cells))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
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
    styles = {"level3": ":", "level4": "-", "level5": "--", "c100": "-.",
              "contact1": (0, (5, 1, 1, 1)), "bonded": (0, (3, 1, 1, 1, 1, 1))}
    for name, rows in results.items():
        if name not in PLOTTED:
            continue
        F = [float(r["F/(G_s R)"]) * FORCE_UNIT_PN for r in rows]
        for column, colour in (("D_A/R", "tab:red"), ("D_T/R", "tab:blue")):
            ax.plot(F, [float(r[column]) * LENGTH_UNIT_UM for r in rows],
                    linestyle=styles[name], color=colour, lw=1.2,
                    label=RUNS[name][0] if column == "D_A/R" else None)
    ax.set_xlabel("stretching force (pN)")
    ax.set_ylabel("diameter (um)")
    ax.set_title("Red cell in optical tweezers: Skalak C = 10, "
                 "G_s = 5.3 uN/m, kappa = 2e-19 J", fontsize=10)
    ax.legend(fontsize=8, ncol=2)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.figure, dpi=120)
    print(f"\nwrote {args.figure}")


if __name__ == "__main__":
    main()
