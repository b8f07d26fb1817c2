#!/usr/bin/python3
"""What a closed tank does to the slamming force in linear (Wagner) theory: an estimate.

The exact similarity solution of docs/references.md is for unbounded water; the runs are in
a closed tank. This estimates what the tank's walls and bottom do to the force, without
particles, from the flat-plate problem of Wagner's theory: the wetted part of the wedge is a
plate of half-width c on the still water line, moving down at V; the potential phi (per unit
V) has dphi/dy = -1 on the plate, phi = 0 on the rest of the water line (no gravity), and
dphi/dn = 0 on the tank's walls (x = +-L/2, the wedge at L/2) and bottom (y = -D). The added
mass is m(c) = -rho int_plate phi dx and the force F = rho V^2 dm/dc dc/dt. At the same c,
the tank changes F by the ratio

    r(c) = (dm/dc in the tank) / (dm/dc in unbounded water),  unbounded: m = rho pi c^2 / 2.

That is the tank's effect on the added mass alone: what it also does to the wetted width
c(t) through Wagner's condition is left out (the measured effects are about twice this
estimate, docs/validation.md "The tank"). The coefficient's change is the
mean of r - 1 over the coefficient's window, at Wagner's c = pi V t / (2 tan b).

phi comes from a five-point finite-difference solve on a grid graded towards the plate's
edge and the water line (the same near the plate for every tank, so that its error cancels
in r); unbounded water is a tank 400 c wide and 200 c deep (one four times larger moves r by
2e-5 at c = 0.311 m).
--check prints m in that tank against pi c^2 / 2.

  /usr/bin/python3 tools/tank_effect.py --tanks 3:1 6:2 12:4 24:8 --deadrise 30 45 60
"""
import argparse
import math

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla


def graded(length, h0, q, hmax):
    """Nodes from 0 to length, spacing h0 at 0 growing by q up to hmax (the last one stretched)."""
    x, h = [0.0], h0
    while x[-1] + h < length:
        x.append(x[-1] + h)
        h = min(h * q, hmax)
    if length - x[-1] < 0.5 * (x[-1] - x[-2]):
        x.pop()
    x.append(length)
    return np.array(x)


def grid(half_width, depth, h0=0.004, q=1.06, hmax=1e9):
    """Nodes in units of c: x from 0 (the wedge's centre) to half_width, refined at the edge
    x = 1 on both sides; y from -depth to 0, refined at the water line."""
    inner = 1.0 - graded(1.0, h0, q, 0.05)[::-1]  # 0 .. 1, fine at 1
    outer = 1.0 + graded(half_width - 1.0, h0, q, hmax)
    x = np.concatenate([inner, outer[1:]])
    y = -graded(depth, h0, q, hmax)[::-1]
    return x, y


def second_difference(z):
    """The 1D second difference on nodes z with mirrored ends (dphi/dn = 0 through a ghost node;
    a given flux at an end then only adds to the source)."""
    n, h = len(z), np.diff(z)
    lo, up = np.zeros(n), np.zeros(n)
    lo[1:-1] = 2 / (h[:-1] * (h[:-1] + h[1:]))
    up[1:-1] = 2 / (h[1:] * (h[:-1] + h[1:]))
    up[0] = 2 / h[0] ** 2
    lo[-1] = 2 / h[-1] ** 2
    di = -(lo + up)
    return sp.diags([lo[1:], di, up[:-1]], [-1, 0, 1], format="csr")


def added_mass(half_width, depth):
    """m / (rho c^2) of the plate (half-width 1) in a tank of half-width and depth in units of c."""
    x, y = grid(half_width, depth)
    nx, ny = len(x), len(y)
    A = (sp.kron(sp.identity(ny), second_difference(x)) + sp.kron(second_difference(y), sp.identity(nx))).tolil()
    edge = int(np.argmin(abs(x - 1.0)))
    top = (ny - 1) * nx
    rhs = np.zeros(nx * ny)
    rhs[top:top + edge] = -2.0 / (y[-1] - y[-2]) * (-1.0)  # the plate: dphi/dy = -1
    for k in range(top + edge, top + nx):  # the free surface, and the plate's edge: phi = 0
        A.rows[k], A.data[k] = [k], [1.0]
    phi = spla.spsolve(A.tocsc(), rhs)
    return -2.0 * np.trapz(phi[top:top + edge + 1], x[:edge + 1])  # both sides


def ratio(length, depth, c, unbounded, eps=0.02):
    """r(c): dm/dc in the tank over unbounded water's, by central differences in c."""
    m = [(c * s) ** 2 * added_mass(0.5 * length / (c * s), depth / (c * s)) for s in (1 - eps, 1 + eps)]
    return (m[1] - m[0]) / (2 * eps * c) / (2 * c * unbounded)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tanks", nargs="+", default=["3:1", "6:2", "12:4"], help="L:D pairs (m)")
    ap.add_argument("--deadrise", type=float, nargs="+", default=[30, 45, 60])
    ap.add_argument("--velocity", type=float, default=1.0)
    ap.add_argument("--t-sep", type=float, default=0.127, help="the cases' t_sep (s): window [0.2, 0.9] t_sep")
    ap.add_argument("--samples", type=int, default=8, help="times in the window")
    ap.add_argument("--check", action="store_true", help="print m of unbounded water against pi c^2 / 2")
    args = ap.parse_args()
    unbounded = added_mass(200.0, 200.0)
    print(f"unbounded water (a tank 400 c x 200 c): m / (rho c^2) = {unbounded:.5f}; exact pi/2 = {math.pi / 2:.5f}"
          f" ({100 * (unbounded / (math.pi / 2) - 1):+.2f}%)")
    if args.check:
        return
    ts = np.linspace(0.2, 0.9, args.samples) * args.t_sep
    print("\nChange of the raw coefficient from unbounded water, %, mean of r(c) - 1 over the window "
          f"(Wagner's c at {args.samples} times in [0.2, 0.9] t_sep; in brackets r - 1 at the window's end):\n")
    print("| deadrise | c at the window's end (m) | " + " | ".join(f"{t} tank" for t in args.tanks) + " |")
    print("|---|---|" + "---|" * len(args.tanks))
    for b in args.deadrise:
        k = math.pi / (2 * math.tan(math.radians(b)))
        cs = k * args.velocity * ts
        cells = []
        for t in args.tanks:
            length, depth = (float(v) for v in t.split(":"))
            r = [ratio(length, depth, c, unbounded) for c in cs]
            cells.append(f"{100 * (np.mean(r) - 1):+.2f} ({100 * (r[-1] - 1):+.2f})")
        print(f"| {b:g} | {cs[-1]:.3f} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
