#!/usr/bin/python3
"""How much of a VOF run's water is a water/air mixture: reads the ParaView snapshots a run
writes (DIR/vtk/fields_*.vtr, `time.vtk_every`) and writes a CSV table, one row per
snapshot and box, of the cells whose alpha lies in (LOW, 1 - LOW) ("mixed"), the water
volume (m^3) and the water volume in mixed cells. With --rows, one row per horizontal
cell row in each box instead, with the row's mean alpha: a settled compartment shows water
rows of alpha near 1 under air rows near 0, an emulsion rows of a middling alpha from the
floor up (docs/validation/flooding-vof.md, "Bubble drift").

Boxes are given in the snapshot's own coordinates (metres; ParaView shows them) as
--box NAME=xmin,xmax,ymin,ymax,zmin,zmax, or read from a compartments file's box-shaped
compartments (hulls/*/compartments.toml, `min_m` and `max_m`) with --compartments; that
is right where the run's grid is in hull axes, as the box barge's is. A cell belongs to a
box when its centre lies inside. Without boxes the whole grid is one box, "all".

usage: tools/mixture_report.py RUN_DIR_OR_VTR [...] [--box NAME=...] [--compartments TOML]
       [--low 0.02] [--rows] [--out table.csv]
"""
import argparse
import base64
import csv
import re
import struct
import sys
import tomllib
from pathlib import Path

import numpy as np

_DTYPES = {"Float64": "<f8", "Float32": "<f4", "Int32": "<i4", "Int64": "<i8", "UInt8": "u1"}


def read_vtr(path):
    """The cell arrays and node coordinates of one uncompressed binary .vtr (tools/vtk_snapshot)."""
    text = Path(path).read_text()
    if 'compressor="' in text[:1000]:
        sys.exit(f"{path}: compressed VTK is not read here")
    arrays = {}
    pattern = (r'<DataArray type="(\w+)" Name="(\w+)" NumberOfComponents="(\d+)"[^>]*'
               r'format="binary">\s*([^<]*)</DataArray>')
    for m in re.finditer(pattern, text):
        kind, name, components, data = m.group(1), m.group(2), int(m.group(3)), m.group(4)
        if kind not in _DTYPES:
            continue
        raw = base64.b64decode(data.strip())
        size = struct.unpack("<Q", raw[:8])[0]  # header_type UInt64
        values = np.frombuffer(raw[8:8 + size], dtype=_DTYPES[kind])
        arrays[name] = values.reshape(-1, components) if components > 1 else values
    for needed in ("alpha", "x", "y", "z"):
        if needed not in arrays:
            sys.exit(f"{path}: no '{needed}' array (not a seaflood snapshot?)")
    time = float(arrays["TimeValue"][0]) if "TimeValue" in arrays else float("nan")
    return arrays, time


def boxes_from(args):
    boxes = []
    for spec in args.box:
        name, _, numbers = spec.partition("=")
        try:
            v = [float(s) for s in numbers.split(",")]
        except ValueError:
            v = []
        if not name or len(v) != 6:
            sys.exit(f"--box {spec}: give NAME=xmin,xmax,ymin,ymax,zmin,zmax (m)")
        boxes.append((name, v))
    if args.compartments:
        with open(args.compartments, "rb") as f:
            data = tomllib.load(f)
        for c in data.get("compartment", []):
            if c.get("shape") == "box":
                lo, hi = c["min_m"], c["max_m"]
                boxes.append((c["name"], [lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]]))
    return boxes or [("all", [-np.inf, np.inf] * 3)]


def snapshots(paths):
    files = []
    for p in map(Path, paths):
        found = sorted((p / "vtk").glob("fields_*.vtr")) if p.is_dir() else [p]
        if not found:
            sys.exit(f"{p}: no vtk/fields_*.vtr (was the run written with time.vtk_every > 0?)")
        files += found
    return files


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split("\n\n", 1)[1])
    parser.add_argument("inputs", nargs="+", help="run directories or .vtr files")
    parser.add_argument("--box", action="append", default=[], metavar="NAME=x0,x1,y0,y1,z0,z1")
    parser.add_argument("--compartments", help="a compartments.toml whose box compartments to use")
    parser.add_argument("--low", type=float, default=0.02,
                        help="a cell is mixed for LOW < alpha < 1 - LOW (default 0.02)")
    parser.add_argument("--rows", action="store_true", help="one line per horizontal cell row")
    parser.add_argument("--out", help="CSV file (default: standard output)")
    args = parser.parse_args()
    if not 0.0 < args.low < 0.5:
        sys.exit("--low must lie in (0, 0.5)")
    boxes = boxes_from(args)
    out = open(args.out, "w", newline="") if args.out else sys.stdout
    w = csv.writer(out, lineterminator="\n")
    if args.rows:
        w.writerow(["file", "t_s", "box", "z_m", "cells", "mixed_cells", "mean_alpha"])
    else:
        w.writerow(["file", "t_s", "box", "cells", "mixed_cells", "water_m3", "water_in_mixed_m3"])
    for path in snapshots(args.inputs):
        a, time = read_vtr(path)
        x, y, z = (np.asarray(a[k]) for k in ("x", "y", "z"))
        nx, ny, nz = len(x) - 1, len(y) - 1, len(z) - 1
        alpha = np.asarray(a["alpha"]).reshape(nz, ny, nx)  # VTK order: x fastest
        centres = [0.5 * (c[1:] + c[:-1]) for c in (x, y, z)]
        volume = np.einsum("k,j,i->kji", np.diff(z), np.diff(y), np.diff(x))
        mixed = (alpha > args.low) & (alpha < 1.0 - args.low)
        for name, b in boxes:
            inside = [(c > b[2 * d]) & (c < b[2 * d + 1]) for d, c in enumerate(centres)]
            sel = np.ix_(inside[2], inside[1], inside[0])
            al, mx, vol = alpha[sel], mixed[sel], volume[sel]
            if args.rows:
                for k, zc in enumerate(centres[2][inside[2]]):
                    w.writerow([path.name, f"{time:g}", name, f"{zc:.4f}", al[k].size,
                                int(mx[k].sum()), f"{al[k].mean():.4f}"])
            else:
                w.writerow([path.name, f"{time:g}", name, al.size, int(mx.sum()),
                            f"{(al * vol).sum():.6g}", f"{(al * vol)[mx].sum():.6g}"])


if __name__ == "__main__":
    main()
