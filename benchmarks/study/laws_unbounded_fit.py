#!/usr/bin/env python3
"""Skalak (C = 1 and 10) and NH at lambda = 0.2 and 5 carried to the
unbounded Stokes problem (issue 30), as nh_sweep_fit.py carries NH at
lambda = 1: D_xy at h -> 0 in the 10R x 20R x 10R box, then the box's
corrections measured for the same case at h = 10R/64.

The grid: Skalak's three grids (skalak_grid.runs; order 1 and the observed
order where it is >= 0.5, else D0 + a h + b h^2: the errors may cancel),
lambda's two (viscosity_ratio.runs; order 1 to 1.5); the middle of the
extrapolations with their half-spread as the bar, not below nh_sweep_fit's
FLOOR. The box where 20R, 40R, the walls and the z period ran (Skalak):
as box_large_fit.correction (the x period's 40R value, x_period_fit.x_limit,
the s^-3 tails of the walls and the z period, each tail beyond the larger
box taken as large as itself); for lambda the x period through its own
20R and 40R runs (x_limit) where 40R ran, and where only 20R ran the
10R -> 20R step scaled by a ratio of the whole correction to that step:
the same lambda's own where its 40R period ran at another eps (lambda = 5
reaches further than NH), else NH lambda = 1's at the same eps
(x_period.runs); the part beyond 20R as its bar. Carried to h -> 0 where
the 20R period also ran at 10R/96 (x_period_fit.scaled_to_grid); elsewhere
the largest change that carrying made where measured (NH and Skalak) is
added to the bar. lambda's walls and z period as Skalak's where their runs
exist (+-15R, 20R), else nh_sweep_fit's YZ as the bar.
theta/pi: the finest grid's value extrapolated at order 1 (the change as
its bar), plus the larger boxes' measured shift.
With FIGURE, draws the unbounded D_xy and theta/pi against eps beside NH
lambda = 1's unbounded D_xy (nh_sweep_fit), the paper's Fig. 6 in the
unbounded Stokes problem.
Usage: laws_unbounded_fit.py SKALAK_GRID SKALAK_BOX VR_STORE NH_STORE X_STORE
                             GRID_STORE [FIGURE]
"""
import os
import sys

from box_large_fit import BOXES, cubic_tail, window_means
from capsule_csv import summary_value
import nh_sweep_fit
from nh_sweep_fit import FLOOR, YZ, linear_quadratic
from stokes_fit import extrapolate, observed_order, two_grid
from x_period_fit import scaled_to_grid, tail, x_limit

SKALAK = (("1", "0.15"), ("1", "0.3"), ("1", "0.6"), ("10", "0.3"),
          ("10", "0.6"))
# lambda, eps, the run names at 10R/64, 10R/96, the 20R and the 40R period,
# the walls at +-15R and the z period 20R (each read where it exists), and
# the window: lambda = 5 swings slowly and is compared late.
LAMBDAS = (("0.2", "0.3", ("vr_l0.2_e0.3_64", "vr_l0.2_e0.3_96",
                           "vr_l0.2_e0.3_64_x20", None,
                           "vr_l0.2_e0.3_64_y30", "vr_l0.2_e0.3_64_z20"),
            (4.8, 6.)),
           ("0.2", "0.6", ("vr_l0.2_e0.6_64", "vr_l0.2_e0.6_96",
                           "vr_l0.2_e0.6_64_x20", "vr_l0.2_e0.6_64_x40",
                           "vr_l0.2_e0.6_64_y30", "vr_l0.2_e0.6_64_z20"),
            (4.8, 6.)),
           ("5", "0.3", ("vr_l5_e0.3_64_dt2e-2", "vr_l5_e0.3_96_dt2e-2",
                         "vr_l5_e0.3_64_dt2e-2_x20",
                         "vr_l5_e0.3_64_dt2e-2_x40",
                         "vr_l5_e0.3_64_dt2e-2_y30",
                         "vr_l5_e0.3_64_dt2e-2_z20"), (15., 20.)),
           ("5", "0.6", ("vr_l5_e0.6_64_dt2e-2", "vr_l5_e0.6_96_dt2e-2",
                         "vr_l5_e0.6_64_dt2e-2_x20",
                         "vr_l5_e0.6_64_dt2e-2_x40",
                         "vr_l5_e0.6_64_dt2e-2_y30",
                         "vr_l5_e0.6_64_dt2e-2_z20"), (15., 20.)))


def steady(summary):
    """The summary's steady D_xy and theta/pi, or None if missing."""
    if not os.path.exists(summary):
        return None
    return (summary_value(summary, "steady D_xy"),
            summary_value(summary, "steady theta/pi"))


