"""Tables and plots of benchmarks/paper_cases.sh runs.

Usage: plot_paper_cases.py STORE TABLE.md PLOT.png
Reads STORE/CASE.summary (the run's settings and summary.txt) and
STORE/CASE.csv (capsule.csv) for every case run so far.
"""
import csv
import datetime
import glob
import os
import re
import sys


def parse_summary(path):
    values = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"set (.+?)\s*=\s*(.+)", line.strip())
            if m:
                values[m.group(1)] = m.group(2)
                continue
            for key, label in (("D", "steady D_xy"), ("theta", "steady theta/pi"),
                               ("ttp", "tank-treading period"),
                               ("drift", "volume drift V/V0 - 1"),
                               ("per_step", "time per step"), ("steps", "steps"),
                               ("ranks", "ranks")):
                if line.startswith(label):
                    rest = line[len(label):].split()
                    values[key] = rest[0] if rest else ""
                    if key == "D":
                        values["window"] = line.split("(", 1)[1].rstrip(")\n")
    return values


def theory(v):
    """First-order small-deformation D_xy, as the run's summary.txt gives
    it (FrontTrackingSimulation: small_deformation_estimate)."""
    eps = float(v.get("Capillary number", "nan"))
    law = v.get("Constitutive law", "")
    lam = float(v.get("Viscosity ratio", "1"))
    flow = v.get("Imposed flow")
    if law == "drop":  # Taylor (1932)
        d = eps * (19.0 * lam + 16.0) / (16.0 * lam + 16.0)
    elif law == "skalak":  # Barthes-Biesel, nu_s = C / (1 + C)
        c = float(v.get("Skalak C", "1"))
        d = 1.25 * (2.0 + 3.0 * c) / (1.0 + 2.0 * c) * eps
    elif law == "neo-hookean":
        d = 25.0 * eps / 12.0
    else:
        return None
    if flow == "planar extension":
        return 2.0 * d
    return d if flow == "simple shear" else None


def main(store, table, plot):
    cases = sorted(os.path.basename(p)[:-8] for p in glob.glob(store + "/*.summary"))
    rows = [(c, parse_summary(f"{store}/{c}.summary")) for c in cases]
    for c, v in rows:
        with open(f"{store}/{c}.csv") as f:
            data = [(float(r[1]), float(r[0])) for r in list(csv.reader(f))[1:]]
        d, t = max(data)
        v["peak"] = f"{d:.4f} (t = {t:g})"
    out = [
        "# The paper's cases",
        "",
        f"Written by `benchmarks/paper_cases.sh` (last on {datetime.date.today()}); "
        "each row is one run on the ranks given, its settings as listed "
        "(96 x 96 x 48 and 2562 nodes unless the cells say otherwise; grid: the "
        "fluid's `Grid arrangement`, finite difference FFT pressure). Steady "
        "values are means over the last quarter of the run (window in the "
        "run's summary). Small-deformation theory, first order (Barthes-Biesel "
        "and Rallison; independent of lambda): NH D_xy = 25 eps/12, Skalak "
        "5 (2 + 3C) eps/(4 (1 + 2C)) (the paper prints it without the 5/4, "
        "inconsistent with NH at C = 1), theta/pi -> 0.25; for the drop "
        "(eps = Ca) Taylor's Ca (19 lambda + 16)/(16 lambda + 16); planar "
        "extension twice the shear value; valid only for small eps. Tank-treading period: 4 pi = 12.57 for a rigid "
        "sphere. s/step depends on the ranks and on what else ran on the "
        "machine (doc/benchmarks/capsule_step.md has quiet timings). Per-run "
        "data: `doc/benchmarks/paper_cases/`.",
        "",
        "| case | law | eps | lambda | grid | dt | t_end | cells | D_xy | peak D_xy | theory | theta/pi | TTP | V/V0 - 1 | ranks | s/step |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for c, v in rows:
        t = theory(v)
        law = v.get("Constitutive law", "")
        if law == "skalak":
            law += f" C={v.get('Skalak C', '')}"
        out.append("| " + " | ".join([
            c, law, v.get("Capillary number", ""), v.get("Viscosity ratio", "1"),
            # Runs from before the staggered grid have no such line.
            v.get("Grid arrangement", "collocated"),
            v.get("Time step", ""), v.get("End time", ""),
            v.get("Cells", "").replace(",", " x").replace("  ", " "),
            v.get("D", ""), v.get("peak", "-"), f"{t:.4f}" if t else "-",
            v.get("theta", ""),
            v.get("ttp", "") if v.get("ttp", "") != "not" else "n/a",
            # Summaries without the ranks line are from runs on 2 ranks.
            v.get("drift", ""), v.get("ranks", "2"), v.get("per_step", "")]) + " |")
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        out += ["", "(matplotlib is missing: no plot.)"]
        plt = None
    if plt is not None and rows:
        fig, ax = plt.subplots(1, 3, figsize=(15, 4.2))
        # One line per grid arrangement: the series may mix runs of both.
        nh_all = [(float(v["Capillary number"]), float(v["D"]),
                   float(v["theta"]), v.get("Grid arrangement", "collocated"))
                  for c, v in rows
                  if v.get("Constitutive law") == "neo-hookean"
                  and v.get("Viscosity ratio", "1") == "1"
                  and v.get("Imposed flow") == "simple shear" and v.get("D")]
        for grid, marker in (("staggered", "o-"), ("collocated", "s:")):
            nh = sorted(r for r in nh_all if r[3] == grid)
            if nh:
                e = [r[0] for r in nh]
                ax[0].plot(e, [r[1] for r in nh], marker, label=f"NH, {grid}")
                ax[1].plot(e, [r[2] for r in nh], marker, label=f"NH, {grid}")
        if nh_all:
            top = min(max(r[0] for r in nh_all), 0.3)
            ax[0].plot([0, top], [0, 25 * top / 12], "k--",
                       label="25 eps/12 (small deformation)")
            ax[1].axhline(0.25, color="k", ls="--", label="pi/4 (eps -> 0)")
        # The other shear cases as single points.
        for c, v in rows:
            if (v.get("Imposed flow") != "simple shear" or not v.get("D") or
                    (v.get("Constitutive law") == "neo-hookean"
                     and v.get("Viscosity ratio", "1") == "1")):
                continue
            e = float(v["Capillary number"])
            for k, key in ((0, "D"), (1, "theta")):
                ax[k].plot([e], [float(v[key])], "s", label=c)
        ax[0].set_xlabel("eps")
        ax[0].set_ylabel("steady D_xy")
        ax[0].legend()
        ax[1].set_xlabel("eps")
        ax[1].set_ylabel("steady theta/pi")
        ax[1].legend()
        for c, v in rows:
            with open(f"{store}/{c}.csv") as f:
                data = list(csv.reader(f))[1:]
            ax[2].plot([float(r[0]) for r in data], [float(r[1]) for r in data],
                       label=c)
        ax[2].set_xlabel("gamma_dot t")
        ax[2].set_ylabel("D_xy")
        ax[2].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(plot + ".partial.png", dpi=110)
        os.replace(plot + ".partial.png", plot)
        out += ["", f"![D_xy and theta against eps, D_xy(t)]({os.path.basename(plot)})"]
    with open(table + ".partial", "w") as f:
        f.write("\n".join(out) + "\n")
    os.replace(table + ".partial", table)


if __name__ == "__main__":
    main(*sys.argv[1:4])
