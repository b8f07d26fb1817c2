#!/usr/bin/python3
"""The gravity part of the wedge force over time: a run with gravity less the same run without.

For each deadrise it reads the bench_accuracy runs with gravity on and off at one dp
(OUT/runs/w<B>-dp<DP>-n<R>-g9.81-r0 and ...-g0-r0), splits the coefficient window
[0.2, 0.9] t_sep into bins, and prints per bin

  G = mean(F_gravity - F_no_gravity) / mean(rho g (V t)^2 / tan b)

the gravity part of the force in units of plain buoyancy (the still-water displacement of
the wedge at penetration V t), beside the effective Froude number of Hulin et al. (2022),
Fr* = V / sqrt(g V t tan b), at the bin's middle. The window means of the same quantities
give the gravity part of the raw coefficient (docs/validation.md). Standard library only:

  /usr/bin/python3 tools/gravity_part.py --runs out/bench-accuracy-s11 --dp 0.005
"""
import argparse
import csv
import json
import math
import os


def load(path):
    rows = list(csv.DictReader(open(os.path.join(path, "force.csv"))))
    return json.load(open(os.path.join(path, "summary.json"))), [(float(r["t"]), float(r["Fy"])) for r in rows]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", required=True, help="a bench_accuracy.py --out directory")
    ap.add_argument("--dp", type=float, default=0.005)
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--deadrise", type=int, nargs="+", default=[30, 45, 60])
    ap.add_argument("--gravity", type=float, default=9.81)
    ap.add_argument("--bins", type=int, default=5)
    args = ap.parse_args()
    print("| deadrise | bin (t / t_sep) | Fr* at its middle | F with gravity (N/m) | F without (N/m) | "
          "buoyancy (N/m) | G = difference / buoyancy |")
    print("|---|---|---|---|---|---|---|")
    for b in args.deadrise:
        key = f"w{b}-dp{args.dp:g}-n{args.ranks}"
        sg, fg = load(os.path.join(args.runs, "runs", f"{key}-g{args.gravity:g}-r0"))
        s0, f0 = load(os.path.join(args.runs, "runs", f"{key}-g0-r0"))
        if len(fg) != len(f0) or any(abs(a[0] - c[0]) > 1e-12 for a, c in zip(fg, f0)):
            raise SystemExit(f"{key}: the two runs do not have the same steps")
        rho, V, tsep, g = 1000.0, sg["velocity"], sg["t_sep"], args.gravity
        tb = math.tan(math.radians(b))
        lo, hi = 0.2 * tsep, 0.9 * tsep
        edges = [lo + (hi - lo) * k / args.bins for k in range(args.bins + 1)]
        whole = [0.0, 0.0, 0.0, 0.0]
        for k in range(args.bins):
            sel = [(t, a, c[1]) for (t, a), c in zip(fg, f0) if edges[k] <= t < edges[k + 1]]
            if not sel:
                continue
            fgm = sum(x[1] for x in sel) / len(sel)
            f0m = sum(x[2] for x in sel) / len(sel)
            buoy = sum(rho * g * (V * x[0]) ** 2 / tb for x in sel) / len(sel)
            mid = 0.5 * (edges[k] + edges[k + 1])
            fr = V / math.sqrt(g * V * mid * tb)
            for i, v in enumerate((fgm, f0m, buoy, 1.0)):
                whole[i] += v * len(sel) if i < 3 else len(sel)
            print(f"| {b} | {edges[k] / tsep:.2f}-{edges[k + 1] / tsep:.2f} | {fr:.2f} | {fgm:.2f} | {f0m:.2f} | "
                  f"{buoy:.2f} | {(fgm - f0m) / buoy:.3f} |")
        n = whole[3]
        print(f"| {b} | whole window | - | {whole[0] / n:.2f} | {whole[1] / n:.2f} | {whole[2] / n:.2f} | "
              f"**{(whole[0] - whole[1]) / whole[2]:.3f}** |")


if __name__ == "__main__":
    main()
