#!/usr/bin/python3
"""Plots the roll angle of one or more ship runs (motions.csv of `seaflood run`) against
time to a PNG: roll decay curves side by side.

usage: tools/plot_decay.py motions.csv [motions2.csv ...] --out decay.png [--label NAME ...]
                           [--components decay_components.csv]

--components adds a panel with the damping of each roll-moment component per roll cycle
(`seaflood decay`'s decay_components.csv, N m s/rad; positive takes energy out of the roll).
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("files", nargs="+")
    p.add_argument("--out", required=True)
    p.add_argument("--label", nargs="*")
    p.add_argument("--column", default="roll_deg")
    p.add_argument("--components")
    a = p.parse_args()
    if a.components:
        fig, (ax, bx) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    else:
        fig, ax = plt.subplots(figsize=(8, 4))
    for i, path in enumerate(a.files):
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        if not rows or a.column not in rows[0]:
            sys.exit(f"plot_decay: {path}: no '{a.column}' column")
        label = a.label[i] if a.label and i < len(a.label) else path
        ax.plot([float(r["t"]) for r in rows], [float(r[a.column]) for r in rows], label=label)
    if not a.components:
        ax.set_xlabel("t (s)")
    ax.set_ylabel(a.column.replace("_deg", " (deg)"))
    ax.grid(True, alpha=0.3)
    ax.legend()
    if a.components:
        with open(a.components, newline="") as f:
            cycles = list(csv.DictReader(f))
        mid = [0.5 * (float(c["t_start"]) + float(c["t_end"])) for c in cycles]
        names = [k for k in (cycles[0].keys() if cycles else []) if k.startswith("B_")]
        for k in names:
            values = [float(c[k]) for c in cycles]
            if any(v != 0.0 for v in values):
                bx.plot(mid, values, "o-", label=k[2:].replace("_Nms_per_rad", ""))
        bx.axhline(0.0, color="k", lw=0.5)
        bx.set_xlabel("t (s), the middle of each roll cycle")
        bx.set_ylabel("damping B (N m s/rad)")
        bx.grid(True, alpha=0.3)
        if names:
            bx.legend()
    fig.tight_layout()
    fig.savefig(a.out, dpi=120)


if __name__ == "__main__":
    main()
