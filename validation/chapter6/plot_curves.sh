#!/usr/bin/env bash
# Stress-strain curves of several chapter-6 runs in one figure: lab.stress (MPa) against
# lab.strain (%) from each run's history.csv, one line per run.
# Usage: validation/chapter6/plot_curves.sh PNG "TITLE" RUN_DIR=LABEL [RUN_DIR=LABEL ...]
#        (KEY="bottom right" moves the legend; default top right)
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 PNG TITLE RUN_DIR=LABEL ..." >&2; exit 2; }
source "$(dirname "$0")/plot_lib.sh"
png=$1 title=$2
shift 2
plots=()
for spec in "$@"; do
  dir=${spec%%=*} label=${spec#*=}
  header=$(head -1 "$dir/history.csv")
  # gnuplot columns are 1-based; the loading stage's rows carry the lab columns.
  col() { echo "$header" | tr ',' '\n' | grep -nx "$1" | cut -d: -f1; }
  x=$(col lab.strain) y=$(col lab.stress)
  [ -n "$x" ] && [ -n "$y" ] || { echo "plot_curves.sh: $dir/history.csv has no lab.strain/lab.stress" >&2; exit 1; }
  plots+=("\"$dir/history.csv\" every ::1 using (\$$x*100):(\$$y/1e6) with lines lw 2 title \"$label\"")
done
plot_png "$png" "$title" 'set datafile separator ","
set xlabel "strain [%]"
set ylabel "stress [MPa]"
set key '"${KEY:-top right}" "${plots[@]}"
