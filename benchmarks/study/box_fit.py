#!/usr/bin/env python3
"""The box's share of D_xy (benchmarks/study/box.runs): prints the runs of a
store as a table (the steady D_xy and D_profile, means over the summary's
window), then per capillary number fits the walls series (half-gap H at the
20R vorticity period) and the period series (period P with walls at +-10R)
each to D = D_inf + c / s^3, the decay of a stresslet's image field, and
sums the two corrections: D_unbounded = D(H 10, P 20) - c_H / 10^3 - c_P /
20^3. The x period (10R) is not varied.
Usage: box_fit.py STORE
"""
import os
import sys

from capsule_csv import read_columns


def steady(store, name):
    """Mean D_xy and D_profile over t in [4, 5], or None."""
    path = os.path.join(store, name + ".csv")
    if not os.path.exists(path):
        return None
    t, d, p = read_columns(path, "t", "D_xy", "D_profile")
    late = [k for k, s in enumerate(t) if 4 <= s <= 5 + 1e-9]
    return (sum(d[k] for k in late) / len(late),
            sum(p[k] for k in late) / len(late))


def fit(points):
    """Least squares D = a + c / s^3 through (s, D) pairs; (a, c, worst
    residual)."""
    xs = [1. / s ** 3 for s, _ in points]
    ys = [d for _, d in points]
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    c = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum(
        (x - mx) ** 2 for x in xs)
    a = my - c * mx
    worst = max(abs(a + c * x - y) for x, y in zip(xs, ys))
    return a, c, worst


def main():
    store = sys.argv[1]
    print("| eps | box (x, y, z) | walls | vorticity period | D_xy | D_profile |")
    print("| --- | --- | --- | --- | --- | --- |")
    for eps in ("0.15", "0.6"):
        values = {}
        for y, z in ((10, 5), (10, 20), (15, 20), (20, 20), (20, 10), (20, 5)):
            s = steady(store, f"box_e{eps}_10_{y}_{z}")
            if s is None:
                continue
            values[(y, z)] = s
            print(f"| {eps} | 10, {y}, {z} | +-{y / 2:g} | {z} | {s[0]:.4f} | "
                  f"{s[1]:.4f} |")
        walls = [(y / 2, values[(y, 20)][0]) for y in (10, 15, 20)
                 if (y, 20) in values]
        periods = [(z, values[(20, z)][0]) for z in (5, 10, 20)
                   if (20, z) in values]
        if len(walls) < 3 or len(periods) < 3 or (20, 20) not in values:
            print(f"eps {eps}: series incomplete")
            continue
        _, c_h, r_h = fit(walls)
        _, c_p, r_p = fit(periods)
        unbounded = values[(20, 20)][0] - c_h / 10 ** 3 - c_p / 20 ** 3
        base = values.get((10, 5), (float("nan"),))[0]
        print(f"eps {eps}: walls c = {c_h:.4f} (worst residual {r_h:.1e}), "
              f"period c = {c_p:.4f} (worst residual {r_p:.1e}); "
              f"unbounded D_xy {unbounded:.4f}; the paper's box 10 x 10 x 5 "
              f"is {base / unbounded - 1:+.2%} from it")


if __name__ == "__main__":
    main()
