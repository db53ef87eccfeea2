#!/usr/bin/env bash
# Figures of the exact energy partition of an oedometer run (issue 5; seed fig. 5.10 shows the
# estimated one), fractions of the work input since the start of the compression:
#   <dir>/energy_terms.png     every ledger term: elastic, friction, damping, kinetic, bond
#                              breakage, replacement, the model terms and the residual
#   <dir>/energy_groups.png    the seed's groups: elastic, breakage (exact, and Gamma dS),
#                              redistribution (friction + damping + kinetic)
# Usage: validation/chapter5/plot_energy.sh RUN_DIR [FIG_PREFIX]   (FIG_PREFIX: also copy the
# PNGs to FIG_PREFIX_terms.png / FIG_PREFIX_groups.png, e.g. docs/validation/figures/ch5_oedometer)
set -euo pipefail
dir=$1
prefix=${2:-}
here=$(cd "$(dirname "$0")" && pwd)
command -v gnuplot > /dev/null || { echo "plot_energy.sh: gnuplot not found (scripts/setup installs gnuplot-nox)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 "$here/energy_partition.py" "$dir" --dat "$tmp/e.dat" > /dev/null
# The first rows carry almost no work: fractions there are noise.  Start at 0.5 % strain.
gnuplot <<GP
set terminal pngcairo size 1000,700 font ",12"
set grid
set key below maxrows 3 font ",10"
set xlabel "axial strain [%]"
set ylabel "fraction of the work input [%]"
set xrange [0.5:*]
set output "$dir/energy_terms.png"
plot "$tmp/e.dat" using 1:(100*\$3) with lines lw 2 title "elastic (contacts, bonds)", \
     "" using 1:(100*\$4) with lines lw 2 title "friction", \
     "" using 1:(100*\$5) with lines lw 2 title "damping (viscous + local)", \
     "" using 1:(100*\$6) with lines lw 2 title "kinetic", \
     "" using 1:(100*\$7) with lines lw 2 title "bond breakage", \
     "" using 1:(100*\$8) with lines lw 2 title "replacement", \
     "" using 1:(100*\$9) with lines lw 1 dt 2 title "k_t stiffening + density scaling (inputs)", \
     "" using 1:(100*\$11) with lines lw 1 dt 3 title "residual"
set output "$dir/energy_groups.png"
plot "$tmp/e.dat" using 1:(100*\$3) with lines lw 2 title "elastic", \
     "" using 1:(100*\$12) with lines lw 2 title "breakage (bonds + replacement)", \
     "" using 1:(100*\$10) with lines lw 2 title "{/Symbol G} dS (0.5 N/m x crack surface)", \
     "" using 1:(100*\$13) with lines lw 2 title "redistribution (friction + damping + kinetic)"
GP
if [ -n "$prefix" ]; then
  cp "$dir/energy_terms.png" "${prefix}_terms.png"
  cp "$dir/energy_groups.png" "${prefix}_groups.png"
fi
echo "wrote $dir/energy_terms.png $dir/energy_groups.png"
