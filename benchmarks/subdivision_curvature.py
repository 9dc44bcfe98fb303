#!/usr/bin/python3
"""Would subdivision elements give a bending force that converges pointwise?

A measurement before an implementation (issue 31, doc/membrane.md): the mean
curvature of the Loop subdivision surface whose control points are the
membrane's nodes, against the exact one, on

  1. the icosphere (ShellMeshFactory's recursive midpoint-and-normalize
     construction) on the unit sphere and stretched onto the spheroid
     1 : 1 : 1.6 of tests/bending_force_test.cc, levels 2 to 6;
  2. a control: a smooth periodic surface z = f(x, y) sampled on a regular
     triangular lattice (every node of valence 6, the lattice a smooth map
     of the plane), four resolutions.

Only regular patches (three vertices of valence 6) are evaluated: there the
limit surface is the quartic box spline of the 12 control points (Stam 1998,
the numbering of Cirak, Ortiz & Schroeder 2000), so no irregular-vertex
evaluation is needed to see the trend. H is taken at the six points of a
degree-4 triangle rule in each patch and compared with the exact H at the
same polar angle (icosphere) or the same (x, y) (control); and the lattice's
own smoothness: the tangential second difference of the nodes along lattice
lines, bounded for a smooth map of the plane. The bending force
takes two more derivatives than H: where H does not converge pointwise, the
force cannot. Prints a table and, with --figure, draws it. Usage:
  benchmarks/subdivision_curvature.py [--figure doc/subdivision_curvature.png]
"""
import argparse
import math

import numpy as np

# Degree-4 rule on the triangle (Dunavant): (v, w) and weights summing to 1.
A, B = 0.445948490915965, 0.091576213509771
POINTS = [(A, A), (1 - 2 * A, A), (A, 1 - 2 * A),
          (B, B), (1 - 2 * B, B), (B, 1 - 2 * B)]


def box_spline(v, w):
    """The 12 quartic box-spline basis functions at (v, w), u = 1 - v - w;
    the patch's corners are nodes 4 (u = 1), 7 (v = 1) and 8 (w = 1)."""
    u = 1 - v - w
    return np.array([
        u**4 + 2*u**3*v,
        u**4 + 2*u**3*w,
        u**4 + 2*u**3*w + 6*u**3*v + 6*u**2*v*w + 12*u**2*v**2 + 6*u*v**2*w
        + 6*u*v**3 + 2*v**3*w + v**4,
        6*u**4 + 24*u**3*w + 24*u**2*w**2 + 8*u*w**3 + w**4 + 24*u**3*v
        + 60*u**2*v*w + 36*u*v*w**2 + 6*v*w**3 + 24*u**2*v**2 + 36*u*v**2*w
        + 12*v**2*w**2 + 8*u*v**3 + 6*v**3*w + v**4,
        u**4 + 6*u**3*w + 12*u**2*w**2 + 6*u*w**3 + w**4 + 2*u**3*v
        + 6*u**2*v*w + 6*u*v*w**2 + 2*v*w**3,
        2*u*v**3 + v**4,
        u**4 + 6*u**3*w + 12*u**2*w**2 + 6*u*w**3 + w**4 + 8*u**3*v
        + 36*u**2*v*w + 36*u*v*w**2 + 8*v*w**3 + 24*u**2*v**2 + 60*u*v**2*w
        + 24*v**2*w**2 + 24*u*v**3 + 24*v**3*w + 6*v**4,
        u**4 + 8*u**3*w + 24*u**2*w**2 + 24*u*w**3 + 6*w**4 + 6*u**3*v
        + 36*u**2*v*w + 60*u*v*w**2 + 24*v*w**3 + 12*u**2*v**2 + 36*u*v**2*w
        + 24*v**2*w**2 + 6*u*v**3 + 8*v**3*w + v**4,
        2*u*w**3 + w**4,
        2*v**3*w + v**4,
        2*u*w**3 + w**4 + 6*u*v*w**2 + 6*v*w**3 + 6*u*v**2*w + 12*v**2*w**2
        + 2*u*v**3 + 6*v**3*w + v**4,
        w**4 + 2*v*w**3]) / 12


def basis_derivatives(v, w, e=1e-2):
    """Values, first and second derivatives of the basis in (v, w). The
    stencils are exact for polynomials of degree 4, so only round-off
    (~1e-12) remains."""
    f = box_spline
    d1 = lambda dv, dw: (8 * (f(v + e*dv, w + e*dw) - f(v - e*dv, w - e*dw))
                         - (f(v + 2*e*dv, w + 2*e*dw)
                            - f(v - 2*e*dv, w - 2*e*dw))) / (12 * e)
    d2 = lambda dv, dw: (-f(v + 2*e*dv, w + 2*e*dw) + 16 * f(v + e*dv, w + e*dw)
                         - 30 * f(v, w) + 16 * f(v - e*dv, w - e*dw)
                         - f(v - 2*e*dv, w - 2*e*dw)) / (12 * e * e)
    vw = (d2(1, 1) - d2(1, 0) - d2(0, 1)) / 2
    return f(v, w), d1(1, 0), d1(0, 1), d2(1, 0), vw, d2(0, 1)


