"""The columns of a run's capsule.csv (as the study store keeps it) by
their header names, without the units: read_columns(path, "t", "D_xy")."""
import csv


def read_columns(path, *names):
    with open(path) as f:
        rows = list(csv.reader(f))
    bare = [h.split(" [")[0] for h in rows[0]]
    index = [bare.index(n) for n in names]
    return [[float(r[i]) for r in rows[1:]] for i in index]
