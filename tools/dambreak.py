#!/usr/bin/python3
"""The dam break against Martin & Moyce (1952): surge front Z = x/a against T = t sqrt(2g/a).

Runs `mpirun -n R mpswedge -case dambreak -dp DP -dt DT` for each dp (or reuses OUT/dp<DP> when it
holds a finished run and --reuse is given), takes the front from force.csv (the largest x of
the water, plus dp/2: particles stand dp/2 inside the geometric surface, so that Z = 1 at
t = 0) and compares it, interpolated in time, with the measured points of
docs/data/martin_moyce_1952.csv that lie before the front reaches the far wall.

  /usr/bin/python3 tools/dambreak.py --dp 0.008 0.004 0.002

Writes OUT/dambreak.md (the table), OUT/dambreak.csv and OUT/dambreak_front.png. Needs numpy
and matplotlib (Debian's python3-numpy, python3-matplotlib: the set-up installs them).
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from mpslog import mpirun, run_or_exit  # noqa: E402


def load_data(path):
    rows = [r for r in csv.reader(l for l in open(path) if not l.startswith("#"))]
    head, rows = rows[0], rows[1:]
    return [{k: float(v) for k, v in zip(head, r)} for r in rows]


def run(args, dp):
    out = os.path.join(args.out, f"dp{dp}")
    done = os.path.exists(os.path.join(out, "summary.json"))
    if not (args.reuse and done):
        os.makedirs(out, exist_ok=True)
        run_or_exit(mpirun(args.ranks) + [args.exe, "-case", "dambreak", "-dp", str(dp), "-dt", str(args.dt), "-output_dir", out,
                                          "-output_interval", "0", "-progress_interval", "100000"] + args.extra)
    s = json.load(open(os.path.join(out, "summary.json")))
    t, front = [], []
    with open(os.path.join(out, "force.csv")) as f:
        for r in csv.DictReader(f):
            t.append(float(r["t"]))
            front.append(float(r["front"]))
    return s, np.array(t), np.array(front)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dp", type=float, nargs="+", default=[0.008, 0.004])
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--dt", type=float, default=0.0002,
                    help="time step at every dp (s); the documented runs kept the case's 0.0002 s")
    ap.add_argument("--a", type=float, default=0.146, help="column width of the case (m)")
    ap.add_argument("--tank_length", type=float, default=0.584, help="tank length of the case (m)")
    ap.add_argument("--reuse", action="store_true", help="reuse finished runs in OUT")
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "mpswedge"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "dambreak"))
    ap.add_argument("extra", nargs="*", help="more mpswedge options (after --)")
    args = ap.parse_args()
    data = load_data(os.path.join(ROOT, "docs", "data", "martin_moyce_1952.csv"))
    a, g = args.a, 9.81
    scale_t = math.sqrt(2 * g / a)
    results = []
    for dp in args.dp:
        s, t, front = run(args, dp)
        T = t * scale_t
        Z = (front + dp / 2) / a
        z_wall = args.tank_length / a
        # Points measured before the simulated front is within 2 dp of the far wall.
        reach = T[np.argmax(Z >= z_wall - 2 * dp / a)] if np.any(Z >= z_wall - 2 * dp / a) else T[-1]
        pts = [d for d in data if d["T"] <= min(reach, T[-1])]
        rows = []
        for d in pts:
            zs = float(np.interp(d["T"], T, Z))
            rows.append({"dp": dp, "a_inch": d["a_inch"], "T": d["T"], "Z_measured": d["Z"], "Z_mpswedge": zs,
                         "difference": zs - d["Z"]})
        diffs = np.array([r["difference"] for r in rows])
        results.append({"dp": dp, "particles": s["particles"], "steps": s["steps"], "wall": s["wall_seconds"],
                        "T": T, "Z": Z, "rows": rows,
                        "mean": float(np.mean(diffs)) if len(diffs) else float("nan"),
                        "max": float(np.max(np.abs(diffs))) if len(diffs) else float("nan"),
                        "rel": float(np.mean(np.abs(diffs) / [r["Z_measured"] for r in rows])) if rows else float("nan")})
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "dambreak.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["dp", "a_inch", "T", "Z_measured", "Z_mpswedge", "difference"])
        w.writeheader()
        for r in results:
            w.writerows(r["rows"])
    lines = [f"Dam break (column a = {a} m wide, 2a high, tank 4a), {args.ranks} ranks; Z = (x_front + dp/2)/a "
             "against T = t sqrt(2 g/a), Martin & Moyce (1952) Fig. 3 (n^2 = 2); points before the front reaches "
             "the far wall.", "",
             "| column a (in) | T | Z measured | " + " | ".join(f"Z, dp {r['dp']}" for r in results) + " |",
             "|" + "---|" * (3 + len(results))]
    for d in data:
        zs = []
        for r in results:
            z = [x["Z_mpswedge"] for x in r["rows"] if (x["a_inch"], x["T"]) == (d["a_inch"], d["T"])]
            zs.append(f"{z[0]:.3f}" if z else "")
        if any(zs):
            lines.append(f"| {d['a_inch']:g} | {d['T']:.3f} | {d['Z']:.3f} | " + " | ".join(zs) + " |")
    lines += ["", "| dp (m) | particles | steps | wall (s) | mean (Z - Z measured) | max abs | mean relative |",
              "|---|---|---|---|---|---|---|"]
    for r in results:
        lines.append(f"| {r['dp']} | {r['particles']} | {r['steps']} | {r['wall']:.1f} | {r['mean']:+.3f} | "
                     f"{r['max']:.3f} | {100 * r['rel']:.1f}% |")
    lines += ["", "Command: `/usr/bin/python3 tools/dambreak.py --dp " + " ".join(str(d) for d in args.dp) + "`"]
    text = "\n".join(lines) + "\n"
    open(os.path.join(args.out, "dambreak.md"), "w").write(text)
    print(text)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for r in results:
        ax.plot(r["T"], r["Z"], label=f"mpswedge, dp {r['dp']} m")
    for size, mark in ((2.25, "o"), (1.125, "s")):
        pts = [d for d in data if d["a_inch"] == size]
        ax.plot([d["T"] for d in pts], [d["Z"] for d in pts], mark, mfc="none", color="k",
                label=f"Martin & Moyce 1952, a = {size:g} in")
    ax.axhline(4.0, color="0.6", lw=0.8, ls=":")
    ax.set_xlim(0, 4.5)
    ax.set_ylim(0.8, 5.2)
    ax.set_xlabel("T = t sqrt(2g/a)")
    ax.set_ylabel("Z = x_front / a")
    ax.set_title("Dam break: surge front (far wall at Z = 4)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "dambreak_front.png"), dpi=120)


if __name__ == "__main__":
    main()