def grid_limit(d, h):
    """The middle and half-width of the h -> 0 extrapolations through
    (d, h): two grids as nh_sweep_fit.two_grid_interval, three at order 1
    and the observed order, or the linear-quadratic fit where there is no
    order; the order used (or None)."""
    if len(d) == 2:
        return nh_sweep_fit.two_grid_interval(*d)[1:] + (None,)
    p = observed_order(d, h)
    values = [extrapolate(d, h, 1.)]
    if p is not None and p >= 0.5:
        values.append(extrapolate(d, h, p))
    else:
        # No order: the errors of either sign may cancel (nh_sweep_fit).
        values.append(linear_quadratic(d, h))
        p = None
    mid = 0.5 * (min(values) + max(values))
    return mid, max(0.5 * (max(values) - min(values)), FLOOR * mid), p


def x_from_20r(d10, d20, ratio):
    """The x period's factor D(L -> inf) / D(10R) and its relative bar where
    only 20R ran: @p ratio = (whole correction, 10R -> 20R step) measured
    elsewhere scales the step, the part beyond 20R as the bar."""
    step = d20 / d10 - 1.
    whole = step * ratio[0] / ratio[1]
    return 1. + whole, abs(whole - step)


def own_ratio(base, box):
    """(whole x correction, 10R -> 20R step) of a case whose 40R period ran,
    from the 10R/64 D_xy @p base and the box runs' (D_xy, theta/pi)."""
    x_inf = x_limit([base, box["x20"][0], box["x40"][0]])[0]
    return x_inf / base - 1., box["x20"][0] / base - 1.


def nh_ratio(x_store, grid_store, eps):
    """NH lambda = 1's whole x correction and its 10R -> 20R step at @p eps."""
    d, _, limit, _ = tail(x_store, grid_store, eps)
    return limit / d[0] - 1., d[1] / d[0] - 1.


def carried(fx, x_bar, base, x20, base96, x20_96):
    """scaled_to_grid where the 96-cell 20R run exists: (factor, bar, the
    relative change the carrying made), else (fx, x_bar, None)."""
    if base96 is None or x20_96 is None:
        return fx, x_bar, None
    at0, bar0, _ = scaled_to_grid(fx, x_bar, x20 / base - 1.,
                                  x20_96 / base96 - 1.)
    return at0, bar0, abs(at0 - fx) / abs(fx - 1.)


def cases(sk_grid, sk_box, vr):
    """(label, eps, the grids' (D_xy, theta/pi), their h, the 64-cell box
    runs' (D_xy, theta/pi) or None, the 96-cell 20R run's or None)."""
    h = [10. / n for n in (64, 96, 128)]
    for c, eps in SKALAK:
        name = f"skg{c}_e{eps}"
        grids = [steady(os.path.join(sk_grid, f"{name}_{n}.summary"))
                 for n in (64, 96, 128)]
        box = {k: steady(os.path.join(sk_box, f"{name}_64_{k}.summary"))
               for k in BOXES}
        if None in grids or box["x20"] is None:
            print(f"Skalak C = {c}, eps {eps}: runs missing")
            continue
        yield (f"Skalak C = {c}", eps, grids, h, box,
               steady(os.path.join(sk_box, f"{name}_96_x20.summary")))
    for lam, eps, names, window in LAMBDAS:
        runs = [window_means(os.path.join(vr, n + ".csv"), window)
                if n else None for n in names]
        if None in runs[:3]:
            print(f"NH lambda = {lam}, eps {eps}: runs missing")
            continue
        yield (f"NH lambda = {lam} ([{window[0]:g}, {window[1]:g}])", eps,
               runs[:2], h[:2], dict(zip(("x20", "x40", "y30", "z20"), runs[2:])),
               None)


def estimate(label, eps, grids, h, box, x96, ratio):
    """One case's h -> 0 value, box corrections and unbounded value (a
    dict); @p ratio: the (whole x correction, 10R -> 20R step) that scales
    the 20R step where 40R did not run. The x bar still lacks the
    carrying's share where x96 is None."""
    d = [g[0] for g in grids]
    e = {"label": label, "eps": eps, "d": d}
    e["mid"], e["half"], e["p"] = grid_limit(d, h)
    base = grids[0]
    if box.get("x40"):
        x_inf, x_bar = x_limit([base[0], box["x20"][0], box["x40"][0]])
        fx, x_bar = x_inf / base[0], x_bar / base[0]
        largest = ["x40"]
    else:
        fx, x_bar = x_from_20r(base[0], box["x20"][0], ratio)
        largest = ["x20"]
    if box.get("y30") and box.get("z20"):
        y_inf = cubic_tail(base[0], box["y30"][0], 10., 15.)
        z_inf = cubic_tail(base[0], box["z20"][0], 10., 20.)
        e["cy"], e["cz"] = y_inf / base[0] - 1., z_inf / base[0] - 1.
        # Each tail beyond the larger box taken as large as itself, as
        # box_large_fit.correction does.
        e["yz_bar"] = (abs(y_inf - box["y30"][0]) +
                       abs(z_inf - box["z20"][0])) / base[0]
        largest += ["y30", "z20"]
    else:
        e["cy"] = e["cz"] = None
        e["yz_bar"] = YZ
    shift = sum(box[k][1] - base[1] for k in largest)
    e["fx"], e["x_bar"], e["x_carry"] = carried(
        fx, x_bar, base[0], box["x20"][0], grids[1][0], x96[0] if x96 else None)
    # theta/pi: the finest grid at order 1, plus the largest boxes' shifts.
    th = [g[1] for g in grids]
    e["th"], e["shift"] = th[-1], shift
    e["th0"] = extrapolate(th, h, 1.) if len(th) == 3 else two_grid(*th, 1.)
    return e


