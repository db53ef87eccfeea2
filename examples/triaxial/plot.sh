#!/usr/bin/env bash
# Figures of triaxial runs ([lab] test = "triaxial"), several runs overlaid, from history.csv:
#   <out>/q_axial_strain.png    deviator stress q [kPa] vs axial strain [%]
#   <out>/ev_axial_strain.png   volumetric strain [%] (compression > 0) vs axial strain [%]
#   <out>/stress_path.png       q vs p' [kPa]
# Only the shearing is drawn (the rows after the consolidation, axial strain > 0).
# Usage: examples/triaxial/plot.sh OUT RUN_DIR [RUN_DIR ...]   (each run labelled by its folder)
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 OUT RUN_DIR [RUN_DIR ...]" >&2; exit 2; }
out=$1
shift
command -v gnuplot > /dev/null || { echo "plot.sh: gnuplot not found (scripts/setup installs gnuplot-nox)" >&2; exit 1; }
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

q_plot="" ev_plot="" path_plot=""
for dir in "$@"; do
  name=$(basename "$dir")
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $c["lab.axial_strain"] > 0 {
      print $c["lab.axial_strain"] * 100, $c["lab.deviator_stress"] / 1e3,
            $c["lab.volumetric_strain"] * 100, $c["lab.mean_stress"] / 1e3 }' \
    "$dir/history.csv" > "$tmp/$name.dat"
  sep=${q_plot:+, }
  q_plot+="$sep'$tmp/$name.dat' using 1:2 with lines lw 2 title '$name'"
  ev_plot+="$sep'$tmp/$name.dat' using 1:3 with lines lw 2 title '$name'"
  path_plot+="$sep'$tmp/$name.dat' using 4:2 with lines lw 2 title '$name'"
done

gnuplot <<GP
set terminal pngcairo size 800,560 font ",12"
set grid
set key top left
set output "$out/q_axial_strain.png"
set xlabel "axial strain [%]"
set ylabel "deviator stress q [kPa]"
plot $q_plot
set output "$out/ev_axial_strain.png"
set ylabel "volumetric strain [%] (compression > 0)"
set key bottom left
plot $ev_plot
set output "$out/stress_path.png"
set xlabel "mean effective stress p' [kPa]"
set ylabel "deviator stress q [kPa]"
set key top left
plot $path_plot
GP
echo "plot.sh: figures in $out"
