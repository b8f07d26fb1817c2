#!/usr/bin/python3
"""Strong scaling on this machine: the same case on each rank count, time per phase.

Runs `mpirun -n R build/mpswedge -case CASE ... -log_view :FILE` for every rank count,
interleaved (1, 2, 1, 2, ...) so that the machine's noise hits every count alike, then
prints the median wall time, the time per PETSc log stage and the speed-up of each repeat
(measured pairwise, in the same repeat) with its median.

  /usr/bin/python3 tools/bench_scaling.py --case wedge30 --dp 0.005 --steps 100 --repeats 3
  /usr/bin/python3 tools/bench_scaling.py --case wedge30 --dp 0.005 --full   # to the case's t_end

Uses only the standard library. Results: OUT/scaling.md and OUT/scaling.csv.
"""
import argparse
import csv
import json
import os
import statistics
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from mpslog import mpirun, run_or_exit, stage_times  # noqa: E402
STAGES = ["Setup", "Halo exchange", "Neighbour search", "Operators", "PPE assembly", "PPE solve", "Output"]


def run(args, ranks, tag):
    out = os.path.join(args.out, f"{tag}-n{ranks}")
    os.makedirs(out, exist_ok=True)
    log = os.path.join(out, "log_view.txt")
    cmd = mpirun(ranks) + [args.exe, "-case", args.case, "-dp", str(args.dp),
            "-output_dir", out, "-log_view", ":" + log, "-progress_interval", "100000",
            "-output_interval", "0", "-output_interval_steps", "0"]  # the solver alone; snapshots cost apart
    if not args.full:
        dt = args.dt
        cmd += ["-t_end", repr(args.steps * dt), "-dt", repr(dt)]
    cmd += args.extra
    run_or_exit(cmd)
    summary = json.load(open(os.path.join(out, "summary.json")))
    return {"ranks": ranks, "wall": summary["wall_seconds"], "steps": summary["steps"],
            "particles": summary["particles"], "raw": summary.get("force_coefficient_raw"),
            "stages": stage_times(log), "cmd": " ".join(cmd[:3] + ["mpswedge"] + cmd[4:])}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", default="wedge30")
    ap.add_argument("--dp", type=float, default=0.005)
    ap.add_argument("--dt", type=float, default=0.0002, help="time step when --steps is used (s)")
    ap.add_argument("--steps", type=int, default=100)
    ap.add_argument("--full", action="store_true", help="run to the case's t_end with its dt")
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "mpswedge"), help="the mpswedge binary")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "bench-scaling"))
    ap.add_argument("extra", nargs="*", help="more mpswedge options (after --)")
    args = ap.parse_args()
    results = []
    for rep in range(args.repeats):
        for n in args.ranks:
            res = run(args, n, f"rep{rep}")
            res["repeat"] = rep
            results.append(res)
            print(f"repeat {rep}, {n} ranks: {res['wall']:.1f} s for {res['steps']} steps", flush=True)

    base = args.ranks[0]
    lines = [f"Case {args.case}, dp {args.dp}, {results[0]['particles']} particles, {results[0]['steps']} steps, "
             f"{args.repeats} repeats, machine: {os.cpu_count()} cores. Medians; speed-up per repeat "
             f"(same repeat, one after the other) against {base} rank(s).", "",
             "| ranks | wall (s) | s/step | speed-up (median) | speed-ups per repeat | " + " | ".join(STAGES) + " |",
             "|---" * (5 + len(STAGES)) + "|"]
    rows = []
    for n in args.ranks:
        mine = [r for r in results if r["ranks"] == n]
        ups = [next(b for b in results if b["ranks"] == base and b["repeat"] == r["repeat"])["wall"] / r["wall"]
               for r in mine]
        wall = statistics.median(r["wall"] for r in mine)
        st = [statistics.median(r["stages"].get(s, 0.0) for r in mine) for s in STAGES]
        lines.append(f"| {n} | {wall:.1f} | {wall / mine[0]['steps']:.3f} | {statistics.median(ups):.2f} | "
                     + ", ".join(f"{u:.2f}" for u in ups) + " | "
                     + " | ".join(f"{t:.2f} ({100 * t / wall:.0f}%)" for t in st) + " |")
        rows.append([n, wall, statistics.median(ups)] + st)
    lines += ["", "Command of the last run per rank count:"] + \
             [f"    {next(r for r in reversed(results) if r['ranks'] == n)['cmd']}" for n in args.ranks]
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "scaling.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(args.out, "scaling.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["ranks", "wall_s", "speedup"] + STAGES)
        w.writerows(rows)
    print("\n".join(lines))


if __name__ == "__main__":
    main()
