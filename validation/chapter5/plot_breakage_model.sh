#!/usr/bin/env bash
# Figures of breakage mechanics material-point runs (`fragdem breakage-model`), one curve per
# run directory, after seed figs. 5.1-5.4 (sec. 5.2.2):
#   <prefix>_pressure_strain.png     mean stress p vs volumetric strain        (seed fig. 5.1)
#   <prefix>_breakage_strain.png     breakage index B vs volumetric strain     (seed fig. 5.2)
#   <prefix>_dissipation_ratio.png   d Phi_P / d Phi_B of each increment       (seed fig. 5.3)
#   <prefix>_dissipation.png         cumulative Phi_B (solid), Phi_P (dashed)  (seed fig. 5.4)
# Curves are labelled from each breakage_model.json (coupling, omega).  omega = 0 has ratio 0
# and omega = 90 deg an infinite one (no breakage): both lie off the ratio plot's scale.
# Usage: validation/chapter5/plot_breakage_model.sh [-d FIG_DIR] [-p PREFIX] OUT...
#   FIG_DIR default docs/validation/figures, PREFIX default ch5_breakage_model
set -euo pipefail
figdir=docs/validation/figures
prefix=ch5_breakage_model
while getopts "d:p:" opt; do
  case $opt in
    d) figdir=$OPTARG ;;
    p) prefix=$OPTARG ;;
    *) echo "usage: $0 [-d FIG_DIR] [-p PREFIX] OUT..." >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 1 ] || { echo "usage: $0 [-d FIG_DIR] [-p PREFIX] OUT..." >&2; exit 2; }
command -v gnuplot > /dev/null || { echo "plot_breakage_model.sh: gnuplot not found (scripts/setup installs gnuplot-nox)" >&2; exit 1; }
mkdir -p "$figdir"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# One data file per run: eps_v [%], p [MPa], B, ratio (blank when inf), Phi_B, Phi_P [kJ/m^3].
p_plot="" b_plot="" r_plot="" d_plot="" k=0 path=""
for dir in "$@"; do
  [ -f "$dir/breakage_model.csv" ] || { echo "plot_breakage_model.sh: no $dir/breakage_model.csv" >&2; exit 2; }
  k=$((k + 1))
  json="$dir/breakage_model.json"
  coupling=$(sed -n 's/.*"coupling": "\([a-z]*\)".*/\1/p' "$json")
  path=$(sed -n 's/.*"path": "\([a-z]*\)".*/\1/p' "$json")
  if [ "$coupling" = proportional ]; then
    label="{/Symbol w} = ({/Symbol p}/2) B"
  else
    label="{/Symbol w} = $(sed -n 's/.*"omega_deg": \([0-9.e+-]*\).*/\1/p' "$json" | awk '{ printf "%g", $1 }')°"
  fi
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    { r = $c["dissipation_ratio"]; if (r == "inf" || r == "nan") r = "?"
      print $c["volumetric_strain"] * 100, $c["p"] / 1e6, $c["B"], r,
            $c["breakage_dissipation"] / 1e3, $c["plastic_dissipation"] / 1e3 }' \
    "$dir/breakage_model.csv" > "$tmp/$k.dat"
  p_plot="$p_plot \"$tmp/$k.dat\" using 1:2 with lines lw 2 lc $k title \"$label\","
  b_plot="$b_plot \"$tmp/$k.dat\" using 1:3 with lines lw 2 lc $k title \"$label\","
  r_plot="$r_plot \"$tmp/$k.dat\" using 1:4 with lines lw 2 lc $k title \"$label\","
  d_plot="$d_plot \"$tmp/$k.dat\" using 1:5 with lines lw 2 lc $k title \"{/Symbol F}_B, $label\", \"$tmp/$k.dat\" using 1:6 with lines lw 2 dt 2 lc $k notitle,"
done

gnuplot <<GP
set terminal pngcairo size 900,600 font ",12" enhanced
set grid
set datafile missing "?"
set key top left
set xlabel "volumetric strain {/Symbol e}_v [%]"
set title "breakage mechanics, $path compression"
set output "$figdir/${prefix}_pressure_strain.png"
set ylabel "mean stress p [MPa]"
plot $p_plot
set output "$figdir/${prefix}_breakage_strain.png"
set ylabel "breakage index B [-]"
set yrange [0:1]
plot $b_plot
set output "$figdir/${prefix}_dissipation_ratio.png"
set ylabel "{/Symbol dF}_P / {/Symbol dF}_B [-]"
set yrange [0:10]
plot $r_plot
set output "$figdir/${prefix}_dissipation.png"
set autoscale y
set ylabel "cumulative dissipation [kJ/m^3] ({/Symbol F}_B solid, {/Symbol F}_P dashed)"
plot $d_plot
GP
echo "plot_breakage_model.sh: $figdir/${prefix}_{pressure_strain,breakage_strain,dissipation_ratio,dissipation}.png"
