#!/usr/bin/env bash
# Strength against one scenario value over a set of run folders (a sweep's run_k or runs made
# one by one), with the least-squares line y = a + b x and its R^2 = 1 - SS_res / SS_tot, as
# `fragdem plot --fit linear` fits a sweep (run/plot_fit.hpp).  The x value is read from each
# run's run.json "scenario" (SI), so the runs need not share a sweep's summary.csv.  An argument
# that is a file, not a folder, is a table of results recorded from runs whose folders are not
# kept: one point per line, "x strength_MPa label", '#' starts a comment.
# X is one of: alpha (the ITZ contact ratio of generate[0].aggregates), sigma_agg (the aggregate
# bond type's tensile strength, in MPa: the bond type named by generate[0].aggregates.bond).
# Prints one line per run (x, strength in MPa, run folder) and the fit; writes PNG.
# Usage: validation/chapter6/plot_strength_fit.sh PNG "TITLE" X RUN_DIR|TABLE ...
set -euo pipefail
[ $# -ge 4 ] || { echo "usage: $0 PNG TITLE alpha|sigma_agg RUN_DIR|TABLE ..." >&2; exit 2; }
source "$(dirname "$0")/plot_lib.sh"
png=$1 title=$2 x=$3
shift 3
data=$(mktemp)
trap 'rm -f "$data"' EXIT
fit=$(python3 - "$x" "$@" 3>&1 > "$data" <<'PY'
import json, os, sys
x_name, dirs = sys.argv[1], sys.argv[2:]
points = []
for d in dirs:
    if os.path.isfile(d):
        for k, line in enumerate(open(d), 1):
            f = line.split("#", 1)[0].split()
            if not f:
                continue
            if len(f) < 2:
                sys.exit(f"plot_strength_fit.sh: {d}:{k}: expected 'x strength_MPa [label]'")
            points.append((float(f[0]), float(f[1]), f"{d}:{k} {' '.join(f[2:])}".strip()))
        continue
    run = json.load(open(os.path.join(d, "run.json")))
    if run.get("status") != "completed" or "strength" not in run.get("results", {}):
        sys.exit(f"plot_strength_fit.sh: {d}: not a completed lab run with a strength")
    s = run["scenario"]
    agg = s["generators"][0]["aggregates"]
    if x_name == "alpha":
        xv = agg["itz_contact_ratio"]
    elif x_name == "sigma_agg":
        xv = next(b for b in s["bond_types"] if b["name"] == agg["bond"])["tensile_strength"] / 1e6
    else:
        sys.exit(f"plot_strength_fit.sh: unknown X '{x_name}' (alpha, sigma_agg)")
    points.append((xv, run["results"]["strength"] / 1e6, d))
points.sort()
for xv, yv, d in points:
    print(f"{xv:.6g} {yv:.6g} {d}")
n = len(points)
mx = sum(p[0] for p in points) / n
my = sum(p[1] for p in points) / n
sxx = sum((p[0] - mx) ** 2 for p in points)
if n < 2 or sxx == 0:
    sys.exit("plot_strength_fit.sh: a line needs at least two distinct x values")
b = sum((p[0] - mx) * (p[1] - my) for p in points) / sxx
a = my - b * mx
ss_res = sum((p[1] - a - b * p[0]) ** 2 for p in points)
ss_tot = sum((p[1] - my) ** 2 for p in points)
r2 = 1 - ss_res / ss_tot if ss_tot > 0 else 1.0
with os.fdopen(3, "w") as f:
    f.write(f"{a:.6g} {b:.6g} {r2:.4f} {n}\n")
PY
)
read -r a b r2 n <<< "$fit"
cat "$data"
echo "fit x=$x y=strength_MPa model=linear a=$a b=$b r2=$r2 n=$n"
case $x in alpha) xlabel="ITZ contact ratio alpha" ;; *) xlabel="aggregate tensile strength [MPa]" ;; esac
plot_png "$png" "$title" "set xlabel \"$xlabel\"
set ylabel \"UCS [MPa]\"
set key top left
set yrange [0:*]
set offsets graph 0.05, graph 0.05, graph 0.1, 0" \
  "\"$data\" using 1:2 with points pt 7 ps 1.5 title \"runs\"" \
  "$a + $b * x with lines lw 2 title sprintf(\"%.3g + %.3g x, R^2 = %.3f\", $a, $b, $r2)"
