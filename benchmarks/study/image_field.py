#!/usr/bin/env python3
"""The images' field along the x axis (issue 30).

Reads the fluid fields (fluid_NNNN.h5, 'Fluid output interval') of a
capsule run kept by `run.py --keep`, and along the line through the
capsule's centroid parallel to the flow (x) takes the disturbance strain
rate e_xy, the extension along the flow e_xx and the vorticity w_z (the
imposed shear subtracted, central differences of the node values, in units
of the shear rate). In a box of x period P this is the periodic sum
F_P(d) = sum_m E(d + mP) of one capsule's field E (E(-d) = E(d) by the
capsule's symmetry about the vorticity axis). Doubling the period from L
to 2L removes the images at odd multiples of L, whose field at the capsule
is S(L) = sum_odd E(nL) = the sum of F_P(nL) over odd n with nL < P/2, plus
F_P(P/2)/2 where P/2 is an odd multiple of L (exact for P = 2^j L). The
script prints S(L) for L from 10R to P/2, each over the one before
(image_response.py sets the doublings of D_xy against them), and fits E
with the first even Papkovich-Fadle mode of the channel between the walls
at +-H: Re[A exp(-k d)], sin(2kH) + 2kH = 0, 2kH = 4.2124 + 2.2507i, only
the complex amplitude A fitted, over d in [FIT_FROM, P/2] (default 16R).

Writes FOLDER's profiles to OUT.csv (t, d, e_xy, e_xx, w_z).
Usage: image_field.py FOLDER OUT.csv [FIT_FROM]
"""
import glob
import math
import os
import re
import sys

import h5py
import numpy as np

from capsule_csv import read_columns

FADLE_ROOT = complex(4.21239223, 2.25072861)   # sin s + s = 0, first root


def parameter(text, name):
    match = re.search(r"set\s+" + re.escape(name) + r"\s*=\s*([^\n#]+)", text)
    if not match:
        sys.exit(f"parameters.prm has no '{name}'")
    return match.group(1).strip()


def fluid_times(folder):
    """Output times of fluid_NNNN.h5 from fluid.xdmf, in file order."""
    with open(os.path.join(folder, "fluid.xdmf")) as f:
        return [float(t) for t in re.findall(r'<Time Value="([^"]+)"', f.read())]


def axis_profile(path, extent, centre, shear_rate):
    """d >= 0 along x from the centre; e_xy, e_xx, w_z there."""
    velocity = h5py.File(path, "r")["velocity"]
    nz, ny, nx = velocity.shape[:3]
    h = extent[0] / (nx - 1)
    origin = [-0.5 * e for e in extent]
    i0 = int(round((centre[0] - origin[0]) / h))
    j = int(round((centre[1] - origin[1]) / h))
    k = int(round((centre[2] - origin[2]) / h))
    u = velocity[k, j - 1:j + 2, :, :]
    dudy = (u[2, :, 0] - u[0, :, 0]) / (2 * h) - shear_rate
    dvdx = np.gradient(u[1, :, 1], h)
    exy = 0.5 * (dudy + dvdx) / shear_rate
    wz = 0.5 * (dvdx - dudy) / shear_rate
    exx = np.gradient(u[1, :, 0], h) / shear_rate
    n = (nx - 1) // 2
    index = [(i0 + m) % (nx - 1) for m in range(n + 1)]
    return h * np.arange(n + 1), exy[index], exx[index], wz[index]


def doubling_lengths(period, shortest=10.0):
    """L = P/2, P/4, ... down to @p shortest, ascending."""
    lengths, L = [], period / 2
    while L >= shortest - 1e-9:
        lengths.append(L)
        L /= 2
    return lengths[::-1]


def odd_sum(d, field, L, period):
    """sum_odd E(nL) from the periodic field F_P sampled at d."""
    at = lambda x: field[int(round(x / d[1]))]
    total, n = 0.0, 1
    while n * L < period / 2 - 1e-9:
        total += at(n * L)
        n += 2
    if abs(n * L - period / 2) < 1e-9:
        total += 0.5 * at(period / 2)
    return total


def fit_fadle(d, e, period, half_width, start):
    """The first even Papkovich-Fadle mode with its image at period - d
    fitted to e over d >= @p start: its k, the mode as a function of d, and
    the fit's rms residual over the rms of e."""
    k = FADLE_ROOT / (2 * half_width)
    mode = lambda x: np.exp(-k * x) + np.exp(-k * (period - x))
    use = d >= start
    g = mode(d[use])
    basis = np.column_stack([g.real, -g.imag])
    a, b = np.linalg.lstsq(basis, e[use], rcond=None)[0]
    fit = lambda x: (complex(a, b) * mode(x)).real
    misfit = math.sqrt(np.mean((fit(d[use]) - e[use]) ** 2) / np.mean(e[use] ** 2))
    return k, fit, misfit


def main(folder, out, fit_from="16"):
    with open(os.path.join(folder, "parameters.prm")) as f:
        text = f.read()
    extent = [float(s) for s in parameter(text, "Box extent").split(",")]
    shear_rate = float(parameter(text, "Shear rate"))
    period = extent[0]
    files = sorted(glob.glob(os.path.join(folder, "fluid_*.h5")))
    if not files:
        sys.exit(f"{folder} has no fluid_*.h5: run with 'Front tracking/"
                 "Fluid output interval' > 0 and run.py --keep")
    times = fluid_times(folder)
    t, cx, cy, cz = read_columns(os.path.join(folder, "capsule.csv"),
                                 "t", "centroid_x", "centroid_y", "centroid_z")
    rows = []
    print(f"x period {period:g}R, walls at +-{extent[1] / 2:g}R; "
          "S(L) = sum_odd E(nL), the images that doubling L removes")
    for path, time in zip(files, times):
        if time <= 0:
            continue
        i = min(range(len(t)), key=lambda i: abs(t[i] - time))
        d, *fields = axis_profile(path, extent, (cx[i], cy[i], cz[i]),
                                  shear_rate)
        rows += [(time,) + r for r in zip(d, *fields)]
        sums = [(L,) + tuple(odd_sum(d, f, L, period) for f in fields)
                for L in doubling_lengths(period)]
        k, _, misfit = fit_fadle(d, fields[0], period, extent[1] / 2,
                                 float(fit_from))
        print(f"t {time:g}: Papkovich-Fadle (decay {k.real:.4f}/R, "
              f"wavenumber {k.imag:.4f}/R) fits e_xy over [{fit_from}R, "
              f"{period / 2:g}R] to {100 * misfit:.1f}% rms")
        names = ("e_xy", "e_xx", "w_z")
        for n, (L, *s) in enumerate(sums):
            ratio = (f"; over S({sums[n - 1][0]:g}R): " + ", ".join(
                         f"{name} {a / b:+.3f}" for name, a, b in
                         zip(names, s, sums[n - 1][1:])) if n else "")
            print(f"   S({L:g}R): " + ", ".join(
                      f"{name} {a:+.4e}" for name, a in zip(names, s)) + ratio)
    with open(out + ".partial", "w") as f:
        f.write("t [1/gamma_dot],d [R],e_xy [gamma_dot],e_xx [gamma_dot],"
                "w_z [gamma_dot]\n")
        for row in rows:
            f.write(",".join(f"{x:.9g}" for x in row) + "\n")
    os.replace(out + ".partial", out)


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(*sys.argv[1:])
