#!/usr/bin/env python3
"""A geodesic unit sphere of subdivision frequency 3 * 2^levels as a Gmsh
MSH 2.2 file: the icosahedron's faces cut into 9 by a one-shot trisection
(projected onto the sphere), then halved 'levels' times by edge midpoints
projected onto the sphere, as the built-in icosphere does. Frequency 12
(levels = 2, 1442 nodes) has an edge near h at 96 cells in the paper's box,
between icosphere levels 3 and 4, so that the small-deformation series can
keep edge / h fixed on 64, 96 and 128 cells.
Usage: geodesic_sphere.py LEVELS OUT.msh
"""
import math
import sys


def normalized(p):
    r = math.sqrt(sum(c * c for c in p))
    return tuple(c / r for c in p)


def icosahedron():
    t = (1 + math.sqrt(5)) / 2
    v = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t),
         (0, 1, t), (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1),
         (-t, 0, -1), (-t, 0, 1)]
    f = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11),
         (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
         (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
         (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    return [normalized(p) for p in v], f


class Points:
    """Points with duplicates merged by their rounded coordinates."""

    def __init__(self):
        self.list, self.index = [], {}

    def add(self, p):
        p = normalized(p)
        key = tuple(round(c, 9) for c in p)
        if key not in self.index:
            self.index[key] = len(self.list)
            self.list.append(p)
        return self.index[key]


def trisect(vertices, faces, n=3):
    points, triangles = Points(), []
    for a, b, c in faces:
        A, B, C = vertices[a], vertices[b], vertices[c]
        grid = {}
        for i in range(n + 1):
            for j in range(n + 1 - i):
                k = n - i - j
                grid[i, j] = points.add(tuple(
                    (i * A[d] + j * B[d] + k * C[d]) / n for d in range(3)))
        for i in range(n):
            for j in range(n - i):
                triangles.append((grid[i, j], grid[i + 1, j], grid[i, j + 1]))
                if i + j + 1 < n:
                    triangles.append((grid[i + 1, j], grid[i + 1, j + 1],
                                      grid[i, j + 1]))
    return points, triangles


def halve(points, triangles):
    result = []
    for a, b, c in triangles:
        P = points.list
        mid = lambda u, v: points.add(tuple((P[u][d] + P[v][d]) / 2
                                            for d in range(3)))
        ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
        result += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return result


def main():
    levels, out = int(sys.argv[1]), sys.argv[2]
    vertices, faces = icosahedron()
    points, triangles = trisect(vertices, faces)
    for _ in range(levels):
        triangles = halve(points, triangles)
    # Outward orientation: the normal of each triangle along its centroid.
    oriented = []
    for a, b, c in triangles:
        P = points.list
        u = [P[b][d] - P[a][d] for d in range(3)]
        v = [P[c][d] - P[a][d] for d in range(3)]
        n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
             u[0] * v[1] - u[1] * v[0])
        centroid = [P[a][d] + P[b][d] + P[c][d] for d in range(3)]
        outward = sum(n[d] * centroid[d] for d in range(3)) > 0
        oriented.append((a, b, c) if outward else (a, c, b))
    with open(out, "w") as f:
        f.write("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n")
        f.write(f"{len(points.list)}\n")
        for i, p in enumerate(points.list):
            f.write(f"{i + 1} {p[0]:.16g} {p[1]:.16g} {p[2]:.16g}\n")
        f.write(f"$EndNodes\n$Elements\n{len(oriented)}\n")
        for i, (a, b, c) in enumerate(oriented):
            f.write(f"{i + 1} 2 2 1 1 {a + 1} {b + 1} {c + 1}\n")
        f.write("$EndElements\n")
    print(f"{out}: {len(points.list)} nodes, {len(oriented)} triangles")


if __name__ == "__main__":
    main()
