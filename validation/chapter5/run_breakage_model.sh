#!/usr/bin/env bash
# The seed's figs. 5.1-5.4 with the breakage mechanics material point: isotropic and oedometric
# compression for omega = 0, 30, 60, 90 deg and omega = (pi/2) B, then the figures
# docs/validation/figures/ch5_breakage_model_{isotropic,oedometric}_*.png.
# Usage: validation/chapter5/run_breakage_model.sh FRAGDEM_BINARY [OUT_ROOT]
set -euo pipefail
bin=$1
root=${2:-out/ch5_breakage_model}
here=$(dirname "$0")
examples=$here/../../examples/chapter5/breakage_model
for path in isotropic oedometric; do
  dirs=()
  for omega in 0 30 60 90; do
    d=$root/$path-omega$omega
    "$bin" breakage-model "$examples/breakage_mechanics_$path.toml" --out "$d" -q \
      --set coupling=constant --set "omega=$omega deg"
    dirs+=("$d")
  done
  # omega = (pi/2) B takes no omega key: a copy of the input without it.
  d=$root/$path-proportional
  mkdir -p "$root"
  grep -v '^omega' "$examples/breakage_mechanics_$path.toml" > "$root/$path-proportional.toml"
  "$bin" breakage-model "$root/$path-proportional.toml" --out "$d" -q --set coupling=proportional
  dirs+=("$d")
  "$here/plot_breakage_model.sh" -p "ch5_breakage_model_$path" "${dirs[@]}"
done
