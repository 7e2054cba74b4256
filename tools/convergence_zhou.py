#!/usr/bin/python3
"""Grid and time-step convergence of the Zhou dam break, reported as thesis Sec. 7.1.1 does.

    tools/convergence_zhou.py --study NAME --ratio-from cells|courant \
        --run LABEL=DIR [--run LABEL=DIR ...]  (fine first, then medium, coarse)
        [--json OUT.json] [--md OUT.md]

Each DIR is a `seaflood run` output of scenarios/dambreak-zhou-2d.toml (monitors.csv,
resolved.toml). The three runs are given fine, medium, coarse (S1, S2, S3). The
refinement ratios are r21 = sqrt(N1 / N2) (cell counts, 2-D) for --ratio-from cells,
or Co2 / Co1 for --ratio-from courant.

Verification after Stern, Wilson, Coleman and Paterson (2001), J. Fluids Eng. 123, 793:
  eps21 = S2 - S1, eps32 = S3 - S2, R = eps21 / eps32;
  0 < R < 1 monotonic convergence, R < 0 oscillatory, R >= 1 divergence;
  p = ln(eps32 / eps21) / ln r (solved by fixed-point iteration when r21 != r32,
      Celik et al. 2008, J. Fluids Eng. 130, 078001);
  delta_RE = eps21 / (r21^p - 1)  (error of the fine solution, Richardson);
  C = (r21^p - 1) / (r21^p_th - 1), p_th = 1 (the thesis's Tables 7.2 and 7.4 follow
      from p_th = 1: e.g. R_T = 0.46 -> p_T = 1.12, C_T = (2^1.12 - 1)/(2 - 1) = 1.18);
  U = [9.6 (1 - C)^2 + 1.1] |delta_RE| if |1 - C| < 0.125, else [2 |1 - C| + 1] |delta_RE|;
  corrected: delta = C delta_RE, U_c = [2.4 (1 - C)^2 + 0.1] |delta_RE| if |1 - C| < 0.125,
      else |1 - C| |delta_RE|;
  GCI_fine = 1.25 |eps21| / (r21^p - 1) (Roache), for comparison;
  oscillatory: U = (max S - min S) / 2; divergent: no estimate.
Values are also given as a percentage of the thesis's reference scales: h0 = 0.6 m for
lengths (heights, front), rho g h0 = 5886 Pa for pressure, sqrt(h0 / g) = 0.247 s for times.

Quantities: the surge front at fixed times before the impact; H1 and H2 at fixed times;
P1's impact time (first P1 > 200 Pa; the air column reads 17 Pa), P1 at fixed times after
the impact and its time integral (impulse) over the run. Up to 1 s P1 has no distinct
first peak on these grids (it rises while the jet runs up the wall; the thesis's first
peak is at t sqrt(g/h0) = 6, 1.48 s), so the largest P1 up to --p1-window s and its time
are only printed, not verified. And, as the thesis does, the mean
change of the H1 and P1 histories over the run, eps_mean = sum |S_finer - S_coarser| / n
/ scale (always positive, so it cannot show oscillatory convergence).
"""
import argparse
import csv
import json
import math
import sys

import numpy as np

G, H0, RHO = 9.81, 0.6, 1000.0
SCALE = {"m": H0, "Pa": RHO * G * H0, "s": math.sqrt(H0 / G),
         "Pa s": RHO * G * H0 * math.sqrt(H0 / G)}
P_TH = 1.0


def read_monitors(d):
    with open(f"{d}/monitors.csv") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def read_resolved(d):
    """cells and courant from resolved.toml (just the two lines needed)."""
    cells = courant = None
    with open(f"{d}/resolved.toml") as f:
        for line in f:
            s = line.split("#")[0].strip()
            if s.startswith("cells") and "=" in s:
                cells = [int(v) for v in s.split("=")[1].strip(" []").split(",")]
            elif s.startswith("courant") and "=" in s:
                courant = float(s.split("=")[1])
    return cells, courant


def value_at(m, key, t):
    i = int(np.argmin(np.abs(m["t"] - t)))
    if abs(m["t"][i] - t) > 1e-9:
        # not an output time: interpolate (output.every should divide t)
        return float(np.interp(t, m["t"], m[key]))
    return float(m[key][i])


def first_crossing(t, y, level):
    i = np.nonzero(y > level)[0]
    if i.size == 0:
        return float("nan")
    i = i[0]
    if i == 0:
        return float(t[0])
    return float(t[i - 1] + (level - y[i - 1]) / (y[i] - y[i - 1]) * (t[i] - t[i - 1]))


