#!/usr/bin/env bash
# Strength against one scenario value over a set of run folders (a sweep's run_k or runs made
# one by one) or recorded result tables, with the least-squares line y = a + b x and its R^2,
# drawn and fitted by `fragdem plot --fit linear` (run/plot_fit.hpp): this script only gathers
# the points into a summary.csv of the form `fragdem sweep` writes.  The x value is read from each
# run's run.json "scenario" (SI), so the runs need not share a sweep.  An argument that is a
# file, not a folder, is a table of results recorded from runs whose folders are not kept: one
# point per line, "x strength_MPa label", '#' starts a comment.
# X is one of: alpha (the ITZ contact ratio of generate[0].aggregates), sigma_agg (the aggregate
# bond type's tensile strength, in MPa: the bond type named by generate[0].aggregates.bond).
# Prints one line per point (x, strength in MPa, source) and fragdem's fit line; writes PNG.
# Usage: validation/chapter6/plot_strength_fit.sh PNG "TITLE" X RUN_DIR|TABLE ...
set -euo pipefail
[ $# -ge 4 ] || { echo "usage: $0 PNG TITLE alpha|sigma_agg RUN_DIR|TABLE ..." >&2; exit 2; }
bin=$(cd "$(dirname "$0")/../.." && pwd)/build/fragdem
[ -x "$bin" ] || { echo "plot_strength_fit.sh: $bin not found; run scripts/setup first" >&2; exit 1; }
png=$1 title=$2 x=$3
shift 3
case $x in
  alpha) column=itz_contact_ratio_alpha ;;
  sigma_agg) column=aggregate_tensile_strength ;;
  *) echo "plot_strength_fit.sh: unknown X '$x' (alpha, sigma_agg)" >&2; exit 2 ;;
esac
sweep=$(mktemp -d)
trap 'rm -rf "$sweep"' EXIT
python3 - "$x" "$column" "$sweep/summary.csv" "$@" <<'PY'
import csv, json, os, sys
x_name, column, summary, sources = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
points = []  # (x, strength in MPa, source)
for d in sources:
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
    else:
        xv = next(b for b in s["bond_types"] if b["name"] == agg["bond"])["tensile_strength"] / 1e6
    points.append((xv, run["results"]["strength"] / 1e6, d))
points.sort()
with open(summary, "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["run", column, "seed", "status", "exit_code", "wall_seconds", "strength", "error"])
    for k, (xv, yv, d) in enumerate(points):
        print(f"{xv:.6g} {yv:.6g} {d}")
        w.writerow([k, f"{xv!r} MPa" if x_name == "sigma_agg" else repr(xv), 1, "completed", 0, 0,
                    repr(yv * 1e6), ""])
PY
"$bin" plot "$sweep" --x "$column" --y strength --y-unit MPa --y-from-zero --fit linear \
  --title "$title" -o "$png" | { grep -v '^wrote ' || true; }   # no fit line: one x value
echo "wrote $png"
