#!/usr/bin/python3
"""Figures like the paper's, as PNG files in a run's output directory (Debian's python3 with
numpy, matplotlib and h5py; the README's set-up installs them).

  /usr/bin/python3 tools/plots.py force RUN [RUN2 ...] [--labels A B]   # C(t) against MLM (Fig. 5)
  /usr/bin/python3 tools/plots.py snapshots RUN [--times 0.02 0.08 0.18]  # particles by pressure (Figs. 4, 9-11)
  /usr/bin/python3 tools/plots.py pressure RUN      # pressure along the sides against MLM (needs mpswedge-post RUN)
  /usr/bin/python3 tools/plots.py all RUN           # the three for one run

RUN is an -output_dir of mpswedge. The first RUN receives the files.
"""
import argparse
import csv
import glob
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import h5py  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def summary(run):
    with open(os.path.join(run, "summary.json")) as f:
        return json.load(f)


def force_csv(run):
    with open(os.path.join(run, "force.csv")) as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["t"]) for r in rows])
    c = np.array([float(r["C"]) for r in rows])
    return t, c


def plot_force(runs, labels, out):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    s0 = summary(runs[0])
    tsep = s0.get("t_sep", 1.0)
    for k, (run, label) in enumerate(zip(runs, labels)):
        t, c = force_csv(run)
        s = summary(run)
        color = f"C{k}"
        ax.plot(t / tsep, c, lw=0.4, alpha=0.35, color=color)
        # A moving mean over 0.05 t_sep shows the trend under the step-to-step noise.
        w = max(1, int(round(0.05 * tsep / (t[1] - t[0])))) if len(t) > 1 else 1
        cm = np.convolve(c, np.ones(w) / w, mode="same")
        ax.plot(t / tsep, cm, lw=1.4, color=color,
                label=f"{label}: raw mean {s.get('force_coefficient_raw', float('nan')):.2f}, "
                      f"oscillation {s.get('force_oscillation', float('nan')):.2f} (thin: every step; thick: "
                      f"mean over {w} steps)")
    ax.axhline(s0["mlm"], color="k", ls="--", lw=1, label=f"MLM {s0['mlm']:.2f}")
    if s0.get("exact_similarity") is not None:
        ax.axhline(s0["exact_similarity"], color="tab:green", ls=":", lw=1.2,
                   label=f"exact similarity (no gravity) {s0['exact_similarity']:.2f}")
    if s0.get("paper_mps") is not None:
        ax.axhline(s0["paper_mps"], color="tab:red", ls="-.", lw=1, label=f"paper MPS {s0['paper_mps']:.2f}")
    w0, w1 = json.loads(json.dumps(s0["window"]))
    ax.axvspan(w0 / tsep, w1 / tsep, color="0.9", zorder=0, label="fit window")
    ax.set_xlabel("t / t_sep (Wagner)")
    ax.set_ylabel("C = F / (rho V^3 t)")
    ax.set_ylim(0, 2.5 * s0["mlm"])
    ax.set_title(f"{s0['case']}: deadrise {s0['deadrise']:g} deg, dp {s0['dp']:g} m, gravity {s0['gravity']:g}")
    ax.legend(fontsize=7)
    fig.tight_layout()
    path = os.path.join(out, "force_history.png")
    fig.savefig(path, dpi=130)
    print(path)


def snapshot_files(run):
    files = sorted(glob.glob(os.path.join(run, "snapshots", "snap_*.h5")))
    return [(h5py.File(f, "r").attrs["time"], f) for f in files]


