#!/usr/bin/python3
"""Overlays the fill curves of VOF flooding runs (a `water` monitor's volume in
monitors.csv) with the quasi-static fill of one vertical rectangular opening from a sea at
a fixed level (Bernoulli with a discharge coefficient: the orifice law below both levels,
the weir above the lower one; coupling/opening_flow.hpp, thesis Sec. 6.3), and writes the
plot (PNG) and the curves (CSV: t, then one column per run, then quasi_static; m^3).

The defaults are scenarios/flooding-cho-compartment.toml's: floor 0.55 m x 0.515 m, the sea
0.132 m above it, an opening 0.17 m wide over the compartment's 0.186 m, Cd 0.6.

usage: tools/plot_fill.py monitors.csv [monitors2.csv ...] --out fill.png [--label NAME ...]
       [--column flood.volume] [--area 0.28325] [--sea 0.132] [--width 0.17] [--height 0.186]
       [--cd 0.6] [--title T] [--force model.fz]

With --force, a second panel has that monitor's change from t = 0 (N): for the Cho case the
vertical load on the model's walls, the quantity the thesis compares with the experiment
(its Fig. 7.41), against minus the quasi-static water's weight.
"""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path, *columns):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for column in columns:
        if not rows or column not in rows[0]:
            sys.exit(f"plot_fill: {path}: no column '{column}'")
    return [float(r["t"]) for r in rows], *([float(r[c]) for r in rows] for c in columns)


def quasi_static(times, area, sea, width, height, cd, g=9.81):
    """Volume (m^3) at each time: dV/dt = Q(V / area), RK4 in 1 ms steps from dry."""

    def flow(volume):
        inside = volume / area
        low, high = min(inside, sea, height), min(max(inside, sea), height)
        head = sea - inside
        q = cd * width * (math.sqrt(2 * g * abs(head)) * low
                          + 2.0 / 3.0 * math.sqrt(2 * g) * (high - low) ** 1.5)
        return math.copysign(q, head)

    out, v, t, h = [], 0.0, 0.0, 1e-3
    for target in times:
        while t < target - 0.5 * h:
            k1 = flow(v)
            k2 = flow(v + 0.5 * h * k1)
            k3 = flow(v + 0.5 * h * k2)
            k4 = flow(v + h * k3)
            v += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
            t += h
        out.append(v)
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("monitors", nargs="+", help="monitors.csv of VOF runs")
    p.add_argument("--out", required=True, help="PNG to write (the CSV beside it)")
    p.add_argument("--label", nargs="*", help="one name per run")
    p.add_argument("--column", default="flood.volume", help="the water monitor's volume column")
    p.add_argument("--area", type=float, default=0.55 * 0.515, help="floor area, m^2")
    p.add_argument("--sea", type=float, default=0.132, help="sea level above the floor, m")
    p.add_argument("--width", type=float, default=0.17, help="opening width, m")
    p.add_argument("--height", type=float, default=0.186, help="opening height from the floor, m")
    p.add_argument("--cd", type=float, default=0.6, help="discharge coefficient")
    p.add_argument("--title", default="Fill of the Cho et al. (2005) compartment")
    p.add_argument("--force", help="a force column to plot as its change from t = 0 (N)")
    p.add_argument("--rho", type=float, default=1000.0, help="water density, kg/m^3")
    a = p.parse_args()
    labels = a.label or [m for m in a.monitors]
    if len(labels) != len(a.monitors):
        sys.exit("plot_fill: give one --label per monitors.csv")
    runs = [read(m, a.column, *([a.force] if a.force else [])) for m in a.monitors]
    times = runs[0][0]
    qs = quasi_static(times, a.area, a.sea, a.width, a.height, a.cd)
    if a.force:
        fig, (ax, af) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
        for run, label in zip(runs, labels):
            af.plot(run[0], [f - run[2][0] for f in run[2]], label=f"VOF: {label}")
        af.plot(times, [-a.rho * 9.81 * v for v in qs], "k--", label="quasi-static: -weight")
        af.set_ylabel(f"{a.force} - its t = 0 value (N)")
        af.set_xlabel("t (s)")
        af.grid(alpha=0.3)
        af.legend(fontsize=8)
    else:
        fig, ax = plt.subplots(figsize=(7, 4.5))
    for run, label in zip(runs, labels):
        ax.plot(run[0], run[1], label=f"VOF: {label}")
    ax.plot(times, qs, "k--", label=f"quasi-static, Cd {a.cd:g}")
    ax.axhline(a.area * a.sea, color="grey", lw=0.8, ls=":")
    if not a.force:
        ax.set_xlabel("t (s)")
    ax.set_ylabel("floodwater (m$^3$)")
    ax.set_title(a.title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    csv_path = a.out.rsplit(".", 1)[0] + ".csv"
    with open(csv_path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t"] + labels + ["quasi_static"])
        for k, t in enumerate(times):
            row = [t]
            for run in runs:
                rt, rv = run[0], run[1]
                row.append(rv[k] if k < len(rv) and abs(rt[k] - t) < 1e-9 else "")
            w.writerow(row + [qs[k]])
    print(f"plot_fill: wrote {a.out} and {csv_path}")


if __name__ == "__main__":
    main()
