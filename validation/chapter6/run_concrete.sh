#!/usr/bin/env bash
# The concrete runs of docs/validation/chapter6.md (seed sec. 6.4.2 and 6.5, reduced
# specimens): the calibration examples, and the sensitivity studies of sec. 6.5 as sweeps,
# the ITZ contact ratio alpha from 0.5 to 1.0 and the aggregate tensile strength from 3.5 to
# 15 MPa (u_f kept, so G_f follows sigma_t), three seeds each (three packings), with linear
# fits and R^2 from `fragdem plot --fit linear`.  The packings are compacted once per seed
# and reused (genesis_cache).  About 40 minutes on 2 cores.
# Usage: validation/chapter6/run_concrete.sh [OUT]   (OUT default out/chapter6-concrete)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=$(mkdir -p "${1:-out/chapter6-concrete}" && cd "${1:-out/chapter6-concrete}" && pwd)
bin=$PWD/build/fragdem
[ -x "$bin" ] || { echo "run_concrete.sh: $bin not found; run scripts/setup first" >&2; exit 1; }
examples=$PWD/examples/chapter6
source validation/chapter6/example_lib.sh

# A sweep file: the example with absolute template and cache folders, and a [sweep] table.
sweep_file() {  # example name parameters
  absolute_example "$examples/$1" "$out/$2.toml" "$out/genesis_cache"
  printf '\n[sweep]\nparameters = { %s }\nreplicas = 3\njobs = 2\n' "$3" >> "$out/$2.toml"
}
alpha='"generate[0].aggregates.itz_contact_ratio" = [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]'
sigma='"bond_type.granite.tensile_strength" = ["3.5 MPa", "5 MPa", "7.5 MPa", "10 MPa", "15 MPa"]'
for test in uniaxial brazilian; do
  sweep_file ${test}_concrete.toml ${test}_alpha "$alpha"
  sweep_file ${test}_concrete.toml ${test}_sigma "$sigma"
done
for s in uniaxial_alpha uniaxial_sigma brazilian_alpha brazilian_sigma; do
  "$bin" sweep "$out/$s.toml" --out "$out/$s" || true   # a failed run is a row of summary.csv
done
# The BT that splits the concrete disc: R_min = 0.5 mm (about 10 minutes with its compaction).
"$bin" run "$examples/brazilian_concrete.toml" --continue --out "$out/brazilian_r050" --threads 2 -q \
  --set "generate[0].min_radius=0.5 mm" || true
for test in uniaxial brazilian; do
  "$bin" plot "$out/${test}_alpha" --x "generate[0].aggregates.itz_contact_ratio" --y strength --fit linear
  "$bin" plot "$out/${test}_sigma" --x "bond_type.granite.tensile_strength" --y strength --fit linear
done
