#!/usr/bin/python3
"""The energy balance of a wedge run, less the still tank's own energy change.

With gravity, the water column does not start in exact discrete equilibrium: from the
lattice at rest it settles (the bottom pressure starts about 10% high and relaxes), so the
column's potential energy drifts by a fraction of a J/m over the coefficient window with
no wedge at all. A wedge run's `energy_ratio` (gain / work of the wall pressures,
summary.json) counts that drift as energy the wedge gave; at 60 deg, where the work is
only about 8 J/m, it is several percent of it (docs/validation.md, "Energy balance").

For each wedge run directory this runs the same case without the wedge
  mpirun -n R mpswedge -case CASE -scene hydrostatic -dp DP -dt DT -gravity G -t_end T
(dp, dt, gravity and t_end read from the run's summary.json; other options the wedge run
was given are not known to it and take their defaults), and prints the still tank's gain
in kinetic plus potential energy between the same rows (those of the run's window, as in
summary.json) and the ratio with it subtracted. Still runs are kept in OUT/<key> and reused.

  /usr/bin/python3 tools/still_energy.py out/bench-accuracy-s8/runs/w60-dp0.01-n2-g9.81-r0
"""
import argparse
import csv
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from mpslog import mpirun, run_or_exit  # noqa: E402


def read_rows(path):
    with open(os.path.join(path, "force.csv")) as f:
        return [{k: float(v or "nan") for k, v in row.items()} for row in csv.DictReader(f)]  # empty: undefined


def window_gain(rows, t0, t1):
    """Kinetic plus potential energy gained between the first and last rows with t0 <= t <= t1,
    the rows energyBalance() in src/force.cpp uses."""
    inside = [r for r in rows if t0 <= r["t"] <= t1]
    if len(inside) < 2:
        sys.exit(f"fewer than 2 rows in the window [{t0}, {t1}]")
    a, b = inside[0], inside[-1]
    return b["kinetic_energy"] - a["kinetic_energy"] + b["potential_energy"] - a["potential_energy"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", help="wedge run directories (summary.json, force.csv)")
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "mpswedge"))
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "still-energy"))
    args = ap.parse_args()
    # Every run is read and checked before anything runs or prints.
    need = ["window", "energy_gain_window", "work_pressure_window", "case", "dp", "dt", "gravity", "t_end"]
    summaries = []
    for run in args.runs:
        path = os.path.join(run, "summary.json")
        if not os.path.exists(path):
            sys.exit(f"{run}: no summary.json (not a finished mpswedge run directory)")
        s = json.load(open(path))
        missing = [k for k in need if k not in s]
        if missing:
            sys.exit(f"{path}: no {', '.join(missing)} (a run of this mpswedge, whose force.csv has the energies, is needed)")
        summaries.append((run, s))
    print("| run | gravity | gain (J/m) | work (J/m) | energy ratio | still tank's gain (J/m) | ratio less the still tank |")
    print("|---|---|---|---|---|---|---|")
    for run, s in summaries:
        t0, t1 = s["window"]
        # The wedge run's scheme and relaxation time: the still tank must drift as it does.
        scheme, relax = s.get("scheme", "paper"), s.get("consistent_relaxation_time", 0.0)
        key = (f"{os.path.basename(s['case'])}-dp{s['dp']:g}-dt{s['dt']:g}-g{s['gravity']:g}-t{s['t_end']:g}-{scheme}"
               f"-T{relax:g}")
        still = os.path.join(args.out, key)
        if not os.path.exists(os.path.join(still, "force.csv")) or not os.path.exists(os.path.join(still, "summary.json")):
            os.makedirs(still, exist_ok=True)
            cmd = mpirun(args.ranks) + [args.exe, "-case", s["case"], "-scheme", scheme, "-consistent_relaxation_time",
                                        repr(relax), "-scene", "hydrostatic", "-dp", repr(s["dp"]),
                                        "-dt", repr(s["dt"]), "-gravity", repr(s["gravity"]), "-t_end", repr(s["t_end"]),
                                        "-output_interval", "0", "-output_dir", still, "-progress_interval", "100000"]
            run_or_exit(cmd)
        gain_still = window_gain(read_rows(still), t0, t1)
        gain, work = s["energy_gain_window"], s["work_pressure_window"]
        print(f"| {run} | {s['gravity']:g} | {gain:.4f} | {work:.4f} | {gain / work:.4f} | {gain_still:.4f} | "
              f"{(gain - gain_still) / work:.4f} |")


if __name__ == "__main__":
    main()
