#!/usr/bin/python3
"""What the tank's finite size does to the force coefficient: paired runs in larger tanks.

The similarity solution of references.md has unbounded water; the cases' tank is 3 m long
with 1 m of water, the wedge in the middle. This runs the wedge cases in other tanks
(--tanks L:D ..., length and water depth in m, the tank 0.5 m higher than the water, the
wedge at L/2) at the lattice offsets of tools/lattice_offsets.py, and compares each with the
same offset in the cases' tank. A run's coefficient carries a placement error that moves
with the offset (several percent at dp 0.02) but hardly with the tank, so the difference of
two runs at the same offset is far less noisy than either mean: the table gives, per tank,
deadrise and dp, the mean of the offsets and the mean paired difference with its standard
error (s.d. of the differences over sqrt(offsets); none with one offset), in % of the
cases' tank's mean.

Runs (and their reuse) as in lattice_offsets.py: OUT/runs/w<B>-dp<DP>-g<G>-x<OFF>[-L<L>-D<D>].
The cases' tank's runs are looked up in --base (several directories may be given; the
first holding the run wins) and made in OUT when none has them.

  /usr/bin/python3 tools/tank_size.py --tanks 3:2 6:1 6:2 12:4 --dp 0.02 0.01 --gravity 0 \\
      --base out/offsets-g0 --out out/tank
"""
import argparse
import os
import statistics
import sys
from types import SimpleNamespace

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import lattice_offsets  # noqa: E402


def run(args, out, length, depth, b, g, dp, off):
    """(raw coefficient, oscillation) of one run; length/depth None: the cases' tank."""
    ns = SimpleNamespace(exe=args.exe, ranks=args.ranks, out=out, tank_length=length, water_depth=depth, centre=None,
                         scheme=args.scheme)
    return lattice_offsets.one(ns, b, g, dp, off)


def base_run(args, b, g, dp, off):
    key = lattice_offsets.run_key(b, g, dp, off, lattice_offsets.scheme_options(args)[1])
    for d in args.base:
        if os.path.exists(os.path.join(d, "runs", key, "summary.json")):
            return run(args, d, None, None, b, g, dp, off)
    return run(args, args.out, None, None, b, g, dp, off)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tanks", nargs="+", required=True, help="L:D pairs (m): tank length and water depth")
    ap.add_argument("--deadrise", type=int, nargs="+", default=[30, 45, 60])
    ap.add_argument("--dp", type=float, nargs="+", default=[0.02, 0.01])
    ap.add_argument("--gravity", type=float, nargs="+", default=[0.0])
    ap.add_argument("--offsets", type=float, nargs="+", default=[0.0, 0.25, 0.5])
    ap.add_argument("--base", nargs="*", default=[], help="directories with the cases' tank's runs to reuse")
    ap.add_argument("--scheme", choices=["paper", "consistent"], default=None, help="-scheme of every run (default: the binary's)")
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "mpswedge"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "tank-size"))
    args = ap.parse_args()
    tanks = []
    for t in args.tanks:
        try:
            length, depth = (float(v) for v in t.split(":"))
        except ValueError:
            sys.exit(f"--tanks {t}: want L:D, the tank length and the water depth in m (e.g. 6:2)")
        if length <= 0 or depth <= 0:
            sys.exit(f"--tanks {t}: L and D must be positive")
        tanks.append((length, depth))
    lattice_offsets.check_offsets(args.offsets)
    lines = ["| gravity | deadrise | dp | tank L x D (m) | mean over offsets | paired difference vs 3 x 1 | in % | per offset |",
             "|---|---|---|---|---|---|---|---|"]
    for g in args.gravity:
        for b in args.deadrise:
            for dp in args.dp:
                base = [base_run(args, b, g, dp, o)[0] for o in args.offsets]
                mb = statistics.mean(base)
                lines.append(f"| {g:g} | {b} | {dp:g} | 3 x 1 (the cases') | {mb:.4f} | | | |")
                for length, depth in tanks:
                    new = [run(args, args.out, length, depth, b, g, dp, o)[0] for o in args.offsets]
                    d = [n - o for n, o in zip(new, base)]
                    md = statistics.mean(d)
                    per = ", ".join(f"{x:+.4f}" for x in d)
                    if len(d) > 1:  # one offset: no error of the mean
                        se = statistics.stdev(d) / len(d) ** 0.5
                        diff, pct = f"{md:+.4f} +- {se:.4f}", f"{100 * md / mb:+.2f} +- {100 * se / mb:.2f}"
                    else:
                        diff, pct = f"{md:+.4f}", f"{100 * md / mb:+.2f}"
                    lines.append(f"| {g:g} | {b} | {dp:g} | {length:g} x {depth:g} | {statistics.mean(new):.4f} | "
                                 f"{diff} | {pct} | {per} |")
    lines += ["", "Paired difference: the run in the tank L x D less the run at the same lattice offset in the "
              "cases' tank, averaged over the offsets (+- its standard error)."]
    os.makedirs(args.out, exist_ok=True)
    name = "tank_g{}_b{}.md".format("-".join(f"{g:g}" for g in args.gravity), "-".join(map(str, args.deadrise)))
    open(os.path.join(args.out, name), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
