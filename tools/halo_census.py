#!/usr/bin/python3
"""Ghost particles and bytes exchanged per rank per step, at several rank counts, and the
extrapolation to cluster sizes that docs/scaling.md quotes.

Counting needs no dedicated cores, so the runs oversubscribe this machine; their times mean
nothing and are not reported. Every count comes from the run's summary.json.

  /usr/bin/python3 tools/halo_census.py --case wedge30 --dp 0.005 --steps 20 --ranks 2 4 8 16
"""
import argparse
import json
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from mpslog import default_scheme, mpirun, run_or_exit  # noqa: E402


def census(args, n):
    scheme = args.scheme or default_scheme(args.exe)
    out = os.path.join(args.out, f"n{n}-{scheme}")  # a folder names its scheme: never reused for another
    if args.reuse and os.path.exists(os.path.join(out, "summary.json")):
        return json.load(open(os.path.join(out, "summary.json")))
    cmd = mpirun(n, oversubscribe=True) + ["--mca", "mpi_yield_when_idle", "1",
           args.exe, "-case", args.case, "-dp", str(args.dp), "-scheme", scheme,
           "-t_end", repr(args.steps * args.dt), "-dt", repr(args.dt), "-output_dir", out,
           "-progress_interval", "100000", "-output_interval", "0"]
    run_or_exit(cmd)
    return json.load(open(os.path.join(out, "summary.json")))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", default="wedge30")
    ap.add_argument("--scheme", choices=["paper", "consistent"], default=None, help="-scheme of the runs (default: the binary's)")
    ap.add_argument("--dp", type=float, default=0.005)
    ap.add_argument("--dt", type=float, default=0.0002)
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--ranks", type=int, nargs="+", default=[2, 4, 8, 16])
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "mpswedge"), help="the mpswedge binary")
    ap.add_argument("--reuse", action="store_true", help="reuse runs already in OUT")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "halo-census"))
    args = ap.parse_args()
    rows = []
    for n in args.ranks:
        s = census(args, n)
        N = s["particles"]
        rows.append((n, N, s["ghosts_per_rank_mean"], s["ghosts_per_rank_max"], s["halo_bytes_per_rank_step_mean"],
                     s["halo_bytes_per_rank_step_max"], s["migrated_per_step"], s["load_imbalance"]))
        print(f"{n} ranks done", flush=True)
    N = rows[0][1]
    lines = [f"Case {args.case}, dp {args.dp}, {N} particles, {args.steps} steps of {args.dt} s from the start "
             "(oversubscribed: counts only).", "",
             "| ranks | owned per rank | ghosts per rank (mean / max) | ghosts / owned | halo kB per rank per step (mean / max) | migrated per step (all ranks) | imbalance |",
             "|---|---|---|---|---|---|---|"]
    for n, N, gm, gx, bm, bx, mig, imb in rows:
        lines.append(f"| {n} | {N / n:.0f} | {gm:.0f} / {gx:.0f} | {gm / (N / n):.3f} | {bm / 1e3:.1f} / {bx / 1e3:.1f} | "
                     f"{mig:.1f} | {imb:.3f} |")
    # Perimeter law of compact 2D subdomains: ghosts per rank = c sqrt(N / P). Few ranks cut
    # the 3:1 water body into strips whose boundary does not shrink with P, so c is taken
    # from the largest rank count measured, where METIS cuts compact pieces.
    nP, NN, gP = max((r[0], r[1], r[2]) for r in rows)
    c = gP / math.sqrt(NN / nP)
    bytes_per_ghost = sum(r[4] for r in rows) / sum(r[2] for r in rows)
    lines += ["", f"Model: ghosts per rank = {c:.2f} sqrt(N/P) (c from {nP} ranks); measured bytes per ghost per step "
              f"{bytes_per_ghost:.0f}.", "",
              "| particles N | ranks P | owned per rank | ghosts per rank (model) | ghosts / owned | halo kB per rank per step |",
              "|---|---|---|---|---|---|"]
    for NN in (N, 4 * N, 16 * N):
        for P in (64, 128, 256, 512, 1024):
            g = c * math.sqrt(NN / P)
            lines.append(f"| {NN} | {P} | {NN / P:.0f} | {g:.0f} | {g / (NN / P):.2f} | {g * bytes_per_ghost / 1e3:.1f} |")
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "census.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
