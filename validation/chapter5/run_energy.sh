#!/usr/bin/env bash
# The energy study of docs/validation/chapter5.md: the chapter-4 oedometer run with the exact
# ledger, its partition (table and figures), and the seed's estimation method (fragdem energy)
# applied to the same run.
#   validation/chapter5/run_energy.sh [--reduced] [--bin FRAGDEM] [--out DIR] [--threads N]
#                                     [--figures PREFIX]
# --reduced: the 6 mm cell of tests/verification/test_oedometer_reduced.cpp (about 40 grains,
# about 30 s in all); default: the seed's 15 mm cell (about 10 minutes on two cores, plus the
# three DEM compressions of the estimate, 4-8 minutes each).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
bin="$root/build/fragdem"
out=out/chapter5-energy
threads=2
reduced=0
figures=""
while [ $# -gt 0 ]; do
  case $1 in
    --reduced) reduced=1 ;;
    --bin) bin=$2; shift ;;
    --out) out=$2; shift ;;
    --threads) threads=$2; shift ;;
    --figures) figures=$2; shift ;;
    *) echo "run_energy.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
oed=(); est=()
if [ "$reduced" = 1 ]; then
  oed=(--set 'generate[0].radius=3e-3' --set 'generate[0].height=8e-3' --set lab.cell_diameter=6e-3
       --set lab.cell_height=8e-3 --set lab.sample_height=3.5e-3 --set lab.axial_strain=0.15
       --set 'lab.psd_strains=[0,0.05,0.1,0.15]' --set lab.deposit_ratio=0.1 --set lab.deposit_friction=0.2
       --set output.history_every=500)
  est=(--elastic-set 'generate[0].radius=3e-3' 'generate[0].height=8e-3' lab.cell_diameter=6e-3
       lab.cell_height=8e-3 lab.sample_height=3.2e-3 'generate[0].solid_fraction=0.22')
fi
mkdir -p "$out"
"$bin" run "$root/examples/chapter4/oedometer.toml" --continue --out "$out/oedometer" --threads "$threads" --quiet "${oed[@]}"
python3 "$here/energy_partition.py" "$out/oedometer" | tee "$out/partition.md"
"$here/plot_energy.sh" "$out/oedometer" $figures
"$bin" energy --run "$out/oedometer" --out "$out/estimate" --density "2180 kg/m^3" --r-t "0.1 mm" \
  --threads "$threads" --elastic-scenario "$root/examples/chapter5/estimation/elastic_zeolite.toml" "${est[@]}"
