#!/usr/bin/env bash
# The sensitivity studies of seed sec. 6.5 on the full-size concrete UCT (docs/validation/
# chapter6.md, "Sensitivity at the seed's size"), or with TEST=brazilian on the full-size round
# disc (the seed's figs. 6.19, 6.21, 6.23 and 6.25; FLAT="20 deg" for the flattened disc):
# examples/chapter6/full/uniaxial_concrete.toml (brazilian_concrete.toml)
# on fragdem's mortar set (mortar and ITZ bonds tau/sigma_t = 7.5, G_f = 67 N/m; aggregate bonds
# tau/sigma_t = 7.5 and the mortar's u_f = 2 G_f / sigma_t = 34.805 um, written to 16 digits as
# the thirteenth session's runs had it, so that their G_f follows their sigma_t, sec. 6.4.2), as
# two `fragdem sweep`s:
#   alpha: the ITZ contact ratio 0.5, 0.6, ..., 1.0 (aggregate sigma_t 3.5 MPa);
#   sigma: the aggregate tensile strength 3.5, 5, 7.5, 10, 15 MPa (alpha 0.8);
# then `fragdem plot --fit linear` on each (UCS against the swept key, R^2 in OUT/*/fits.json).
# REPLICAS packings per value (default 1; the seed ran three): replica r has run.seed = 1 + r, and
# each new seed compacts its own box once (about 35 minutes on one thread, cached in
# OUT/genesis_cache).  One thread per run, two runs at a time: a run takes about 35 minutes, so
# one packing of both UCT sweeps is about 3.5 hours on 2 cores, three packings about 11 hours.
# A round disc peaks at about 1.25 % strain, three times the cylinder's: about two hours per run
# on one thread (one hour on two), so the BT sweeps take about 3 times as long.
# Usage: [TEST=brazilian] [FLAT=ANGLE] [REPLICAS=N] validation/chapter6/run_full_sensitivity.sh [OUT] [alpha|sigma ...]
#        (OUT default out/chapter6_full_sensitivity; both sweeps by default)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=$(mkdir -p "${1:-out/chapter6_full_sensitivity}" && cd "${1:-out/chapter6_full_sensitivity}" && pwd)
shift || true
[ $# -gt 0 ] || set -- alpha sigma
bin=$PWD/build/fragdem
[ -x "$bin" ] || { echo "run_full_sensitivity.sh: $bin not found; run scripts/setup first" >&2; exit 1; }
examples=$PWD/examples/chapter6
source validation/chapter6/example_lib.sh
alpha_key='generate[0].aggregates.itz_contact_ratio'
sigma_key='bond_type.granite.tensile_strength'
# fragdem's set as single-valued lists, so part of every run's overrides (TOML's inline table is one line).
set_keys='"bond_type.mortar.strength_ratio" = [7.5], "bond_type.mortar.fracture_energy" = ["67 N/m"], '
set_keys+='"bond_type.itz.strength_ratio" = [7.5], "bond_type.itz.fracture_energy" = ["67 N/m"], '
set_keys+='"bond_type.granite.strength_ratio" = [7.5], "bond_type.granite.ultimate_opening" = ["34.80519480519481 um"], '
set_keys+='"run.dt_safety" = [0.4]'
case ${TEST:-uniaxial} in
  uniaxial) example=$examples/full/uniaxial_concrete.toml; prefix= ;;
  # The seed's disc is round; the example's 20 deg flats are ASTM C496's bearing strips.
  brazilian) example=$examples/full/brazilian_concrete.toml; prefix=bt_
             set_keys+=", \"generate[0].flat_angle\" = [\"${FLAT:-0 deg}\"]" ;;
  *) echo "run_full_sensitivity.sh: TEST is uniaxial or brazilian, not '$TEST'" >&2; exit 2 ;;
esac
sweep_file() {  # NAME SWEPT_KEYS: the full-size example with absolute folders and a [sweep] table
  absolute_example "$example" "$out/$1.toml" "$out/genesis_cache"
  printf '\n[sweep]\nparameters = { %s, %s }\nreplicas = %d\njobs = 2\nthreads_per_run = 1\n' \
    "$set_keys" "$2" "${REPLICAS:-1}" >> "$out/$1.toml"
}
for s in "$@"; do
  case $s in
    alpha) sweep_file ${prefix}alpha "\"$alpha_key\" = [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]"; key=$alpha_key ;;
    sigma) sweep_file ${prefix}sigma "\"$sigma_key\" = [\"3.5 MPa\", \"5 MPa\", \"7.5 MPa\", \"10 MPa\", \"15 MPa\"]"; key=$sigma_key ;;
    *) echo "run_full_sensitivity.sh: unknown sweep '$s' (alpha, sigma)" >&2; exit 2 ;;
  esac
  "$bin" sweep "$out/$prefix$s.toml" --out "$out/$prefix$s" || [ $? -eq 1 ]   # 1: a failed run, a row of summary.csv
  "$bin" plot "$out/$prefix$s" --x "$key" --y strength --fit linear
done
