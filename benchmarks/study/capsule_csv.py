"""The benchmark scripts' readers of what a run writes. A CSV file's rows
as dicts by their full headers: read_rows(path); every column of a
capsule.csv (as the study store keeps it) by its header name without the
units: read_table(path)["D_xy"], or some of them: read_columns(path, "t",
"D_xy"); a column's mean over a window of time: window_mean(path, (2, 3));
and a value of its summary: summary_value(path, "steady D_xy")."""
import csv


def read_rows(path):
    """The rows of a CSV file as dicts keyed by the full header (strings),
    the lines starting with '#' (a file's notes) left out."""
    with open(path) as f:
        return list(csv.DictReader(line for line in f
                                   if not line.startswith("#")))


def read_table(path):
    """Every column of a capsule.csv as floats, keyed by its header name
    without the unit ('t', 'D_xy', 'theta/pi', ...)."""
    with open(path) as f:
        rows = list(csv.reader(f))
    bare = [h.split(" [")[0] for h in rows[0]]
    return {h: [float(r[i]) for r in rows[1:]] for i, h in enumerate(bare)}


def read_columns(path, *names):
    table = read_table(path)
    return [table[n] for n in names]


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
