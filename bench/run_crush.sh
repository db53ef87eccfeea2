#!/usr/bin/env bash
# Benchmark: the 11,000-ball single-grain crush of seed table 3.1
# (examples/chapter3/single_grain_crush.toml) to first fragmentation, at each thread count.
# See bench/README.md.  A run takes minutes.
#
# Usage: bench/run_crush.sh [--threads "1 2"] [--repeat R] [--bin PATH] [--build-dir DIR]
#                           [--scenario FILE] [--json FILE] [--keep] [--max-steps N]
#   --threads     thread counts to run (default "1 2")
#   --repeat R    run every thread count R times (default 1), interleaved
#   --bin         fragdem_bench_crush executable (default BUILD/bench/fragdem_bench_crush,
#                 built with cmake --build BUILD --target fragdem_bench_crush if missing)
#   --build-dir   build directory (default build)
#   --scenario    scenario file (default examples/chapter3/single_grain_crush.toml)
#   --json FILE   write all runs as JSON (default: crush_results.json in the temporary directory)
#   --keep        keep the temporary directory (the run directories: history.csv, run.json, ...)
#   --max-steps N stop every run after N steps (a quick check of the script, not a benchmark)
set -euo pipefail

root=$(git -C "$(dirname "$0")" rev-parse --show-toplevel 2>/dev/null || (cd "$(dirname "$0")/.." && pwd))
build="$root/build"
bin=""
json=""
keep=0
repeat=1
threads="1 2"
scenario="$root/examples/chapter3/single_grain_crush.toml"
max_steps=()

while [ $# -gt 0 ]; do
  case "$1" in
    --threads) threads=$2; shift ;;
    --repeat) repeat=$2; shift ;;
    --bin) bin=$2; shift ;;
    --build-dir) build=$2; shift ;;
    --scenario) scenario=$2; shift ;;
    --json) json=$2; shift ;;
    --keep) keep=1 ;;
    --max-steps) max_steps=(--max-steps "$2"); shift ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "run_crush: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

if [ -z "$bin" ]; then
  bin="$build/bench/fragdem_bench_crush"
  if [ ! -x "$bin" ]; then
    echo "run_crush: building fragdem_bench_crush in $build"
    cmake --build "$build" --target fragdem_bench_crush -j"$(nproc)" >/dev/null
  fi
fi
[ -x "$bin" ] || { echo "run_crush: $bin is not executable" >&2; exit 1; }
[ -f "$scenario" ] || { echo "run_crush: $scenario not found" >&2; exit 1; }
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3

tmp=$(mktemp -d "${TMPDIR:-/tmp}/fragdem_crush.XXXXXX")
if [ "$keep" = 0 ] && [ -z "$json" ]; then keep=1; fi   # the JSON lives there: keep it
[ "$keep" = 1 ] || trap 'rm -rf "$tmp"' EXIT
[ -n "$json" ] || json="$tmp/crush_results.json"
echo "run_crush: runs and logs in $tmp"

for rep in $(seq 1 "$repeat"); do
  for t in $threads; do
    log="$tmp/crush_t${t}_r${rep}"
    echo "== crush, $t threads, repeat $rep/$repeat"
    start=$(date +%s.%N)
    "$bin" "$scenario" --threads "$t" --out "$log.run" --json "$log.json" "${max_steps[@]}" >"$log.out" 2>&1 \
      || { echo "run_crush: fragdem_bench_crush failed, see $log.out" >&2; cat "$log.out" >&2; exit 1; }
    end=$(date +%s.%N)
    sed 's/^/    /' "$log.out"
    echo "    process wall time $(awk -v a="$start" -v b="$end" 'BEGIN {printf "%.1f", b - a}') s"
  done
done

"$py" - "$tmp" "$json" "$(nproc)" "$(uname -n)" <<'EOF'
import glob, json, os, statistics, sys
tmp, out = sys.argv[1], sys.argv[2]
runs = [json.load(open(p)) for p in sorted(glob.glob(os.path.join(tmp, "crush_t*_r*.json")))]
print()
print("| threads | runs | wall to end of crush [s] | crush steps | M bond-steps/s | first peak force [N] | displacement at peak [m] | tensile strength [Pa] |")
print("|---|---|---|---|---|---|---|---|")
for t in sorted({r["threads"] for r in runs}):
    rs = [r for r in runs if r["threads"] == t]
    med = lambda f: statistics.median(f(r) for r in rs)
    res = rs[0]["results"]
    print("| %d | %d | %.1f | %d | %.3f | %.5g | %.5g | %.5g |" % (
        t, len(rs), med(lambda r: r["to_crush_end_s"]), rs[0]["crush_steps"], med(lambda r: r["bond_steps_per_s"]) / 1e6,
        res.get("first_peak_force", float("nan")), res.get("displacement_at_peak", float("nan")),
        res.get("tensile_strength", float("nan"))))
print("(medians over repeats; wall: sum of the stages' wall seconds in run.json up to and including `crush`;")
print(" bond-steps: bonds at start x crush steps / crush wall seconds)")
json.dump({"machine": {"host": sys.argv[4], "cores": int(sys.argv[3])}, "runs": runs}, open(out, "w"), indent=2)
print("JSON:", out)
EOF
