#!/usr/bin/python3
"""Bodies and motions beyond the wedge, against experiment and theory (docs/validation.md).

  zhao    the drop test of Zhao, Faltinsen & Aarsnes (1996), docs/data/zhao1996.csv: the force on
          the middle 0.2 m with the measured velocity prescribed, against their boundary-element
          solution (the like-for-like 2D result) and the measurement; and the velocity in free fall
  cylinder  Cs = F / (rho V^2 R) against penetration V t / R, beside von Karman (pi), Wagner
          (2 pi), the experimental fit of Campbell & Weynberg (1980) and the 2D model of
          Wienke & Oumeraci (2005)
  heel    the 30 deg wedge heeled 10 deg: Fx and Fy; heel 0 gives the symmetric wedge's Fy

Runs mpswedge (or reuses the runs in --out with --no-run) and prints Markdown tables.
  /usr/bin/python3 tools/bodies.py zhao --dp 0.005 --out out/bodies
  /usr/bin/python3 tools/bodies.py cylinder --gravity-off --options "-initial_jitter 0.2" --seeds 0 1 2 3
      (one run per -initial_jitter_seed: the realisations' mean Cs and spread)
"""
import argparse
import csv
import math
import os
import shlex
import statistics
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from mpslog import default_scheme, mpirun, run_or_exit  # noqa: E402


def rows(path):
    with open(os.path.join(path, "force.csv")) as f:
        return [{k: float(v or "nan") for k, v in r.items()} for r in csv.DictReader(f)]


def window_mean(rs, col, t0, t1):
    vals = [r[col] for r in rs if t0 <= r["t"] < t1]
    return statistics.fmean(vals) if vals else float("nan")


def run(args, name, opts):
    out = os.path.join(args.out, name)
    if not args.no_run:
        run_or_exit(mpirun(args.ranks) + [args.exe] + opts + shlex.split(args.options) + ["-dp", str(args.dp), "-output_interval", "0",
                                                            "-output_dir", out, "-progress_interval", "100000"])
    return out


def zhao(args):
    data = list(csv.DictReader(l for l in open(os.path.join(ROOT, "docs/data/zhao1996.csv")) if not l.startswith("#")))
    table = run(args, f"zhao-{args.scheme}", ["-case", "zhao1996", "-scheme", args.scheme])
    free = run(args, f"zhao-free-{args.scheme}", ["-case", "zhao1996", "-scheme", args.scheme, "-motion", "free",
                                                   "-body_mass", "241", "-velocity_table", ""])
    rt, rf = rows(table), rows(free)
    print(f"Zhao et al. 1996, dp {args.dp}, -scheme {args.scheme}: force on the middle 0.2 m (0.2 Fy), mean over "
          "+-1.25 ms around each time (N)\n")
    print("| t (ms) | mpswedge, measured velocity | BEM (Zhao et al.) | mpswedge / BEM | measured | free fall: mpswedge |")
    print("|---|---|---|---|---|---|")
    for d in data:
        t = float(d["t_ms"]) / 1000
        f = 0.2 * window_mean(rt, "Fy", t - 0.00125, t + 0.00125)
        ff = 0.2 * window_mean(rf, "Fy", t - 0.00125, t + 0.00125)
        bem = float(d["force_bem_N"])
        print(f"| {d['t_ms']} | {f:.0f} | {bem:.0f} | {f / bem:.2f} | {d['force_measured_N']} | {ff:.0f} |")
    peak = max(rt, key=lambda r: r["Fy"])
    print(f"\nLargest single-step 0.2 Fy with the measured velocity: {0.2 * peak['Fy']:.0f} N at {1000 * peak['t']:.2f} ms "
          f"(BEM peak 6600 N at 15 ms).\n")
    print("| t (ms) | free fall: body velocity (m/s, down) | measured |\n|---|---|---|")
    for d in data:
        if d["velocity_measured_m_s"]:
            t = float(d["t_ms"]) / 1000
            v = -min(rf, key=lambda r: abs(r["t"] - t))["body_vy"]
            print(f"| {d['t_ms']} | {v:.3f} | {d['velocity_measured_m_s']} ({100 * (v / float(d['velocity_measured_m_s']) - 1):+.1f}%) |")
    zhao_figure(args, data, rt, rf)


def span_velocity(data, column, v0=6.15, mass=241.0, span=1.0, section=0.2, g=9.81):
    """The drop velocity (down) if the force per metre measured on the middle section acted on the
    whole span: dv/dt = g - (span / section) F / mass, trapezoids through the points from F = 0 at
    impact. What a 2D body would do under the experiment's own middle-section force."""
    ts, fs = [0.0], [0.0]
    for d in data:
        ts.append(float(d["t_ms"]) / 1000)
        fs.append(float(d[column]))
    v = [v0]
    for k in range(1, len(ts)):
        dt = ts[k] - ts[k - 1]
        v.append(v[-1] + g * dt - span / section * 0.5 * (fs[k] + fs[k - 1]) * dt / mass)
    return ts, v


