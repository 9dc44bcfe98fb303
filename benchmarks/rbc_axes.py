#!/usr/bin/python3
"""A red cell's disc axis, of its shape and of its material, from a run's
membrane outputs.

theta (capsule.csv) is the inclination of the section's long axis in the
shear plane; where that section turns round (D_xy near 0) theta jumps by
pi whether or not the cell turns over, so it cannot tell tumbling from a
deep breathing. Two axes can:
- the shape's: the direction of least extent of the nodes' second moment
  (the normal of a disc; its sign is free, so each output's is chosen to
  continue the last one's);
- the material's: the centroid of the nodes that were on one face of the
  reference disc minus that of the other face (a signed direction, fixed
  in the membrane; its angle is unwrapped modulo 2 pi).
A tumbling cell turns both by pi per flip and keeps them together; a
swinging one keeps its shape's axis within a range while the material
turns (tank-treading), and the two part.
Writes per output: t, both angles in the shear plane over pi (unwrapped,
from the start), their z components, the angle between the two axes and
the shape's flatness (least over middle rms extent; 0.36 for the cell at
rest, and the shape's axis defined only well below 1).
Usage: benchmarks/rbc_axes.py RUN_FOLDER OUT.csv
"""
import math
import os
import re
import sys

import numpy as np

from buckling import read_points

# The turns are reported to the last output at which the cell is clearly a
# disc (flatness below this); in a round phase the shape's axis is poorly
# defined.
FLAT = 0.5


def shape_axis(x):
    """The direction of least extent and the flatness, the ratio of the
    least rms extent to the middle one: near 1 the section across the
    middle axis is round and the direction is not defined."""
    c = x - x.mean(axis=0)
    values, vectors = np.linalg.eigh(c.T @ c)
    return vectors[:, 0], math.sqrt(values[0] / values[1])


def main(folder, out):
    with open(os.path.join(folder, "membrane.pvd")) as f:
        frames = re.findall(r'timestep="([^"]+)" file="([^"]+)"', f.read())
    x0 = read_points(os.path.join(folder, frames[0][1]))
    face = np.sign((x0 - x0.mean(axis=0)) @ shape_axis(x0)[0])
    upper, lower = face > 0, face < 0
    rows = []
    previous = None
    for time, name in frames:
        x = read_points(os.path.join(folder, name))
        s, flatness = shape_axis(x)
        m = x[upper].mean(axis=0) - x[lower].mean(axis=0)
        m /= np.linalg.norm(m)
        if previous is not None and s @ previous[0] < 0:
            s = -s  # keep the shape's normal continuous in time
        psi = (math.atan2(s[1], s[0]), math.atan2(m[1], m[0]))
        if previous is not None:
            # unwrap both (signed, continuous) directions' angles to the
            # branch nearest the last output's
            psi = tuple(p + round((q - p) / (2 * math.pi)) * 2 * math.pi
                        for p, q in zip(psi, previous[1]))
        previous = (s, psi)
        between = math.degrees(math.acos(min(1., abs(float(s @ m)))))
        rows.append((float(time), psi[0] / math.pi, s[2], psi[1] / math.pi,
                     m[2], between, flatness))
    with open(out, "w") as f:
        f.write("t [1/gamma_dot],shape axis angle/pi [-],shape axis z [-],"
                "material axis angle/pi [-],material axis z [-],"
                "angle between [deg],flatness [-]\n")
        for r in rows:
            f.write(",".join(f"{v:.6g}" for v in r) + "\n")
    # The turns to the last output at which the cell is clearly a disc.
    last = max(k for k, r in enumerate(rows) if r[6] < FLAT)
    turns = rows[last][1] - rows[0][1], rows[last][3] - rows[0][3]
    print(f"{folder}: {len(rows)} outputs to t = {rows[-1][0]:g}; to t = "
          f"{rows[last][0]:g} (the last with flatness < {FLAT}) the "
          f"shape's axis turned by {turns[0]:+.2f} pi, the material's by "
          f"{turns[1]:+.2f} pi; the angle between them up to "
          f"{max(r[5] for r in rows):.0f} deg; wrote {out}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
