#!/usr/bin/env bash
# What makes the mortar's UCS grow with D/R_min (docs/validation/chapter6.md, "What the size
# dependence is made of"): the reduced mortar UCT of seed table 6.2 on cylinders of 20 x 40,
# 30 x 60 and 50 x 100 mm of R_min = 1 mm balls (D/R_min = 20, 30, 50), each as given, with
# frictionless ends, with brittle bonds (G_f = 2 N/m, u_f / u_p ~ 10), and with the shear
# branch that holds G_f A0 (shear_softening = "energy"); the 30 x 60 mm one with tau/sigma_t =
# 5 and 10; the reduced BT with both shear branches; and the coordination of each cylinder's
# balls by zone and where the first bonds break (skin_profile.py; the coordination from a
# one-step run with a snapshot).
# One thread per run, two at a time: about 45 minutes on 2 cores (the compactions are cached
# in OUT/genesis_cache).
# Usage: validation/chapter6/run_size_study.sh [OUT]   (OUT default out/chapter6_size)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/chapter6_size}
bin=build/fragdem
[ -x "$bin" ] || { echo "run_size_study.sh: $bin not found; run scripts/setup first" >&2; exit 1; }
mkdir -p "$out"
cache="$out/genesis_cache"
uct() {  # uct NAME D_MM [--set ...]
  local name=$1 d=$2; shift 2
  "$bin" run examples/chapter6/uniaxial_mortar.toml --continue --out "$out/$name" --threads 1 -q \
    --set "generate[0].diameter=$d mm" --set "generate[0].length=$((2 * d)) mm" \
    --set "generate[0].genesis_cache=$cache" "$@"
}
series() {  # all variants of one size, one after the other (the first one compacts the box)
  local d=$1
  uct "d${d}_table" "$d"
  uct "d${d}_free_ends" "$d" --set "lab.wall_friction=0"
  uct "d${d}_brittle" "$d" --set "bond_type.mortar.fracture_energy=2 N/m"
  uct "d${d}_shear_energy" "$d" --set "bond_type.mortar.shear_softening=energy"
  uct "d${d}_snapshot" "$d" --set "output.snapshot_every=1" --max-steps 1
}
series 50 &
series 20
series 30
uct d30_ratio10 30 --set "bond_type.mortar.strength_ratio=10"
uct d30_ratio5 30 --set "bond_type.mortar.strength_ratio=5"
bt() { "$bin" run examples/chapter6/brazilian_mortar.toml --continue --out "$out/$1" --threads 1 -q --set "generate[0].genesis_cache=$cache" "${@:2}"; }
bt bt_table
bt bt_shear_energy --set "bond_type.mortar.shear_softening=energy"
wait
for d in "$out"/*/; do
  [ -f "$d/run.json" ] || continue
  python3 -c "import json,sys; j=json.load(open(sys.argv[1]+'run.json')); r=j['results']; s=j['specimens'][0]; \
print(f\"{sys.argv[1]:40s} balls {s['particles']:7.0f} bonds/ball {s['bonds']/s['particles']:.2f} strength {r.get('strength',0)/1e6:7.2f} MPa \
modulus {r.get('young_modulus', r.get('apparent_modulus',0))/1e9:6.2f} GPa broken {r['bonds_broken']:6.0f} in shear {r['bonds_broken_shear']:4.0f}\")" "$d"
done
python3 validation/chapter6/skin_profile.py "$out"/d*/