BASIS = [basis_derivatives(*p) for p in POINTS]


def regular_patches(triangles, n_nodes):
    """The 12 control points of each regular patch, in box_spline()'s order,
    from the oriented triangles of a closed mesh."""
    opposite = {}
    for i, j, k in triangles:
        opposite[(i, j)], opposite[(j, k)], opposite[(k, i)] = k, i, j
    valence = np.zeros(n_nodes, int)
    for i, j in opposite:
        valence[i] += 1

    def across(p, q, r):
        """The third vertex of the triangle on edge (p, q) that is not r."""
        s = opposite[(p, q)]
        return opposite[(q, p)] if s == r else s

    patches = []
    for a, b, c in triangles:
        if valence[a] != 6 or valence[b] != 6 or valence[c] != 6:
            continue
        n3, n5, n11 = opposite[(b, a)], opposite[(a, c)], opposite[(c, b)]
        patches.append([across(a, n3, b), across(a, n5, c), n3, a, n5,
                        across(b, n3, a), b, c, across(c, n5, a),
                        across(b, n11, c), n11, across(c, n11, b)])
    return np.array(patches)


def limit_points(control, patches):
    """Positions and the mean curvature H (> 0 on a sphere for outward
    triangles) of the limit surface at every rule point of every patch."""
    Q = control[patches]                     # patches x 12 x 3
    x, H = [], []
    for N, Nv, Nw, Nvv, Nvw, Nww in BASIS:
        p, xv, xw = (np.einsum("a,pad->pd", b, Q) for b in (N, Nv, Nw))
        xvv, xvw, xww = (np.einsum("a,pad->pd", b, Q) for b in (Nvv, Nvw, Nww))
        n = np.cross(xv, xw)
        n /= np.linalg.norm(n, axis=1)[:, None]
        E, F, G = (np.sum(s * t, axis=1) for s, t in ((xv, xv), (xv, xw), (xw, xw)))
        L, M, N2 = (np.sum(s * n, axis=1) for s in (xvv, xvw, xww))
        x.append(p)
        H.append(-(E * N2 - 2 * F * M + G * L) / (2 * (E * G - F * F)))
    return np.concatenate(x), np.concatenate(H)