def draw(rows, nh, figure):
    """Unbounded D_xy and theta/pi against eps, one series per case, with
    their bars; NH lambda = 1's unbounded D_xy beside them."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax_d, ax_t) = plt.subplots(1, 2, figsize=(10, 4))
    eps = [k for k, v in nh.items() if v and "unbounded" in v]
    ax_d.errorbar([float(k) for k in eps], [nh[k]["unbounded"] for k in eps],
                  [nh[k]["bar"] for k in eps], fmt="ko-", capsize=3,
                  label="NH, lambda = 1")
    for label in dict.fromkeys(e["label"] for e in rows):
        series = sorted(((float(e["eps"]), e) for e in rows
                         if e["label"] == label), key=lambda p: p[0])
        x = [p[0] for p in series]
        name = label.split(" (")[0]
        ax_d.errorbar(x, [p[1]["unbounded"] for p in series],
                      [p[1]["bar"] for p in series], fmt="o-", capsize=3,
                      label=name)
        ax_t.errorbar(x, [p[1]["th0"] + p[1]["shift"] for p in series],
                      [abs(p[1]["th0"] - p[1]["th"]) for p in series],
                      fmt="o-", capsize=3, label=name)
    ax_d.set_ylabel("D_xy, unbounded Stokes, h -> 0")
    ax_t.set_ylabel("theta / pi, unbounded Stokes, h -> 0")
    for ax in (ax_d, ax_t):
        ax.set_xlabel("eps = mu gamma_dot R / G_s")
        ax.grid(alpha=0.3)
    ax_d.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(figure, dpi=120)
    print(f"wrote {figure}")


def main(sk_grid, sk_box, vr, nh_store, x_store, grid_store, figure=None):
    nh = {eps: nh_sweep_fit.estimate(nh_store, eps, (x_store, grid_store))
          for eps in ("0.15", "0.3", "0.6")}
    found = list(cases(sk_grid, sk_box, vr))
    # Each case's own x ratio where its 40R period ran (for a lambda that
    # ran it at several eps, the last), for its eps where 40R did not run.
    own = {c[0]: own_ratio(c[2][0][0], c[4]) for c in found if c[4].get("x40")}
    rows = [estimate(*c, own.get(c[0]) or nh_ratio(x_store, grid_store, c[1]))
            for c in found]
    changes = [e["x_carry"] for e in list(nh.values()) + rows
               if e and e.get("x_carry") is not None]
    worst = max(changes) if changes else 0.
    print("| case | eps | D_xy on the grids | h -> 0 in the box | x period | "
          "walls, z period | unbounded D_xy | theta/pi finest -> h -> 0 | "
          "box shift | theta/pi unbounded |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for e in rows:
        if e["x_carry"] is None:
            e["x_bar"] += worst * abs(e["fx"] - 1.)
        walls = (f"{100 * e['cy']:+.2f}%, {100 * e['cz']:+.2f}%"
                 if e["cy"] is not None else f"not run (+-{100 * YZ:.1f}%)")
        factor = e["fx"] + (e["cy"] or 0.) + (e["cz"] or 0.)
        e["unbounded"] = unbounded = e["mid"] * factor
        e["bar"] = bar = (e["half"] * factor +
                          (e["x_bar"] + e["yz_bar"]) * unbounded)
        order = f", order {e['p']:.2f}" if e["p"] else ""
        print(f"| {e['label']} | {e['eps']} | " +
              " / ".join(f"{x:.5f}" for x in e["d"]) +
              f" | {e['mid']:.4f} +- {100 * e['half'] / e['mid']:.2f}%{order} "
              f"| {100 * (e['fx'] - 1):+.2f}% +- {100 * e['x_bar']:.2f}% | "
              f"{walls} | **{unbounded:.4f} +- {bar:.4f}** "
              f"(+-{100 * bar / unbounded:.2f}%) | {e['th']:.4f} -> "
              f"{e['th0']:.4f} +- {abs(e['th0'] - e['th']):.4f} | "
              f"{e['shift']:+.4f} | {e['th0'] + e['shift']:.4f} |")
    print(f"\nthe x period's carrying to h -> 0 changed its correction by at "
          f"most {100 * worst:.0f}% where it was measured (NH at eps "
          + ", ".join(k for k, v in nh.items() if v and "x_carry" in v) +
          "; Skalak where its 20R period ran at 10R/96); that share is added "
          "to the bar elsewhere")
    if figure:
        draw(rows, nh, figure)


if __name__ == "__main__":
    if len(sys.argv) not in (7, 8):
        sys.exit(__doc__)
    main(*sys.argv[1:])