def observed_order(e21, e32, r21, r32):
    ratio = e32 / e21
    s = 1.0 if ratio > 0 else -1.0
    p = abs(math.log(abs(ratio))) / math.log(r21)
    if abs(r21 - r32) < 1e-12:
        return math.log(abs(ratio)) / math.log(r21) if ratio > 0 else p
    for _ in range(200):
        q = math.log((r21 ** p - s) / (r32 ** p - s))
        p_new = abs(math.log(abs(ratio)) + q) / math.log(r21)
        if abs(p_new - p) < 1e-10:
            p = p_new
            break
        p = p_new
    return p


def verify(S, r21, r32, scale):
    S1, S2, S3 = S
    e21, e32 = S2 - S1, S3 - S2
    out = {"S1": S1, "S2": S2, "S3": S3, "eps21": e21, "eps32": e32, "scale": scale}
    if e32 == 0.0 or not all(math.isfinite(v) for v in S):
        out.update(R=float("nan"), kind="undefined")
        return out
    R = e21 / e32
    out["R"] = R
    if e21 == 0.0:
        out["kind"] = "converged (eps21 = 0)"
        return out
    if R < 0:
        out["kind"] = "oscillatory"
        out["U"] = 0.5 * (max(S) - min(S))
        return out
    if R >= 1:
        out["kind"] = "divergent"
        return out
    out["kind"] = "monotonic"
    p = observed_order(e21, e32, r21, r32)
    d_re = e21 / (r21 ** p - 1.0)
    C = (r21 ** p - 1.0) / (r21 ** P_TH - 1.0)
    a = abs(1.0 - C)
    U = (9.6 * (1 - C) ** 2 + 1.1) * abs(d_re) if a < 0.125 else (2 * a + 1) * abs(d_re)
    Uc = (2.4 * (1 - C) ** 2 + 0.1) * abs(d_re) if a < 0.125 else a * abs(d_re)
    out.update(p=p, C=C, delta_RE=d_re, U=U, delta_c=C * d_re, U_c=Uc,
               GCI=1.25 * abs(e21) / (r21 ** p - 1.0))
    return out


