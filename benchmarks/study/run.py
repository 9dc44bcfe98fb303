#!/usr/bin/env python3
"""Runs the cases of a study file and keeps their results.

A study file (*.runs) has one run per line: a name, then entries that
override benchmarks/study/base.prm, as 'Subsection/Entry = value' separated
by ';' ('/Entry = value' for a top-level entry). Blank lines and lines starting with '#' are skipped. Each finished
run leaves NAME.summary (its overrides and summary.txt) and NAME.csv
(capsule.csv) in the store folder; a run whose summary exists is skipped
unless --force. --keep FOLDER keeps each run's output folder (fields,
checkpoint) as FOLDER/NAME instead of deleting it. Usage:
  benchmarks/study/run.py STUDY.runs STORE [--np N] [--exe PATH] [--force]
                          [--keep FOLDER] [--only NAME ...]
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

from parameter_text import with_overrides

HERE = os.path.dirname(os.path.abspath(__file__))


def read_runs(path):
    runs = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            name, _, rest = line.partition(" ")
            overrides = []
            for item in filter(None, (s.strip() for s in rest.split(";"))):
                key, eq, value = item.partition("=")
                if not eq or "/" not in key:
                    sys.exit(f"{path}:{number}: expected 'Subsection/Entry = "
                             f"value', got '{item}'")
                overrides.append((key.strip(), value.strip()))
            runs.append((name, overrides))
    return runs


def parameter_file(overrides, folder):
    """base.prm with the overrides applied and the output folder set."""
    with open(os.path.join(HERE, "base.prm")) as f:
        text = f.read()
    text = text.replace("set Problem", f"set Output folder = {folder}\nset Problem", 1)
    return with_overrides(text, overrides, "base.prm")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("study")
    parser.add_argument("store")
    parser.add_argument("--np", type=int, default=1)
    parser.add_argument("--exe", default=os.path.join(HERE, "..", "..",
                                                      "build", "capsule-ft"))
    parser.add_argument("--force", action="store_true")
    parser.add_argument("--keep")
    parser.add_argument("--only", nargs="*")
    args = parser.parse_args()
    os.makedirs(args.store, exist_ok=True)
    for name, overrides in read_runs(args.study):
        if args.only and name not in args.only:
            continue
        summary = os.path.join(args.store, name + ".summary")
        if os.path.exists(summary) and not args.force:
            continue
        work = tempfile.mkdtemp()
        folder = os.path.join(work, name)
        prm = os.path.join(work, name + ".prm")
        with open(prm, "w") as f:
            f.write(parameter_file(overrides, folder))
        command = [args.exe, prm]
        if args.np > 1:
            command = ["mpirun", "--allow-run-as-root", "--oversubscribe",
                       "-np", str(args.np)] + command
        print(f"== {name}: " + "; ".join(f"{k} = {v}" for k, v in overrides),
              flush=True)
        status = subprocess.call(command, stdout=open(folder + ".log", "w"),
                                 stderr=subprocess.STDOUT)
        result = os.path.join(folder, "summary.txt")
        if status != 0 or not os.path.exists(result):
            print(f"   failed (exit {status}); log: {folder}.log", flush=True)
            continue
        with open(summary + ".partial", "w") as out:
            for key, value in overrides:
                out.write(f"override {key} = {value}\n")
            out.write(f"ranks {args.np}\n")
            with open(result) as f:
                out.write(f.read())
        shutil.copy(os.path.join(folder, "capsule.csv"),
                    os.path.join(args.store, name + ".csv"))
        os.replace(summary + ".partial", summary)
        with open(summary) as f:
            values = {l.split()[0] + " " + l.split()[1]: l.split()[2]
                      for l in f if l.startswith(("steady", "volume"))}
        print(f"   D_xy {values.get('steady D_xy')}  theta/pi "
              f"{values.get('steady theta/pi')}", flush=True)
        if args.keep:
            os.makedirs(args.keep, exist_ok=True)
            kept = os.path.join(args.keep, name)
            if os.path.exists(kept):
                shutil.rmtree(kept)
            shutil.move(folder, kept)
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
