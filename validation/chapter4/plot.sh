#!/usr/bin/env bash
# Figures of an oedometer run with replacement breakage (seed figs. 4.11-4.15), from the files
# the run writes: history.csv, psd/psd_<k>.csv, shape.csv.
#   <dir>/stress_strain.png     axial stress (both platens) and radial stress vs axial strain
#   <dir>/compression.png       void ratio vs axial stress (log), the seed's yield plot
#   <dir>/breakage_vs_stress.png  grains and bonds broken vs the largest axial stress so far
#   <dir>/psd.png               PSD by mass at the listed strains
#   <dir>/shape.png             FR and AR histograms (particles of 0.2 mm and more, seed's XCT)
# Usage: validation/chapter4/plot.sh RUN_DIR [SIZE_LIMIT_M]
set -euo pipefail
dir=$1
limit=${2:-0.2e-3}
command -v gnuplot > /dev/null || { echo "plot.sh: gnuplot not found (scripts/setup installs gnuplot-nox)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# history columns by name, compression rows only (strain > 0 or the platen loaded)
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["oedometer.axial_strain"] > 0 {
    s = $c["oedometer.axial_stress_top"] / 1e6; if (s > smax) smax = s
    print $c["oedometer.axial_strain"] * 100, $c["oedometer.axial_stress_top"] / 1e6,
          $c["oedometer.axial_stress_bottom"] / 1e6, $c["oedometer.radial_stress"] / 1e6,
          $c["oedometer.void_ratio"], $c["grains_broken"], $c["bonds_broken"], smax }' "$dir/history.csv" > "$tmp/h.dat"
# bonds broken during the compression only: subtract the count at its start
b0=$(awk 'NR == 1 { print $7 }' "$tmp/h.dat")

# cumulative percent passing by mass for each PSD file: size [mm], percent
psd_plot=""
for f in "$dir"/psd/psd_*.csv; do
  [ -e "$f" ] || continue
  k=$(basename "$f" .csv)
  strain=$(head -1 "$f" | awk '{ printf "%.2f", $4 * 100 }')
  awk -F, 'NR > 2 { print $4, $3 }' "$f" | sort -g | awk '{ m[NR] = $2; d[NR] = $1; t += $2 }
    END { s = 0; for (i = 1; i <= NR; i++) { s += m[i]; print d[i] * 1e3, 100 * s / t } }' > "$tmp/$k.dat"
  psd_plot="$psd_plot \"$tmp/$k.dat\" using 1:2 with steps lw 2 title \"{/Symbol e}_a = $strain %\","
done

# FR and AR histograms over particles >= limit: percent per class
awk -F, -v lim="$limit" 'NR > 1 && $4 >= lim { n++; fr = $8; ar = $9
    b = int(fr * 10); if (b > 9) b = 9; h[b]++
    a = ar < 1.5 ? 0 : (ar < 2 ? 1 : (ar < 3 ? 2 : 3)); g[a]++ }
  END { for (b = 0; b < 10; b++) printf "%.2f %.2f\n", b / 10 + 0.05, 100 * h[b] / n > "'"$tmp"'/fr.dat"
        split("1-1.5 1.5-2 2-3 >3", lab, " ")
        for (a = 0; a < 4; a++) printf "%d \"%s\" %.2f\n", a, lab[a + 1], 100 * g[a] / n > "'"$tmp"'/ar.dat" }' \
  "$dir/shape.csv"

gnuplot <<GP
set terminal pngcairo size 900,600 font ",12"
set grid
set key top left
set output "$dir/stress_strain.png"
set xlabel "axial strain [%]"
set ylabel "stress [MPa]"
plot "$tmp/h.dat" using 1:2 with lines lw 2 title "axial, top platen", \
     "$tmp/h.dat" using 1:3 with lines lw 2 title "axial, bottom platen", \
     "$tmp/h.dat" using 1:4 with lines lw 2 title "radial, cell wall"
set output "$dir/compression.png"
set logscale x
set xlabel "axial stress, top platen [MPa]"
set ylabel "void ratio e"
set key top right
plot "$tmp/h.dat" using (\$2 > 0.01 ? \$2 : 1/0):5 with lines lw 2 title "fragdem"
set output "$dir/breakage_vs_stress.png"
set xlabel "largest axial stress so far, top platen [MPa]"
set ylabel "count"
set y2label "bonds broken"
set ytics nomirror
set y2tics
set key top left
plot "$tmp/h.dat" using (\$8 > 0.01 ? \$8 : 1/0):6 axes x1y1 with lines lw 2 title "grains broken", \
     "$tmp/h.dat" using (\$8 > 0.01 ? \$8 : 1/0):(\$7 - $b0) axes x1y2 with lines lw 2 title "bonds broken (right axis)"
unset y2tics; unset y2label; set ytics mirror
set output "$dir/psd.png"
set xlabel "particle size, volume-equivalent diameter [mm]"
set ylabel "percent passing by mass [%]"
set key top left
set yrange [0:100]
plot $psd_plot
unset logscale x
set autoscale y
set output "$dir/shape.png"
set multiplot layout 1,2
set style fill solid 0.6
set boxwidth 0.08
set xlabel "flatness ratio FR = D_{min}/D_{med}"
set ylabel "particles [%]"
set xrange [0:1]
set key off
plot "$tmp/fr.dat" using 1:2 with boxes
set boxwidth 0.6
set xrange [-0.5:3.5]
set xlabel "aspect ratio AR = D_{max}/D_{min}"
plot "$tmp/ar.dat" using 1:3:xtic(2) with boxes
unset multiplot
GP
echo "wrote $dir/{stress_strain,compression,breakage_vs_stress,psd,shape}.png"
