#!/usr/bin/python3
"""Plots what drives the floodwater, from the compare_floodwater.csv of `seaflood compare`, to
a PNG: against the frequency of the fit, the roll and the heel of the apparent gravity (deg
per metre of wave amplitude), the free surface's roll moment per degree of apparent heel
(MN m/deg) and its phase to the apparent heel (deg; a tank passes -90 deg at its resonance).
The rows of one label (a sweep run in several folders) make one curve.

usage: tools/plot_floodwater_drive.py compare_floodwater.csv --out drive.png [--title T]
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLUMNS = ("label", "omega_e_rad_s", "roll_deg_per_m", "apparent_heel_deg_per_m",
           "free_surface_per_heel_Nm_per_deg", "free_surface_phase_deg")


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_floodwater_drive: {path}: no data rows")
    missing = [c for c in COLUMNS if c not in rows[0]]
    if missing:
        sys.exit(f"plot_floodwater_drive: {path}: no column {', '.join(missing)}")
    curves = {}
    for r in rows:
        curves.setdefault(r["label"], []).append(tuple(float(r[c]) for c in COLUMNS[1:]))
    return {label: sorted(points) for label, points in curves.items()}


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("csv")
    p.add_argument("--out", required=True, help="PNG file to write")
    p.add_argument("--title", default="")
    a = p.parse_args()
    curves = read(a.csv)
    fig, (heel, moment, phase) = plt.subplots(3, 1, figsize=(7, 9), dpi=120, sharex=True)
    for label, points in curves.items():
        w, roll, apparent, per_heel, angle = (list(c) for c in zip(*points))
        line, = heel.plot(w, apparent, marker="o", markersize=5, label=label)
        heel.plot(w, roll, marker="s", markersize=4, linestyle=":", color=line.get_color())
        moment.plot(w, [m / 1e6 for m in per_heel], marker="o", markersize=5,
                    color=line.get_color())
        phase.plot(w, angle, marker="o", markersize=5, color=line.get_color())
    heel.set_ylabel("deg/m of wave amplitude\n(solid: apparent heel, dotted: roll)")
    moment.set_ylabel("free-surface moment\nper apparent heel (MN m/deg)")
    phase.set_ylabel("its phase to the\napparent heel (deg)")
    phase.axhline(-90.0, color="grey", linewidth=0.8, linestyle="--")
    phase.set_ylim(-180.0, 180.0)
    phase.set_yticks(range(-180, 181, 45))
    phase.set_xlabel("frequency of the fit $\\omega_e$ (rad/s)")
    for ax in (heel, moment, phase):
        ax.grid(True, alpha=0.3)
    heel.set_title(a.title)
    heel.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(a.out)


if __name__ == "__main__":
    main()
