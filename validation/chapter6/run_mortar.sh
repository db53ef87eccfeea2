#!/usr/bin/env bash
# The mortar runs of docs/validation/chapter6.md (seed table 6.2, reduced specimens): the UCT
# and BT examples as given, the BT on a round disc and with other flats, at other platen
# speeds, the UCT with the consistent shear modulus E/(2(1 + nu)), and the resolution series.  Each run writes OUT/<name>/ (run.json results, history.csv, cracks/).
# About 1.5 hours on 2 cores in all (most of it the 0.75 and 0.6 mm cylinders, the 50 mm one and
# the 0.5 mm disc).
# Usage: validation/chapter6/run_mortar.sh [OUT]   (OUT default out/chapter6)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-out/chapter6}
bin=build/fragdem
[ -x "$bin" ] || { echo "run_mortar.sh: $bin not found; run scripts/setup first" >&2; exit 1; }
run() { name=$1; file=$2; shift 2; "$bin" run "examples/chapter6/$file" --continue --out "$out/$name" --threads 2 -q "$@"; }
run uct_table uniaxial_mortar.toml
run bt_table brazilian_mortar.toml
run bt_round brazilian_mortar.toml --set "generate[0].flat_angle=0 deg"
for a in 10 30 40; do run bt_flat$a brazilian_mortar.toml --set "generate[0].flat_angle=$a deg"; done
for v in 0.025 0.1 0.2; do run bt_v$v brazilian_mortar.toml --set lab.platen_velocity=$v; done
run uct_g153 uniaxial_mortar.toml --set material.mortar.shear_modulus=15.3e9
run uct_r150 uniaxial_mortar.toml --set "generate[0].min_radius=1.5e-3"
run uct_r075 uniaxial_mortar.toml --set "generate[0].min_radius=0.75e-3"
run bt_r050 brazilian_mortar.toml --set "generate[0].min_radius=0.5e-3"
# Size and ball size apart: the same D/R_min = 50 (about 11,800 balls each), 1 mm and 0.6 mm.
run uct_d50 uniaxial_mortar.toml --set "generate[0].diameter=50 mm" --set "generate[0].length=100 mm"
run uct_r060 uniaxial_mortar.toml --set "generate[0].min_radius=0.6 mm"
for d in "$out"/*/; do
  python3 -c "import json,sys; r=json.load(open(sys.argv[1]+'run.json'))['results']; \
print(sys.argv[1], 'strength', r.get('strength'), 'modulus', r.get('young_modulus', r.get('apparent_modulus')), \
'bonds_broken', r.get('bonds_broken'))" "$d"
done