def icosphere(level):
    """ShellMeshFactory::icosphere's construction (the same nodes)."""
    t = (1 + 5 ** 0.5) / 2
    points = [np.array(p, float) / np.linalg.norm(p) for p in (
        (-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
        (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1),
        (-t, 0, 1))]
    triangles = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11),
                 (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
                 (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
                 (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(level):
        middle = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                p = points[a] + points[b]
                points.append(p / np.linalg.norm(p))
                middle[key] = len(points) - 1
            return middle[key]
        refined = []
        for a, b, c in triangles:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            refined += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        triangles = refined
    return np.array(points), triangles


def spheroid_mean_curvature(x, a, c):
    u = np.arctan2(np.hypot(x[:, 0] / a, x[:, 1] / a), x[:, 2] / c)
    q = a * a * np.cos(u) ** 2 + c * c * np.sin(u) ** 2
    return 0.5 * (a * c / q ** 1.5 + c / (a * np.sqrt(q)))


def mean_edge(x, triangles):
    t = np.array(triangles)
    return np.mean([np.linalg.norm(x[t[:, i]] - x[t[:, (i + 1) % 3]], axis=1)
                    for i in range(3)])


def icosphere_errors(a, c, levels):
    rows = []
    for level in levels:
        nodes, triangles = icosphere(level)
        x = nodes * np.array([a, a, c])
        patches = regular_patches(triangles, len(x))
        p, H = limit_points(x, patches)
        error = np.abs(H / spheroid_mean_curvature(p, a, c) - 1)
        rows.append((level, mean_edge(x, triangles), error))
    return rows


def lattice_errors(sizes, amplitude=0.15):
    """z = amplitude (cos 2 pi q1.r + cos 2 pi q2.r) on the n x n periodic
    triangular lattice of unit period cell, q1, q2 its reciprocal vectors:
    periodic on the lattice, smooth, every node of valence 6."""
    e1, e2 = np.array([1.0, 0.0]), np.array([0.5, math.sqrt(3) / 2])
    q1 = np.array([1.0, -1 / math.sqrt(3)])
    q2 = np.array([0.0, 2 / math.sqrt(3)])
    rows = []
    for n in sizes:
        h = 1.0 / n
        index = lambda i, j: (i % n) * n + (j % n)
        z = lambda r: amplitude * (np.cos(2 * np.pi * r @ q1)
                                   + np.cos(2 * np.pi * r @ q2))
        triangles = []
        for i in range(n):
            for j in range(n):
                triangles += [(index(i, j), index(i + 1, j), index(i, j + 1)),
                              (index(i + 1, j), index(i + 1, j + 1),
                               index(i, j + 1))]
        # Unwrap each patch about its first corner so that the periodic
        # copies of the 12 points sit next to each other.
        patches = regular_patches(triangles, n * n)
        ij = np.array([(i, j) for i in range(n) for j in range(n)])
        lattice = ij[patches]                             # patches x 12 x 2
        lattice = lattice - n * np.round((lattice - lattice[:, 3:4]) / n)
        plane = (lattice[..., 0:1] * e1 + lattice[..., 1:2] * e2) * h
        flat = plane.reshape(-1, 2)
        control = np.column_stack([flat, z(flat)])
        p, H = limit_points(control, np.arange(len(flat)).reshape(-1, 12))
        # Exact H of the graph at the limit point's (x, y), normal upward.
        k1, k2 = 2 * np.pi * q1, 2 * np.pi * q2
        s1, s2 = np.sin(p[:, :2] @ k1), np.sin(p[:, :2] @ k2)
        c1, c2 = np.cos(p[:, :2] @ k1), np.cos(p[:, :2] @ k2)
        g = -amplitude * (s1[:, None] * k1 + s2[:, None] * k2)
        hess = -amplitude * (c1[:, None, None] * np.einsum("i,j->ij", k1, k1)
                             + c2[:, None, None] * np.einsum("i,j->ij", k2, k2))
        fx, fy = g[:, 0], g[:, 1]
        exact = ((1 + fy**2) * hess[:, 0, 0] - 2 * fx * fy * hess[:, 0, 1]
                 + (1 + fx**2) * hess[:, 1, 1]) / (2 * (1 + fx**2 + fy**2) ** 1.5)
        # The triangles are counter-clockwise seen from above: H > 0 where
        # the surface bends away from the upward normal, the sign of -exact.
        scale = np.sqrt(np.mean(exact ** 2))
        rows.append((n, h, np.abs(H + exact) / scale))
    return rows


def lattice_kinks(levels):
    """The icosphere's lattice itself: at each node of valence 6 the
    tangential part of x_j + x_j' - 2 x_i over its three pairs of opposite
    neighbours, divided by h^2. A lattice that is a smooth map of the plane
    keeps it bounded; a kink along a line makes it O(h), so it grows as 1/h
    there."""
    for level in levels:
        nodes, triangles = icosphere(level)
        turn = {}
        for i, j, k in triangles:
            turn.setdefault(i, {})[j] = k
            turn.setdefault(j, {})[k] = i
            turn.setdefault(k, {})[i] = j
        h = mean_edge(nodes, triangles)
        values = []
        for i, ring in turn.items():
            if len(ring) != 6:
                continue
            around = [next(iter(ring))]
            for _ in range(5):
                around.append(ring[around[-1]])
            n = nodes[i]
            for a in range(3):
                d = nodes[around[a]] + nodes[around[a + 3]] - 2 * nodes[i]
                values.append(np.linalg.norm(d - (d @ n) * n) / h ** 2)
        print(f"  level {level}: max {max(values):6.2f}, median "
              f"{np.median(values):.3f}")


def order(e0, e1, h0, h1):
    return math.log(e0 / e1) / math.log(h0 / h1)


def report(title, rows):
    print(title)
    print("  resolution   mean edge   max error   rms error   median error   "
          "orders (max, rms, median)")
    last = None
    for key, h, e in rows:
        stats = (e.max(), np.sqrt(np.mean(e ** 2)), np.median(e))
        text = "" if last is None else "   " + ", ".join(
            f"{order(s0, s1, last[0], h):.2f}" for s0, s1 in zip(last[1], stats))
        print(f"  {key:>10}   {h:9.4f}   {stats[0]:9.2e}   {stats[1]:9.2e}   "
              f"{stats[2]:12.2e}{text}")
        last = (h, stats)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--figure")
    args = parser.parse_args()
    sphere = icosphere_errors(1.0, 1.0, range(2, 7))
    spheroid = icosphere_errors(1.0, 1.6, range(2, 7))
    lattice = lattice_errors([8, 16, 32, 64])
    report("icosphere on the unit sphere: |H/H_exact - 1| (level)", sphere)
    report("icosphere on the spheroid 1 : 1 : 1.6: |H/H_exact - 1| (level)",
           spheroid)
    report("control, smooth periodic lattice: |H - H_exact| / rms H_exact "
           "(nodes per period)", lattice)
    print("icosphere's lattice: tangential second difference along lattice "
          "lines / h^2")
    lattice_kinks(range(3, 8))
    if args.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        for rows, name, colour in ((sphere, "icosphere, sphere", "C0"),
                                   (spheroid, "icosphere, spheroid", "C1"),
                                   (lattice, "smooth lattice (control)", "C2")):
            h = np.array([r[1] for r in rows]) / rows[0][1]
            ax.loglog(h, [r[2].max() for r in rows], "o-", color=colour,
                      label=name + ", max")
            ax.loglog(h, [np.sqrt(np.mean(r[2] ** 2)) for r in rows], "s--",
                      color=colour, label=name + ", rms")
        ax.loglog([1, 1 / 8], [2e-2, 2e-2 / 64], "k:", label="order 2")
        ax.set_xlabel("mean edge / coarsest mean edge")
        ax.set_ylabel("relative error of H on the Loop limit surface")
        ax.set_title("Loop subdivision of the nodes: curvature error")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(args.figure, dpi=120)


if __name__ == "__main__":
    main()
