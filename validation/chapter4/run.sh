#!/usr/bin/env bash
# The seed's oedometer test (examples/chapter4/oedometer.toml) and its variants: the other
# fragment templates and breakage criteria on the same specimen.  Writes DIR/<variant>/ (run
# directories with their figures, validation/chapter4/plot.sh) and DIR/summary.csv (one row
# per variant: run.json results and breakage counts).
#
# Usage: validation/chapter4/run.sh [--reduced] [--out DIR] [--bin PATH] [--only NAME...]
#   --reduced   a 10 mm cell (about 270 grains, 7 mm sample) instead of the seed's 15 mm cell
#               (922 grains, 12.25 mm): minutes per variant instead of tens of minutes
#   --only      variants to run: seed mcdowell lobo_guerrero ciantia mean_stress
#               octahedral_shear tsoungui mean_normal_force
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin="$root/build/fragdem"
out="$root/out/validation-chapter4"
reduced=0
only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --reduced) reduced=1 ;;
    --out) out=$2; shift ;;
    --bin) bin=$2; shift ;;
    --only) shift; only="$*"; break ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[ -x "$bin" ] || { echo "fragdem not built: run ./scripts/setup first (or pass --bin)" >&2; exit 1; }
variants=${only:-"seed mcdowell lobo_guerrero ciantia mean_stress octahedral_shear tsoungui mean_normal_force"}
mkdir -p "$out"

size=()
if [ $reduced = 1 ]; then
  size=(--set generate[0].radius=5e-3 --set generate[0].height=20e-3 --set lab.cell_diameter=10e-3
        --set lab.cell_height=20e-3 --set lab.sample_height=7e-3)
fi

overrides_of() {
  case "$1" in
    seed) ;;
    # Two equal spheres overlap their neighbours more at insertion than the tangent templates.
    mcdowell) echo "--set breakage.fragments=\"mcdowell_de_bono\" --set run.max_overlap_ratio=1.5" ;;
    lobo_guerrero) echo "--set breakage.fragments=\"lobo_guerrero\"" ;;
    ciantia) echo "--set breakage.fragments=\"ciantia14\"" ;;
    mean_stress|octahedral_shear|tsoungui|mean_normal_force) echo "--set breakage.criterion=\"$1\"" ;;
    *) echo "unknown variant $1" >&2; exit 2 ;;
  esac
}

for v in $variants; do
  dir="$out/$v"
  echo "== $v"
  # shellcheck disable=SC2046
  "$bin" run "$root/examples/chapter4/oedometer.toml" --continue --out "$dir" --threads "${THREADS:-2}" --quiet \
    "${size[@]}" $(overrides_of "$v") || echo "$v: run failed (see $dir/run.json)"
  [ -f "$dir/shape.csv" ] && "$root/validation/chapter4/plot.sh" "$dir" > /dev/null || true
done

# summary.csv: one row per variant that has a run.json
python3 - "$out" $variants <<'PY'
import json, os, sys
out, names = sys.argv[1], sys.argv[2:]
keys = ["status", "wall_seconds", "steps", "particles", "grains_broken", "original_grains_broken",
        "mass_lost_fraction", "bonds_broken", "axial_stress_top", "void_ratio", "hardin_breakage",
        "einav_breakage", "lade_b10", "marsal_breakage", "d15_initial", "d15_final",
        "coarse_fr_percent_0.9_1.0", "coarse_ar_percent_1.0_1.5", "coarse_ar_percent_1.5_2.0",
        "scaled_mass_ratio"]
rows = []
for n in names:
    f = os.path.join(out, n, "run.json")
    if not os.path.exists(f):
        continue
    j = json.load(open(f))
    flat = {"status": j["status"], "wall_seconds": j["wall_seconds"], "steps": j["steps"]}
    flat.update(j.get("final", {}))
    flat.update(j.get("results", {}))
    flat.update(j.get("breakage", {}))
    rows.append([n] + [str(flat.get(k, "")) for k in keys])
with open(os.path.join(out, "summary.csv"), "w") as s:
    s.write("variant," + ",".join(keys) + "\n")
    for r in rows:
        s.write(",".join(r) + "\n")
print("wrote", os.path.join(out, "summary.csv"))
PY
