#!/usr/bin/python3
"""Zhou et al. (1999) dam break: seaflood's monitors against interFoam's, same grid.

    tools/compare_zhou.py --seaflood RUN/monitors.csv --interfoam CASE_DIR \
        [--out DIR] [--split 1.48] [--label-a seaflood] [--label-b interFoam]

Reads seaflood's monitors.csv (columns t, H1, H2, P1, front; SI units: s, m, Pa) and
the probes that bench/interfoam-zhou/system/monitors makes interFoam write
(CASE_DIR/postProcessing/{columns,wallPressure}/<t0>/...). The interFoam probes are
turned into seaflood's monitor definitions (ns/monitors.cpp):

  H1, H2  sum of alpha * dz over the cell column that holds x = 2.725 m / 2.228 m;
  front   leading face of the last bottom-row cell with alpha > 0.5, plus the next
          cell's alpha times its width;
  P1      mean of the cell-centre pressures at (3.21, 0.15) and (3.21, 0.17), i.e.
          the linear interpolation to z = 0.16 m in the wall column; interFoam's p
          (hRef = 0) is shifted by rho_air |g| H = 1.0 * 9.81 * 1.8 = 17.658 Pa so that
          it is zero on the open top, as seaflood's is.

Both series are put on a common time grid (seaflood's output times inside the overlap
of the two runs; interFoam linearly interpolated there) and, per monitor, the script
prints the RMS and maximum difference, over the whole run and before and after
t = --split s (default 1.48 s, t sqrt(g/h0) = 6, where the thesis says the computed
and measured curves part as the wave breaks), and each code's peak value and time and
arrival time. --out DIR writes compare.png (overlay), compare.csv (the common grid)
and compare.json (the numbers). With --seaflood given twice (and --interfoam absent)
it compares two seaflood runs instead.
"""
import argparse
import csv
import glob
import json
import math
import os
import sys

import numpy as np

G = 9.81
H0 = 0.6          # m, initial column height
RHO_W = 1000.0    # kg/m^3
RHO_A = 1.0       # kg/m^3 (bench/interfoam-zhou/constant/transportProperties)
TANK_H = 1.8      # m
DX = 0.02         # m, the 161 x 90 grid (interFoam case)
NX, NZ = 161, 90
P_TOP_SHIFT = RHO_A * G * TANK_H   # Pa: interFoam p at the open top is -rho_a g H
MONITORS = ("H1", "H2", "P1", "front")
UNITS = {"H1": "m", "H2": "m", "P1": "Pa", "front": "m"}
# Arrival: first time a monitor exceeds this (H: wetted; P1: impact above the air
# column, 16-17 Pa; front: reaches the right wall's cell).
ARRIVAL = {"H1": 0.01, "H2": 0.01, "P1": 200.0, "front": 3.22 - DX}


