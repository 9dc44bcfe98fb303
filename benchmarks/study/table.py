#!/usr/bin/env python3
"""Prints the runs kept in a study store as a Markdown table: the entries a
run overrides, its steady D_xy, D_xy over the first-order theory of its law,
theta/pi and the volume drift. Usage: benchmarks/study/table.py STORE [NAME ...]
"""
import glob
import os
import sys

from capsule_csv import summary_overrides


def read_summary(path):
    run = {"name": os.path.basename(path)[:-len(".summary")],
           "overrides": summary_overrides(path)}
    with open(path) as f:
        for line in f:
            words = line.split()
            if line.startswith("steady D_xy"):
                run["D"] = float(words[2])
            elif line.startswith("steady theta/pi"):
                run["theta"] = float(words[2])
            elif line.startswith("small-deformation D_xy"):
                run["theory"] = float(words[2])
            elif line.startswith("volume drift"):
                run["dV"] = float(words[5])
            elif line.startswith("time per step"):
                run["s_per_step"] = float(words[3])
    return run


def load(store, names=None):
    runs = [read_summary(p) for p in sorted(glob.glob(os.path.join(store, "*.summary")))]
    if names:
        order = {n: i for i, n in enumerate(names)}
        runs = sorted((r for r in runs if r["name"] in order), key=lambda r: order[r["name"]])
    return runs


def main():
    runs = load(sys.argv[1], sys.argv[2:])
    print("| run | overrides | D_xy | D_xy / theory | theta/pi | V/V0 - 1 | s/step |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for r in runs:
        o = "; ".join(f"{k.split('/')[-1]} {v}" for k, v in r["overrides"].items())
        print(f"| {r['name']} | {o} | {r['D']:.5f} | {r['D'] / r['theory']:.4f} | "
              f"{r['theta']:.4f} | {r['dV']:+.2e} | {r['s_per_step']:.3f} |")


if __name__ == "__main__":
    main()
