#!/usr/bin/env bash
# Cost of the coupled CFD floodwater (issue 6) on the free-floating box barge, case 06
# (scenarios/flooding-box-barge-free.toml; thesis Sec. 8.4), against its peer measured in
# the same run: the same case, the same grid and the same NS solver with the barge held
# fixed (--set 'motion.free=[]'), so the ratio is what the coupling costs (the ship's ODE
# each coupling step, the frame's accelerations, the loads on the compartments' faces,
# the smaller steps a moving frame may take). interFoam is not the peer here: it has no
# coupling to a ship's motion, and the Zhou dam break (bench/zhou-vs-interfoam.sh) already
# compares the two VOF solvers.
#
#   bench/coupled-cfd-barge.sh [END]      END = simulated time in s (default 5)
#
# Prints, per run: wall time, NS steps, cells, microseconds per cell per NS step, peak
# memory (the process's maximum resident set) and its bytes per cell; then the ratios.
# Env: SEAFLOOD (default build/tools/seaflood, as tools/build makes it), KEEP=1 keeps the
#      temp dir, OPENING_CELL (m, default 0.02) and CELL (m, default 0.05): the grid of the
#      recorded 400 s run (35,670 cells; docs/validation/cfd-coupling.md).
# Needs: apt-get install -y time  (GNU time, for the peak memory).
# The runs are serial, one after the other, so they do not compete for cores.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
END=${1:-5}
SEAFLOOD=${SEAFLOOD:-$root/build/tools/seaflood}
OPENING_CELL=${OPENING_CELL:-0.02}
CELL=${CELL:-0.05}
[ -x "$SEAFLOOD" ] || { echo "missing $SEAFLOOD (tools/build)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "missing /usr/bin/time (apt-get install -y time)" >&2; exit 1; }

work=$(mktemp -d -t coupled-cfd-bench.XXXXXX)
if [ "${KEEP:-0}" != 1 ]; then trap 'rm -rf "$work"' EXIT; fi

# run NAME [extra --set ...]: runs the case to END, leaves $work/NAME/{run.log,time.log}.
run() {
    local name=$1
    shift
    echo "$name: running to t = $END s ..." >&2
    /usr/bin/time -v -o "$work/$name.time" "$SEAFLOOD" run "$root/scenarios/flooding-box-barge-free.toml" \
        --out "$work/$name" --set time.end="$END" --set time.vtk_every=0 \
        --set time.checkpoint_every=0 --set floodwater.cfd.opening_cell_m="$OPENING_CELL" \
        --set floodwater.cfd.cell_m="$CELL" "$@" > "$work/$name.log" 2>&1 \
        || { echo "$name failed; its log:" >&2; tail -n 20 "$work/$name.log" >&2; exit 1; }
}
run coupled
run fixed --set 'motion.free=[]'

# report NAME: one line of figures; sets wall_NAME, cost_NAME.
report() {
    local name=$1
    local cells steps wall rss
    cells=$(sed -n 's/.*cfd domain: .* = \([0-9]*\) cells.*/\1/p' "$work/$name.log" | head -1)
    steps=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "cfd.steps") c = i }
                     END { print $c }' "$work/$name/flooding.csv")
    wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$work/$name.time" |
        awk -F: '{ s = 0; for (i = 1; i <= NF; ++i) s = s * 60 + $i; print s }')
    rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work/$name.time")
    local cost per_cell
    cost=$(echo "$wall * 1000000 / ($cells * $steps)" | bc -l)
    per_cell=$(echo "$rss * 1024 / $cells" | bc -l)
    printf '%-8s %8.1f s wall  %7d NS steps  %6d cells  %6.2f us/cell-step  %7.1f MB peak  %6.0f B/cell  %6.1f s per simulated s\n' \
        "$name" "$wall" "$steps" "$cells" "$cost" "$(echo "$rss / 1024" | bc -l)" "$per_cell" \
        "$(echo "$wall / $END" | bc -l)"
    eval "wall_$name=$wall; cost_$name=$cost; steps_$name=$steps"
}
echo "box barge case 06, $END s, cells ${OPENING_CELL} m at the openings, ${CELL} m elsewhere (set-up included in the wall time):"
report coupled
report fixed
printf 'coupled / fixed: %.2f x the wall time, %.2f x the cost per cell-step, %.2f x the NS steps\n' \
    "$(echo "$wall_coupled / $wall_fixed" | bc -l)" "$(echo "$cost_coupled / $cost_fixed" | bc -l)" \
    "$(echo "$steps_coupled / $steps_fixed" | bc -l)"