def zhao_figure(args, data, rt, rf):
    """docs/figures/zhao1996_free_fall_SCHEME.png: the free fall's force and velocity against the
    measurement, and the velocity the measured (and the BEM) section force would give a 2D body."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    pts = [float(d["t_ms"]) for d in data]
    a.plot([1000 * r["t"] for r in rt], [0.2 * r["Fy"] for r in rt], lw=0.4, color="0.6", label="mpswedge, measured velocity")
    a.plot([1000 * r["t"] for r in rf], [0.2 * r["Fy"] for r in rf], lw=0.4, color="tab:blue", label="mpswedge, free fall")
    a.plot(pts, [float(d["force_bem_N"]) for d in data], "s-", color="k", label="BEM (Zhao et al.)")
    a.errorbar(pts, [float(d["force_measured_N"]) for d in data], yerr=250, fmt="o", color="tab:red", label="measured")
    a.set_xlabel("t (ms)")
    a.set_ylabel("force on the middle 0.2 m (N)")
    a.set_xlim(0, 26)
    a.legend(fontsize=7)
    b.plot([1000 * r["t"] for r in rf], [-r["body_vy"] for r in rf], color="tab:blue", label="mpswedge, free fall (2D)")
    for column, style, label in (("force_measured_N", "--", "measured section force on the whole span"),
                                 ("force_bem_N", ":", "BEM section force on the whole span")):
        ts, v = span_velocity(data, column)
        b.plot([1000 * t for t in ts], v, style, color="k", label=label)
    vm = [(float(d["t_ms"]), float(d["velocity_measured_m_s"])) for d in data if d["velocity_measured_m_s"]]
    b.plot([t for t, _ in vm], [v for _, v in vm], "o", color="tab:red", label="measured")
    b.set_xlabel("t (ms)")
    b.set_ylabel("body velocity, down (m/s)")
    b.set_xlim(0, 26)
    b.legend(fontsize=7)
    fig.suptitle(f"Zhao et al. 1996 drop test, dp {args.dp}, -scheme {args.scheme}", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(ROOT, "docs", "figures", f"zhao1996_free_fall_{args.scheme}.png"), dpi=120)
    plt.close(fig)


def campbell_weynberg(s_over_r):
    """Cs of Campbell & Weynberg (1980) as DNV-RP-C205 writes it, Cs = 5.15 (D/(D + 19 s) + 0.107 s/D)."""
    s_over_d = 0.5 * s_over_r
    return 5.15 * (1 / (1 + 19 * s_over_d) + 0.107 * s_over_d)


def wienke_oumeraci(s_over_r):
    """Cs of the 2D model of Wienke & Oumeraci (2005, Coastal Eng. 52, 435-462): von Karman's
    momentum with Wagner's pile-up for 0 < Vt/R <= 1/8, then a second branch in t' = t - R/(32 V)
    up to Vt/R = 13/32 (the curve jumps from 4.57 to 2.77 at 1/8); None beyond it."""
    tau = s_over_r
    if tau <= 1 / 8:
        return 2 * math.pi - 2 * math.sqrt(tau) * math.atanh(math.sqrt(1 - tau / 4))
    if tau <= 13 / 32:
        tp = tau - 1 / 32
        return math.pi / math.sqrt(6 * tp) - (8 * tp / 3) ** 0.25 * math.atanh(math.sqrt(1 - tp * math.sqrt(6 * tp)))
    return None


CYLINDER_PENETRATIONS = (0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5)


def cylinder_cs(rs, h, half, R=0.1, V=1.0):
    """Cs averaged over h +- half of penetration (units of R)."""
    return window_mean(rs, "Fy", (h - half) * R / V, (h + half) * R / V) / (1000 * V * V * R)


def cylinder_seeds(args, g):
    """One run per -initial_jitter_seed (a disordered start needs -initial_jitter in --options):
    the realisations' mean Cs, their s.d. and the range of their ratios to Campbell & Weynberg."""
    runs = {}
    for seed in args.seeds:
        out = run(args, f"cylinder-{args.scheme}-g{g}-s{seed}", ["-case", "cylinder", "-scheme", args.scheme, "-gravity", g,
                                                                "-initial_jitter_seed", str(seed)])
        runs[seed] = rows(out)
    print(f"Cylinder R 0.1 m at 1 m/s, dp {args.dp}, gravity {g}, -scheme {args.scheme}, options '{args.options}', "
          f"seeds {' '.join(map(str, args.seeds))}: Cs = Fy/(rho V^2 R), mean over +-0.025 R of penetration\n")
    print("| V t / R | Cs of each seed | mean | s.d. | Campbell & Weynberg | mean / C&W | range of the ratios |\n"
          "|---|---|---|---|---|---|---|")
    for h in CYLINDER_PENETRATIONS:
        cs = [cylinder_cs(runs[seed], h, 0.025) for seed in args.seeds]
        cw = campbell_weynberg(h)
        mean, sd = statistics.fmean(cs), statistics.stdev(cs) if len(cs) > 1 else float("nan")
        print(f"| {h:.2f} | {' '.join(f'{c:.2f}' for c in cs)} | {mean:.2f} | {sd:.2f} | {cw:.2f} | {mean / cw:.2f} | "
              f"{min(cs) / cw:.2f}-{max(cs) / cw:.2f} |")


