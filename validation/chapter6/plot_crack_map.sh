#!/usr/bin/env bash
# Crack map of a chapter-6 run: the broken bonds of bond_breaks.csv projected on the x-z plane
# (the load axis is z), those broken up to the peak load in one colour and after it in another
# (the peak time is run.json results.cracks_100_time).  After seed figs. 6.12 and 6.14.
# Usage: validation/chapter6/plot_crack_map.sh RUN_DIR PNG
set -euo pipefail
[ $# -eq 2 ] || { echo "usage: $0 RUN_DIR PNG" >&2; exit 2; }
command -v gnuplot > /dev/null || { echo "plot_crack_map.sh: gnuplot not found (scripts/setup installs gnuplot-nox)" >&2; exit 1; }
dir=$1 png=$2
peak=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['results']['cracks_100_time'])" "$dir/run.json")
gnuplot <<GP
set terminal pngcairo size 600,900
set output "$png"
set datafile separator ","
set size ratio -1
set key below
set xlabel "x [mm]"
set ylabel "z [mm]"
set title "broken bonds: up to the peak (red), after it (grey)"
plot "$dir/bond_breaks.csv" every ::1 using (\$1 <= $peak ? 1/0 : \$3*1e3):(\$5*1e3) with points pt 7 ps 0.5 lc rgb "#999999" title "after the peak", \
     "$dir/bond_breaks.csv" every ::1 using (\$1 <= $peak ? \$3*1e3 : 1/0):(\$5*1e3) with points pt 7 ps 0.6 lc rgb "#cc0000" title "up to the peak"
GP
echo "wrote $png"
