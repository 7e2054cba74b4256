#!/usr/bin/python3
"""Overlays the flooding of ship runs (seaflood run, kind "ship"): each compartment's water
volume from flooding.csv, one panel per compartment, one line per run (CFD against
quasi-static, say), and below them the heave (mm), roll and pitch (deg) from motions.csv
(left out when every run is fixed).
Writes the plot (PNG) and the curves (CSV on the first run's times: t, then
<label>.<compartment> in m^3; the other runs interpolated linearly, empty past their end).

usage: tools/plot_flooding.py RUN_DIR [RUN_DIR ...] --out flooding.png [--label NAME ...]
       [--compartments R21S,R21,...] [--title T]

Compartments: those that hold water in any run, in the first run's column order.
"""
import argparse
import bisect
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_table(path):
    if not os.path.exists(path):
        sys.exit(f"plot_flooding: {path}: no such file")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows or "t" not in rows[0]:
        sys.exit(f"plot_flooding: {path}: no rows with a column 't'")
    return {k: [float(r[k]) if r[k] not in ("", "nan") else float("nan") for r in rows]
            for k in rows[0]}


def interpolate(ts, vs, t):
    if t < ts[0] or t > ts[-1]:
        return None
    i = bisect.bisect_left(ts, t)
    if ts[i] == t or i == 0:
        return vs[i]
    w = (t - ts[i - 1]) / (ts[i] - ts[i - 1])
    return (1 - w) * vs[i - 1] + w * vs[i]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out", required=True, help="PNG; the CSV is written beside it")
    ap.add_argument("--label", action="append", default=[])
    ap.add_argument("--compartments", default="")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    labels = a.label + [os.path.basename(os.path.normpath(r)) for r in a.runs[len(a.label):]]
    floods = [read_table(os.path.join(r, "flooding.csv")) for r in a.runs]
    motions = [read_table(os.path.join(r, "motions.csv")) for r in a.runs]
    if a.compartments:
        names = a.compartments.split(",")
    else:
        # (a compartment has a level column; an opening's volume_m3 is its flow's integral)
        names = [k[: -len(".level_m")] for k in floods[0] if k.endswith(".level_m")]
        names = [n for n in names if any(max(f.get(n + ".volume_m3", [0.0])) > 0 for f in floods)]
    for f, r in zip(floods, a.runs):
        for n in names:
            if n + ".volume_m3" not in f:
                sys.exit(f"plot_flooding: {r}/flooding.csv: no column '{n}.volume_m3'")

    def moves(m):  # a fixed run's motions are the equilibrium's, constant to round-off
        return any(k in m and max(m[k]) - min(m[k]) > 1e-9 for k in ("heave", "roll_deg", "pitch_deg"))

    with_motions = any(moves(m) for m in motions)
    cols = 3
    rows = (len(names) + cols - 1) // cols + (1 if with_motions else 0)
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 2.6 * rows), squeeze=False)
    for k, n in enumerate(names):
        ax = axes[k // cols][k % cols]
        for f, lab in zip(floods, labels):
            ax.plot(f["t"], [1e3 * v for v in f[n + ".volume_m3"]], label=lab)
        ax.set_title(n, fontsize=9)
        ax.set_ylabel("water (L)")
        ax.grid(alpha=0.3)
    for k in range(len(names), (rows - (1 if with_motions else 0)) * cols):
        axes[k // cols][k % cols].axis("off")
    motion_panels = (("heave", 1e3, "heave (mm)"), ("roll_deg", 1.0, "roll (deg)"),
                     ("pitch_deg", 1.0, "pitch (deg)"))
    for c, (key, scale, unit) in enumerate(motion_panels if with_motions else ()):
        ax = axes[rows - 1][c]
        for m, lab in zip(motions, labels):
            if key in m:
                ax.plot(m["t"], [scale * v for v in m[key]], label=lab)
        ax.set_ylabel(unit)
        ax.set_xlabel("t (s)")
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    if a.title:
        fig.suptitle(a.title, fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)

    base = os.path.splitext(a.out)[0] + ".csv"
    with open(base, "w", newline="") as out:
        w = csv.writer(out)
        w.writerow(["t"] + [f"{lab}.{n}" for lab in labels for n in names])
        for t in floods[0]["t"]:
            row = [t]
            for f in floods:
                for n in names:
                    v = interpolate(f["t"], f[n + ".volume_m3"], t)
                    row.append("" if v is None else f"{v:.6g}")
            w.writerow(row)
    print(f"plot_flooding: wrote {a.out} and {base}")


if __name__ == "__main__":
    main()