def read_seaflood(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    out = {"t": np.array([float(r["t"]) for r in rows])}
    for m in MONITORS:
        out[m] = np.array([float(r[m]) for r in rows])
    return out


def read_probe_file(path):
    """Time column and the probe columns of an OpenFOAM probes file (scalar field)."""
    data = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            data.append([float(v) for v in line.split()])
    return np.array(data)


def probe_series(case, fo, field):
    """Concatenate the probe file over the start-time folders (a restarted run)."""
    parts = []
    for d in sorted(glob.glob(os.path.join(case, "postProcessing", fo, "*")),
                    key=lambda p: float(os.path.basename(p))):
        f = os.path.join(d, field)
        if os.path.exists(f):
            parts.append(read_probe_file(f))
    if not parts:
        sys.exit(f"compare_zhou: no {fo}/*/{field} under {case}/postProcessing "
                 "(run interFoam with bench/interfoam-zhou/system/monitors)")
    a = np.vstack(parts)
    _, keep = np.unique(a[:, 0], return_index=True)   # drop repeated times at a restart
    return a[keep]


def seaflood_front(alpha_row):
    wet = np.nonzero(alpha_row > 0.5)[0]
    if wet.size == 0:
        return 0.0
    last = wet[-1]
    front = (last + 1) * DX
    if last + 1 < NX:
        front += min(max(alpha_row[last + 1], 0.0), 1.0) * DX
    return front


def read_interfoam(case):
    cols = probe_series(case, "columns", "alpha.water")
    t = cols[:, 0]
    a = np.clip(cols[:, 1:], 0.0, 1.0)
    if a.shape[1] != 2 * NZ + NX:
        sys.exit(f"compare_zhou: expected {2 * NZ + NX} alpha probes, found {a.shape[1]}")
    out = {"t": t,
           "H1": a[:, :NZ].sum(axis=1) * DX,
           "H2": a[:, NZ:2 * NZ].sum(axis=1) * DX,
           "front": np.array([seaflood_front(cols[i, 1 + 2 * NZ:]) for i in range(len(t))])}
    p = probe_series(case, "wallPressure", "p")
    out["tP"] = p[:, 0]
    out["P1"] = 0.5 * (p[:, 1] + p[:, 2]) + P_TOP_SHIFT
    return out


def first_crossing(t, y, level):
    i = np.nonzero(y > level)[0]
    if i.size == 0:
        return None
    i = i[0]
    if i == 0:
        return float(t[0])
    return float(t[i - 1] + (level - y[i - 1]) / (y[i] - y[i - 1]) * (t[i] - t[i - 1]))


def stats(diff):
    if diff.size == 0:
        return None, None
    return float(np.sqrt(np.mean(diff ** 2))), float(np.max(np.abs(diff)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seaflood", action="append", required=True)
    ap.add_argument("--interfoam")
    ap.add_argument("--out")
    ap.add_argument("--split", type=float, default=1.48)
    ap.add_argument("--label-a", default="seaflood")
    ap.add_argument("--label-b", default="interFoam")
    args = ap.parse_args()

    a = read_seaflood(args.seaflood[0])
    if args.interfoam:
        b = read_interfoam(args.interfoam)
        b_p_t = b["tP"]
    elif len(args.seaflood) == 2:
        b = read_seaflood(args.seaflood[1])
        b_p_t = b["t"]
    else:
        sys.exit("compare_zhou: give --interfoam CASE or a second --seaflood")

    t_end = min(a["t"][-1], b["t"][-1], b_p_t[-1])
    t_beg = max(b["t"][0], b_p_t[0])
    sel = (a["t"] >= t_beg - 1e-12) & (a["t"] <= t_end + 1e-12)
    t = a["t"][sel]
    res = {"t_range": [float(t[0]), float(t[-1])], "samples": int(t.size),
           "split": args.split, "monitors": {}}
    common = {"t": t}
    print(f"Zhou dam break: {args.label_a} - {args.label_b}, common grid of {t.size} samples, "
          f"t = {t[0]:.3f} .. {t[-1]:.3f} s")
    hdr = (f"{'monitor':8s} {'RMS diff':>10s} {'max diff':>10s} {'at t':>6s} "
           f"{'RMS <split':>10s} {'RMS >split':>10s} | "
           f"{'peak A':>9s} {'t':>6s} {'peak B':>9s} {'t':>6s} | {'arr A':>6s} {'arr B':>6s}")
    print(hdr)
    for m in MONITORS:
        tb = b_p_t if m == "P1" else b["t"]
        ya = a[m][sel]
        yb = np.interp(t, tb, b[m])
        common[m + "_a"], common[m + "_b"] = ya, yb
        d = ya - yb
        rms, mx = stats(d)
        imax = int(np.argmax(np.abs(d)))
        rms_lo, _ = stats(d[t < args.split])
        rms_hi, _ = stats(d[t >= args.split])
        ia, ib = int(np.argmax(ya)), int(np.argmax(yb))
        # interFoam's P1 is sampled every step: its own peak, not only the resampled one.
        win = (tb >= t[0]) & (tb <= t[-1])
        ibr = int(np.argmax(np.where(win, b[m], -np.inf)))
        r = {"unit": UNITS[m], "rms": rms, "max": mx, "t_max": float(t[imax]),
             "rms_before_split": rms_lo, "rms_after_split": rms_hi,
             "peak_a": float(ya[ia]), "t_peak_a": float(t[ia]),
             "peak_b": float(yb[ib]), "t_peak_b": float(t[ib]),
             "peak_b_raw": float(b[m][ibr]), "t_peak_b_raw": float(tb[ibr]),
             "arrival_a": first_crossing(t, ya, ARRIVAL[m]),
             "arrival_b": first_crossing(tb, b[m], ARRIVAL[m]),
             "arrival_level": ARRIVAL[m]}
        # Means over the run, as fractions of the thesis's reference scales (h0, rho g h0).
        scale = RHO_W * G * H0 if m == "P1" else H0
        r["rms_over_scale"] = rms / scale
        res["monitors"][m] = r
        fmt = (lambda v: f"{v:10.1f}") if m == "P1" else (lambda v: f"{v:10.4f}")
        fmtp = (lambda v: f"{v:9.1f}") if m == "P1" else (lambda v: f"{v:9.4f}")
        arr = lambda v: "  none" if v is None else f"{v:6.3f}"
        print(f"{m + ' (' + UNITS[m] + ')':8s} {fmt(rms)} {fmt(mx)} {t[imax]:6.3f} "
              f"{fmt(rms_lo) if rms_lo is not None else '       n/a'} "
              f"{fmt(rms_hi) if rms_hi is not None else '       n/a'} | "
              f"{fmtp(ya[ia])} {t[ia]:6.3f} {fmtp(yb[ib])} {t[ib]:6.3f} | "
              f"{arr(r['arrival_a'])} {arr(r['arrival_b'])}")
    if args.interfoam:
        r = res["monitors"]["P1"]
        print(f"interFoam P1 sampled every step: peak {r['peak_b_raw']:.1f} Pa at "
              f"t = {r['t_peak_b_raw']:.4f} s")
    print(f"(A = {args.label_a}, B = {args.label_b}; diff = A - B; split at t = {args.split} s; "
          f"arrival: first time H > 0.01 m, P1 > 200 Pa, front > 3.20 m)")

    if args.out:
        os.makedirs(args.out, exist_ok=True)
        with open(os.path.join(args.out, "compare.json"), "w") as f:
            json.dump(res, f, indent=1)
        keys = list(common)
        with open(os.path.join(args.out, "compare.csv"), "w") as f:
            f.write(",".join(keys) + "\n")
            for i in range(t.size):
                f.write(",".join(f"{common[k][i]:.6g}" for k in keys) + "\n")
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(4, 1, figsize=(8, 10), sharex=True)
        ts = math.sqrt(G / H0)
        for ax, m in zip(axes, MONITORS):
            tb = b_p_t if m == "P1" else b["t"]
            win = tb <= t[-1] + 1e-12
            scale = RHO_W * G * H0 if m == "P1" else H0
            ax.plot(a["t"][sel] * ts, a[m][sel] / scale, label=args.label_a, lw=1.2)
            ax.plot(tb[win] * ts, b[m][win] / scale, label=args.label_b, lw=1.0)
            ax.set_ylabel({"H1": "H1 / h0", "H2": "H2 / h0", "P1": "P1 / (rho g h0)",
                           "front": "front x / h0"}[m])
            ax.axvline(args.split * ts, color="0.7", lw=0.8, ls="--")
            ax.grid(alpha=0.3)
        axes[0].legend()
        axes[-1].set_xlabel("t sqrt(g / h0)")
        axes[0].set_title("Zhou et al. (1999) dam break, 161 x 90")
        fig.tight_layout()
        fig.savefig(os.path.join(args.out, "compare.png"), dpi=110)
        print(f"wrote {args.out}/compare.png, compare.csv, compare.json")


if __name__ == "__main__":
    main()