def mean_change(fine, coarse, key, scale, t_end):
    """eps_mean = mean |S_finer - S_coarser| / scale on the coarser run's output times."""
    t = coarse["t"][coarse["t"] <= t_end + 1e-9]
    a = np.interp(t, fine["t"], fine[key])
    b = np.interp(t, coarse["t"], coarse[key])
    return float(np.mean(np.abs(a - b)) / scale)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--study", required=True)
    ap.add_argument("--ratio-from", choices=("cells", "courant"), required=True)
    ap.add_argument("--run", action="append", required=True, help="LABEL=DIR, fine first")
    ap.add_argument("--front-times", default="0.1,0.2,0.3,0.4,0.5")
    ap.add_argument("--height-times", default="0.6,0.8,1.0")
    ap.add_argument("--p1-times", default="0.7,0.8,0.9,1.0")
    ap.add_argument("--p1-window", type=float, default=1.0)
    ap.add_argument("--json")
    ap.add_argument("--md")
    args = ap.parse_args()
    if len(args.run) != 3:
        sys.exit("convergence_zhou: give exactly three --run LABEL=DIR, fine first")
    labels, dirs = zip(*(r.split("=", 1) for r in args.run))
    mons = [read_monitors(d) for d in dirs]
    res = [read_resolved(d) for d in dirs]
    if args.ratio_from == "cells":
        n = [c[0] * c[-1] for c, _ in res]
        r21, r32 = math.sqrt(n[0] / n[1]), math.sqrt(n[1] / n[2])
    else:
        co = [c for _, c in res]
        r21, r32 = co[1] / co[0], co[2] / co[1]
    t_end = min(m["t"][-1] for m in mons)

    rows = []   # (name, unit, S triple)
    for t in (float(v) for v in args.front_times.split(",")):
        if t <= t_end + 1e-9:
            rows.append((f"front at t = {t:g} s", "m", [value_at(m, "front", t) for m in mons]))
    for key in ("H1", "H2"):
        for t in (float(v) for v in args.height_times.split(",")):
            if t <= t_end + 1e-9:
                rows.append((f"{key} at t = {t:g} s", "m", [value_at(m, key, t) for m in mons]))
    rows.append(("P1 impact time (P1 > 200 Pa)", "s",
                 [first_crossing(m["t"], m["P1"], 200.0) for m in mons]))
    for t in (float(v) for v in args.p1_times.split(",")):
        if t <= t_end + 1e-9:
            rows.append((f"P1 at t = {t:g} s", "Pa", [value_at(m, "P1", t) for m in mons]))
    imp = []
    for m in mons:
        sel = m["t"] <= t_end + 1e-9
        imp.append(float(np.trapz(m["P1"][sel], m["t"][sel])))
    rows.append((f"P1 impulse, integral of P1 over 0-{t_end:g} s", "Pa s", imp))
    win = min(args.p1_window, t_end)
    pk = []
    for m in mons:
        sel = m["t"] <= win + 1e-9
        i = int(np.argmax(m["P1"][sel]))
        pk.append((float(m["P1"][sel][i]), float(m["t"][sel][i])))

    results = []
    for name, unit, S in rows:
        v = verify(S, r21, r32, SCALE[unit])
        v.update(name=name, unit=unit)
        results.append(v)
    # Thesis style: mean change over the histories.
    for key, unit in (("H1", "m"), ("P1", "Pa")):
        e21 = mean_change(mons[0], mons[1], key, SCALE[unit], t_end)
        e32 = mean_change(mons[1], mons[2], key, SCALE[unit], t_end)
        v = {"name": f"{key} history, eps_mean over 0-{t_end:g} s (thesis)", "unit": "-",
             "eps21": e21, "eps32": e32, "R": e21 / e32 if e32 else float("nan")}
        if e32 and 0 < v["R"] < 1:
            p = observed_order(e21, e32, r21, r32)
            d_re = e21 / (r21 ** p - 1.0)
            C = (r21 ** p - 1.0) / (r21 ** P_TH - 1.0)
            a = abs(1.0 - C)
            U = (9.6 * (1 - C) ** 2 + 1.1) * d_re if a < 0.125 else (2 * a + 1) * d_re
            Uc = (2.4 * (1 - C) ** 2 + 0.1) * d_re if a < 0.125 else a * d_re
            v.update(kind="R < 1", p=p, C=C, delta_RE=d_re, U=U, delta_c=C * d_re, U_c=Uc,
                     GCI=1.25 * e21 / (r21 ** p - 1.0), scale=1.0)
        else:
            v["kind"] = "R >= 1" if e32 else "undefined"
            v["scale"] = 1.0
        v["S1"] = v["S2"] = v["S3"] = float("nan")
        results.append(v)

    # ---- table ----
    def f(v, fmt):
        return "-" if v is None or (isinstance(v, float) and not math.isfinite(v)) else fmt % v

    lines = []
    lines.append(f"### {args.study}: {', '.join(labels)} (S1 fine, S2, S3 coarse), "
                 f"r21 = {r21:.4f}, r32 = {r32:.4f}, runs to {t_end:g} s")
    lines.append("")
    lines.append("| quantity | S1 | S2 | S3 | R | kind | p | C | U (% scale) | "
                 "delta_c (% scale) | U_c (% scale) | GCI (% scale) |")
    lines.append("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for v in results:
        sc = v["scale"]
        pct = lambda key: f(v.get(key, float("nan")) / sc * 100.0, "%.2f")
        if v["unit"] == "-":
            s = ["-", "-", "-"]
            pct = lambda key: f(v.get(key, float("nan")) * 100.0, "%.2f")
            name = v["name"] + f" [eps21 {v['eps21'] * 100:.2f}%, eps32 {v['eps32'] * 100:.2f}%]"
        else:
            fmt = "%.1f" if v["unit"] == "Pa" else "%.4f"
            s = [f(v[k], fmt) for k in ("S1", "S2", "S3")]
            name = f"{v['name']} ({v['unit']})"
        lines.append(f"| {name} | {s[0]} | {s[1]} | {s[2]} | {f(v.get('R'), '%.3f')} | "
                     f"{v['kind']} | {f(v.get('p'), '%.2f')} | {f(v.get('C'), '%.2f')} | "
                     f"{pct('U')} | {pct('delta_c')} | {pct('U_c')} | {pct('GCI')} |")
    lines.append("")
    lines.append("Largest P1 up to %g s (S1, S2, S3): %s. A first impact peak is a peak only if it"
                 " comes before the end of the window." % (win, ", ".join(
                     f"{v:.0f} Pa at {t:.3f} s" for v, t in pk)))
    text = "\n".join(lines) + "\n"
    print(text)
    if args.md:
        with open(args.md, "w") as fh:
            fh.write(text)
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({"study": args.study, "labels": labels, "dirs": dirs, "r21": r21,
                       "r32": r32, "t_end": t_end, "results": results}, fh, indent=1)


if __name__ == "__main__":
    main()