def cylinder(args):
    g = "0" if args.gravity_off else "9.81"
    if args.seeds:
        return cylinder_seeds(args, g)
    out = run(args, f"cylinder-{args.scheme}-g{g}", ["-case", "cylinder", "-scheme", args.scheme, "-gravity", g])
    rs = rows(out)
    R, V = 0.1, 1.0
    print(f"Cylinder R 0.1 m at 1 m/s, dp {args.dp}, gravity {g}, -scheme {args.scheme}: Cs = Fy/(rho V^2 R), mean over "
          "+-0.025 R of penetration\n")
    print("| V t / R | mpswedge | Campbell & Weynberg | ratio | Wienke & Oumeraci | ratio | von Karman | Wagner |\n"
          "|---|---|---|---|---|---|---|---|")
    def mean_cs(h, half):
        return cylinder_cs(rs, h, half, R, V)

    for h in CYLINDER_PENETRATIONS:
        cs = mean_cs(h, 0.025)
        cw, wo = campbell_weynberg(h), wienke_oumeraci(h)
        wo_cells = f"{wo:.2f} | {cs / wo:.2f}" if wo else "- | -"
        print(f"| {h:.2f} | {cs:.2f} | {cw:.2f} | {cs / cw:.2f} | {wo_cells} | {math.pi:.2f} | {2 * math.pi:.2f} |")
    if args.fine:  # where a drop or a step sits, which the +-0.025 R means smear over
        print("\nThe same over +-0.005 R of penetration, every 0.01 R:\n\n"
              "| V t / R | mpswedge | Campbell & Weynberg | ratio |\n|---|---|---|---|")
        for k in range(2, 51):
            h, cs = k / 100, mean_cs(k / 100, 0.005)
            cw = campbell_weynberg(h)
            print(f"| {h:.2f} | {cs:.2f} | {cw:.2f} | {cs / cw:.2f} |")


def heel(args):
    a = run(args, "heel10", ["-case", "wedge30_heel10", "-gravity", "0", "-t_end", "0.15"])
    b = run(args, "heel0", ["-case", "wedge30_heel10", "-heel", "0", "-gravity", "0", "-t_end", "0.15"])
    ra, rb = rows(a), rows(b)
    print(f"wedge30 heeled 10 deg and at heel 0, dp {args.dp}, gravity off: means over 0.02 s stretches (N/m)\n")
    print("| t (s) | Fx, heel 10 | Fy, heel 10 | Fx, heel 0 | Fy, heel 0 |\n|---|---|---|---|---|")
    for t in (0.03, 0.05, 0.07, 0.09, 0.11, 0.13):
        vals = [window_mean(r, c, t - 0.01, t + 0.01) for r in (ra, rb) for c in ("Fx", "Fy")]
        print("| " + f"{t:.2f} | " + " | ".join(f"{v:.1f}" for v in vals) + " |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["zhao", "cylinder", "heel"])
    ap.add_argument("--dp", type=float, default=0.005)
    ap.add_argument("--ranks", type=int, default=2)
    ap.add_argument("--scheme", choices=["paper", "consistent"], default=None, help="-scheme (default: the binary's)")
    ap.add_argument("--options", default="", help="more mpswedge options for every run (e.g. '-consistent_wall_velocity normal'); name --out after them")
    ap.add_argument("--gravity-off", action="store_true", help="cylinder: the slamming part alone")
    ap.add_argument("--fine", action="store_true", help="cylinder: also the means over +-0.005 R, every 0.01 R")
    ap.add_argument("--seeds", type=int, nargs="+", default=None,
                    help="cylinder: one run per -initial_jitter_seed, their mean and spread (give -initial_jitter in --options)")
    ap.add_argument("--out", default="out/bodies")
    ap.add_argument("--exe", default=os.path.join(ROOT, "build", "mpswedge"))
    ap.add_argument("--no-run", action="store_true", help="read the runs already in --out")
    args = ap.parse_args()
    args.scheme = args.scheme or default_scheme(args.exe)
    {"zhao": zhao, "cylinder": cylinder, "heel": heel}[args.what](args)


if __name__ == "__main__":
    main()
