#!/usr/bin/env bash
# Runs the reduced chapter 3-6 examples (the settings of tests/verification/*_reduced.cpp) with
# two fragdem binaries and compares what they produce: every number of run.json's "results"
# and every value of history.csv in the columns both write (a column the new binary adds is
# named).  A redesign that keeps the physics gives identical numbers.
#
# Usage: bench/compare_results.sh OLD_FRAGDEM NEW_FRAGDEM [WORKDIR]
#   prints one line per example and result key, and exits 1 when anything differs.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
old=$(realpath "$1")
new=$(realpath "$2")
work=${3:-$(mktemp -d -t fragdem_compare.XXXXXX)}
mkdir -p "$work"
echo "compare_results: runs in $work"

ch3=(generate[0].diameter=0.2e-3 output.history_every=1000 output.snapshot_every=1000000)
ch4=(generate[0].radius=3e-3 generate[0].height=8e-3 lab.cell_diameter=6e-3 lab.cell_height=8e-3
     lab.sample_height=3.5e-3 lab.axial_strain=0.15 "lab.psd_strains=[0,0.05,0.1,0.15]"
     lab.deposit_ratio=0.1 lab.deposit_friction=0.2 output.history_every=500
     output.snapshot_every=1000000)
ch6=(generate[0].diameter=8e-3 generate[0].length=16e-3 generate[0].min_radius=0.5e-3
     output.history_every=20 'generate[0].genesis_cache=""' lab.platen_velocity=0.05)

run_one() {  # binary tag example overrides...
  local bin=$1 tag=$2 example=$3
  shift 3
  local sets=()
  for o in "$@"; do sets+=(--set "$o"); done
  "$bin" run "$root/examples/$example" -o "$work/$tag/$(basename "$example" .toml)" \
    --threads 1 --quiet --overwrite "${sets[@]}" >"$work/$tag.$(basename "$example" .toml).log" 2>&1
}

status=0
for tag in old new; do
  bin=$old
  [ "$tag" = new ] && bin=$new
  run_one "$bin" "$tag" chapter3/single_grain_crush.toml "${ch3[@]}"
  run_one "$bin" "$tag" chapter4/oedometer.toml "${ch4[@]}"
  run_one "$bin" "$tag" chapter6/uniaxial_mortar.toml "${ch6[@]}"
  # Chapter 5: the energy estimate of the chapter-4 oedometer run.
  "$bin" energy -o "$work/$tag/energy" --run "$work/$tag/oedometer" --density "2180 kg/m^3" --r-t "0.1 mm" \
    >"$work/$tag.energy.log" 2>&1
done
for ex in single_grain_crush oedometer uniaxial_mortar; do
  /usr/bin/python3 - "$work/old/$ex/history.csv" "$work/new/$ex/history.csv" "$ex" <<'PY' || status=1
import csv, sys
old, new = (list(csv.reader(open(p))) for p in sys.argv[1:3])
common = [c for c in old[0] if c in new[0]]
added = [c for c in new[0] if c not in old[0]]
io, inew = [old[0].index(c) for c in common], [new[0].index(c) for c in common]
same = len(old) == len(new) and all(
    [a[k] for k in io] == [b[k] for k in inew] for a, b in zip(old[1:], new[1:]))
print(f"{sys.argv[3]}: history.csv {len(old) - 1} rows x {len(common)} columns "
      + ("identical" if same else "DIFFER")
      + (f"; columns added: {', '.join(added)}" if added else "")
      + (f"; columns removed: {', '.join(c for c in old[0] if c not in new[0])}"
         if len(common) < len(old[0]) else ""))
sys.exit(0 if same and len(common) == len(old[0]) else 1)
PY
  /usr/bin/python3 - "$work/old/$ex/run.json" "$work/new/$ex/run.json" "$ex" <<'PY' || status=1
import json, sys
old, new = (json.load(open(p))["results"] for p in sys.argv[1:3])
bad = 0
for k in sorted(set(old) | set(new)):
    a, b = old.get(k), new.get(k)
    same = a == b
    bad += not same
    if isinstance(a, (int, float)) or not same:
        print(f"  {sys.argv[3]}.{k} = {a}" + ("" if same else f"  (new: {b})"))
sys.exit(1 if bad else 0)
PY
done
if cmp -s "$work/old/energy/energy_estimate.csv" "$work/new/energy/energy_estimate.csv"; then
  echo "energy: energy_estimate.csv identical"
else
  echo "energy: energy_estimate.csv DIFFERS"
  status=1
fi
exit $status
