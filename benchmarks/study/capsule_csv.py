"""The columns of a run's capsule.csv (as the study store keeps it) by
their header names, without the units: read_columns(path, "t", "D_xy");
a column's mean over a window of time: window_mean(path, (2, 3)); and a
value of its summary: summary_value(path, "steady D_xy")."""
import csv


def read_columns(path, *names):
    with open(path) as f:
        rows = list(csv.reader(f))
    bare = [h.split(" [")[0] for h in rows[0]]
    index = [bare.index(n) for n in names]
    return [[float(r[i]) for r in rows[1:]] for i in index]


def window_mean(path, window, column="D_xy"):
    """Mean of @p column over the samples with t in @p window (ends
    included), or None if the run does not reach the window's end."""
    t, v = read_columns(path, "t", column)
    late = [x for s, x in zip(t, v) if window[0] - 1e-9 <= s <= window[1] + 1e-9]
    if not late or t[-1] < window[1] - 1e-9:
        return None
    return sum(late) / len(late)


def summary_value(path, key):
    """The number after @p key on its line of a NAME.summary file."""
    with open(path) as f:
        for line in f:
            if line.startswith(key):
                return float(line[len(key):].split()[0])
    raise KeyError(f"{key} not in {path}")


def summary_overrides(path):
    """The run file's overrides a NAME.summary records ("override KEY =
    VALUE" lines), as a dict KEY: VALUE."""
    entries = {}
    with open(path) as f:
        for line in f:
            if line.startswith("override "):
                key, _, value = line[len("override "):].partition(" = ")
                entries[key.strip()] = value.strip()
    return entries