def plot_snapshots(run, times):
    snaps = snapshot_files(run)
    if not snaps:
        raise SystemExit(f"{run}: no snapshots (run mpswedge with -output_interval)")
    s = summary(run)
    if not times:
        times = [0.02, 0.08, 0.16] if s.get("scene") == "wedge" else [snaps[-1][0]]
    chosen = []
    for tw in times:
        t, f = min(snaps, key=lambda e: abs(e[0] - tw))
        if (t, f) not in chosen:
            chosen.append((t, f))
    fig, axes = plt.subplots(len(chosen), 1, figsize=(7, 2.8 * len(chosen)), squeeze=False)
    for ax, (t, f) in zip(axes[:, 0], chosen):
        with h5py.File(f, "r") as h:
            pos, p, kind = h["position"][:], h["pressure"][:], h["kind"][:]
            xc, half, depth = h.attrs["wedge_x"], h.attrs["wedge_half_breadth"], h.attrs["water_depth"]
        if s.get("scene") == "wedge":
            span = max(2.5 * half, 0.3)
            box = (xc - span, xc + span, depth - 0.6 * span, depth + 0.5 * span)
        else:
            box = (pos[:, 0].min(), pos[:, 0].max(), pos[:, 1].min(), pos[:, 1].max())
        inside = (pos[:, 0] > box[0]) & (pos[:, 0] < box[1]) & (pos[:, 1] > box[2]) & (pos[:, 1] < box[3])
        fluid, solid = inside & (kind == 0), inside & (kind != 0)
        size = max(0.3, 3000.0 / max(1, fluid.sum()))
        ax.scatter(pos[solid, 0], pos[solid, 1], s=size, c="0.35", lw=0)
        sc = ax.scatter(pos[fluid, 0], pos[fluid, 1], s=size, c=p[fluid], cmap="jet", lw=0,
                        vmin=0, vmax=np.percentile(p[fluid], 99.5) if fluid.any() else 1)
        fig.colorbar(sc, ax=ax, label="p (Pa)")
        ax.set_aspect("equal")
        ax.set_xlim(box[0], box[1])
        ax.set_ylim(box[2], box[3])
        ax.set_title(f"{s['case']}, t = {t:.3f} s")
    fig.tight_layout()
    path = os.path.join(run, "snapshots.png")
    fig.savefig(path, dpi=130)
    print(path)


def plot_pressure(run):
    files = sorted(glob.glob(os.path.join(run, "post", "pressure_t*.csv")))
    if not files:
        raise SystemExit(f"{run}: no post/pressure_t*.csv; run mpswedge-post {run} first")
    s = summary(run)
    fig, ax = plt.subplots(figsize=(7, 4.2))
    for f in files:
        with open(f) as fh:
            rows = list(csv.DictReader(fh))
        sc = np.array([float(r["s_over_c_wagner"]) for r in rows])
        p = np.array([float(r["p_over_rhoV2"]) for r in rows])
        t = float(os.path.basename(f)[len("pressure_t"):-4])
        ax.plot(sc, p, "o", ms=2.5, label=f"MPS, t = {t:.3f} s")
    b = math.radians(s["deadrise"])
    k = math.pi / (2 * math.tan(b))
    u = (k - math.sqrt(k * k - math.sin(b) ** 2 * math.cos(b) ** 2)) / math.sin(b) ** 2
    sstar = math.sqrt(1 - u * u)
    ss = np.linspace(0, sstar, 400)
    mlm = k / np.sqrt(1 - ss ** 2) - 0.5 - ss ** 2 / (2 * (1 - ss ** 2) * (1 + math.tan(b) ** 2))
    ax.plot(ss, np.maximum(mlm, 0), "k-", lw=1.2, label="MLM (no gravity)")
    ax.set_xlabel("x / c,  c = k V t (Wagner)")
    ax.set_ylabel("p / (rho V^2)")
    ax.set_xlim(0, 1.6)
    ax.set_ylim(0, max(3, 1.3 * np.nanmax(mlm[: int(0.97 * len(mlm))])))
    ax.set_title(f"{s['case']}: pressure along the wedge sides (gravity {s['gravity']:g})")
    ax.legend(fontsize=7)
    fig.tight_layout()
    path = os.path.join(run, "pressure_along_wedge.png")
    fig.savefig(path, dpi=130)
    print(path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("what", choices=["force", "snapshots", "pressure", "all"])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--labels", nargs="*")
    ap.add_argument("--times", nargs="*", type=float)
    a = ap.parse_args()
    labels = a.labels or [summary(r).get("placement", os.path.basename(r.rstrip("/"))) for r in a.runs]
    if a.what in ("force", "all"):
        plot_force(a.runs, labels, a.runs[0])
    if a.what in ("snapshots", "all"):
        plot_snapshots(a.runs[0], a.times)
    if a.what in ("pressure", "all"):
        plot_pressure(a.runs[0])


if __name__ == "__main__":
    main()
