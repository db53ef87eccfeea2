#!/usr/bin/env bash
# Toward fragdem's own mortar set at the seed's size (docs/validation/chapter6.md, "Toward
# fragdem's own mortar set"): the full-size UCT (100 x 200 mm) and round Brazilian disc
# (150 x 100 mm, no flats) of seed table 6.2, R_min = 1 mm, in two variants:
#   energy_s074: the "energy" shear branch with sigma_t x s and G_f x s^2, s = 61.42/83.0
#                (83.0 MPa: the full-size UCS of the "energy" branch at table 6.2's values);
#   tau10:       table 6.2 with tau/sigma_t = 10 (the default "shape" shear branch);
#   tau10_gf56:  tau10 with G_f = 56 N/m (not run by default; eleventh session: UCS 71.5 MPa,
#                BTS 4.27 MPa: G_f moves the disc, hardly the cylinder);
#   tau8_gf56:   tau/sigma_t = 8 with G_f = 56 N/m (not run by default; eleventh session: UCS
#                61.48 MPa, the disc not run);
#   tau75_gf67:  tau/sigma_t = 7.5 with G_f = 67 N/m (not run by default: the candidate solved
#                from UCS ~ tau^0.65 G_f^0.20 and BTS ~ tau^0.18 G_f^0.81, predicted 61.0 / 4.69 MPa;
#                twelfth session: 60.02 / 4.37 MPa);
#   tau76_gf73:  tau/sigma_t = 7.6 with G_f = 73 N/m (not run by default: the next step from the
#                exponents measured at tau75_gf67, predicted 61.4 / 4.71 MPa; nineteenth session,
#                on two threads each: 61.46 / 4.56 MPa);
#   concrete_tau75_gf67: the full-size concrete UCT and round disc (examples/chapter6/full/*_concrete)
#                with that set: the mortar and ITZ bonds tau/sigma_t = 7.5 and G_f = 67 N/m, the
#                aggregate bonds tau/sigma_t = 7.5 and the mortar's u_f = 2 G_f / sigma_t, so that
#                their G_f follows their sigma_t (sec. 6.4.2); alpha = ALPHA (default 0.8; a set ALPHA
#                adds _alphaALPHA to the output folders).  Not run by default.  The concrete is cut from the mortar's cached box.
# One thread per run, the UCT and the disc of a variant side by side, dt_safety = 0.4 (converged:
# "The time step"); the cylinder's and the disc's compacted boxes are cached in OUT/genesis_cache
# (without a cache each run adds 35 minutes of compaction on one thread).  About 1-1.5 hours
# per variant on 2 cores.
# Usage: validation/chapter6/run_calibration.sh [OUT] [VARIANT ...]   (OUT default
#        out/chapter6_calibration; variants default: energy_s074 tau10)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/chapter6_calibration}
shift || true
[ $# -gt 0 ] || set -- energy_s074 tau10
bin=build/fragdem
[ -x "$bin" ] || { echo "run_calibration.sh: $bin not found; run scripts/setup first" >&2; exit 1; }
mkdir -p "$out"
cache=(--set "generate[0].genesis_cache=$out/genesis_cache" --set run.dt_safety=0.4)
pair() {  # pair NAME [--set ...]: the UCT and the round disc of one bond set, side by side
  local name=$1; shift
  "$bin" run examples/chapter6/full/uniaxial_mortar.toml --continue --out "$out/uct_$name" --threads 1 -q "${cache[@]}" "$@" &
  "$bin" run examples/chapter6/full/brazilian_mortar.toml --continue --out "$out/bt_round_$name" --threads 1 -q "${cache[@]}" \
    --set "generate[0].flat_angle=0 deg" "$@"
  wait
}
mortar_pair() {  # mortar_pair NAME TAU GF: pair with the mortar bonds' tau/sigma_t and G_f [N/m]
  pair "$1" --set "bond_type.mortar.strength_ratio=$2" --set "bond_type.mortar.fracture_energy=$3 N/m"
}
concrete_pair() {  # concrete_pair NAME TAU GF: the full-size concrete UCT and round disc of a mortar set
  local name=$1${ALPHA:+_alpha$ALPHA} tau=$2 gf=$3 set=()   # each alpha its own output folders
  local uf; uf=$(python3 -c "print(2 * $gf / 3.85)")   # um: 2 G_f / sigma_t of the mortar (3.85 MPa)
  for t in mortar itz; do set+=(--set "bond_type.$t.strength_ratio=$tau" --set "bond_type.$t.fracture_energy=$gf N/m"); done
  set+=(--set "bond_type.granite.strength_ratio=$tau" --set "bond_type.granite.ultimate_opening=$uf um")
  set+=(--set "generate[0].aggregates.itz_contact_ratio=${ALPHA:-0.8}")
  "$bin" run examples/chapter6/full/uniaxial_concrete.toml --continue --out "$out/cuct_$name" --threads 1 -q "${cache[@]}" "${set[@]}" &
  "$bin" run examples/chapter6/full/brazilian_concrete.toml --continue --out "$out/cbt_round_$name" --threads 1 -q "${cache[@]}" \
    --set "generate[0].flat_angle=0 deg" "${set[@]}"
  wait
}
for v in "$@"; do
  case $v in
    energy_s074) pair "$v" --set "bond_type.mortar.shear_softening=energy" \
                   --set "bond_type.mortar.tensile_strength=2.85 MPa" --set "bond_type.mortar.fracture_energy=43.8 N/m" ;;
    tau10) pair "$v" --set "bond_type.mortar.strength_ratio=10" ;;
    tau10_gf56) mortar_pair "$v" 10 56 ;;
    tau8_gf56) mortar_pair "$v" 8 56 ;;
    tau75_gf67) mortar_pair "$v" 7.5 67 ;;
    tau76_gf73) mortar_pair "$v" 7.6 73 ;;
    concrete_tau75_gf67) concrete_pair "$v" 7.5 67 ;;
    *) echo "run_calibration.sh: unknown variant '$v' (energy_s074, tau10, tau10_gf56, tau8_gf56, tau75_gf67, tau76_gf73, concrete_tau75_gf67)" >&2; exit 2 ;;
  esac
done
