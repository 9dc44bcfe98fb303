"""The columns of a run's capsule.csv (as the study store keeps it) by
their header names, without the units: read_columns(path, "t", "D_xy");
and a value of its summary: summary_value(path, "steady D_xy")."""
import csv


def read_columns(path, *names):
    with open(path) as f:
        rows = list(csv.reader(f))
    bare = [h.split(" [")[0] for h in rows[0]]
    index = [bare.index(n) for n in names]
    return [[float(r[i]) for r in rows[1:]] for i in index]


def summary_value(path, key):
    """The number after @p key on its line of a NAME.summary file."""
    with open(path) as f:
        for line in f:
            if line.startswith(key):
                return float(line[len(key):].split()[0])
    raise KeyError(f"{key} not in {path}")
