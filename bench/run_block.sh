#!/usr/bin/env bash
# Peer benchmark, problem B "bonded block": fragdem vs Yade vs ESyS-Particle in one invocation,
# on the same machine, same geometry, same step counts.  See bench/README.md.
#
# Usage: bench/run_block.sh [--repeat R] [--workers "1 2"] [--bin PATH] [--build-dir DIR]
#                           [--json FILE] [--keep] [--no-peers] [--warm N] [--steps N]
#   --repeat R    run every case R times and report the median rate (default 1); repeats are
#                 interleaved so that load changes hit all codes
#   --workers     fragdem threads / Yade threads (-jW) / ESyS worker ranks (default "1 2")
#   --bin         fragdem_bench_block executable (default BUILD/bench/fragdem_bench_block,
#                 built with cmake --build BUILD --target fragdem_bench_block if missing)
#   --build-dir   build directory (default build)
#   --json FILE   write all runs and the summary as JSON (default: block_results.json in the
#                 temporary directory, whose path is printed)
#   --keep        keep the temporary directory (geometry, logs)
#   --no-peers    run fragdem only
#   --warm N      untimed steps (default 200)
#   --steps N     timed steps (default 1000)
set -euo pipefail

root=$(git -C "$(dirname "$0")" rev-parse --show-toplevel 2>/dev/null || (cd "$(dirname "$0")/.." && pwd))
shared="$root/../shared/bench"
build="$root/build"
bin=""
json=""
keep=0
peers=1
repeat=1
workers="1 2"
nwarm=200
nsteps=1000

while [ $# -gt 0 ]; do
  case "$1" in
    --repeat) repeat=$2; shift ;;
    --workers) workers=$2; shift ;;
    --bin) bin=$2; shift ;;
    --build-dir) build=$2; shift ;;
    --json) json=$2; shift ;;
    --keep) keep=1 ;;
    --no-peers) peers=0 ;;
    --warm) nwarm=$2; shift ;;
    --steps) nsteps=$2; shift ;;
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
    *) echo "run_block: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

[ -f "$shared/gen_geometry.py" ] || { echo "run_block: $shared/gen_geometry.py not found" >&2; exit 1; }
if [ -z "$bin" ]; then
  bin="$build/bench/fragdem_bench_block"
  if [ ! -x "$bin" ]; then
    echo "run_block: building fragdem_bench_block in $build"
    cmake --build "$build" --target fragdem_bench_block -j"$(nproc)" >/dev/null
  fi
fi
[ -x "$bin" ] || { echo "run_block: $bin is not executable" >&2; exit 1; }

# The Debian python (json, statistics; gen_geometry.py itself needs only the standard library).
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi_root=()
[ "$(id -u)" = 0 ] && mpi_root=(--allow-run-as-root)

timev=0
if [ -x /usr/bin/time ] && /usr/bin/time -v true >/dev/null 2>&1; then
  timev=1
else
  echo "run_block: /usr/bin/time not available (apt package 'time', scripts/setup --peers): no peer memory figures" >&2
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/fragdem_block.XXXXXX")
if [ "$keep" = 0 ] && [ -z "$json" ]; then keep=1; fi   # the JSON lives there: keep it
[ "$keep" = 1 ] || trap 'rm -rf "$tmp"' EXIT
[ -n "$json" ] || json="$tmp/block_results.json"
records="$tmp/records.jsonl"
: >"$records"

echo "run_block: geometry and logs in $tmp"
"$py" "$shared/gen_geometry.py" "$tmp" >/dev/null
geom="$tmp/block"

# Runs a command under GNU time (log in $1) when it is available.
timed() {
  local out=$1; shift
  if [ "$timev" = 1 ]; then /usr/bin/time -v -o "$out" "$@"; else "$@"; fi
}

# Peak RSS in kB from a /usr/bin/time -v log (largest process of the tree; -1 if unknown).
peak_kb() { awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); print $2; found=1} END {if (!found) print -1}' "$1"; }

# One JSON record from a peer's "RESULT code=... key=value ... topF=..." line.  ESyS prints
# topF as a vector "x y z": its z component is taken.
record_peer() {  # log code workers rep peak_kb
  "$py" - "$@" <<'EOF'
import json, sys
log, code, w, rep, kb = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), float(sys.argv[5])
line = [l for l in open(log, errors="replace") if l.startswith("RESULT ")]
if not line:
    sys.exit("no RESULT line in " + log)
line = line[-1].split(None, 1)[1]
head, _, topf = line.partition("topF=")
kv = dict(t.split("=", 1) for t in head.split())
top = float(topf.split()[-1])
n, steps, t = int(kv["N"]), int(kv["nsteps"]), float(kv["timed_s"])
bonds = int(kv.get("bonds", kv.get("bonds0", -1)))
print(json.dumps({"code": code, "workers": w, "repeat": rep, "atoms": n, "bonds": bonds,
                  "bonds_end": int(kv.get("bonds_end", bonds)), "steps": steps, "warm": int(kv["nwarm"]),
                  "timed_s": t, "rate": n * steps / t, "bond_rate": bonds * steps / t,
                  "peak_kb": kb, "top_force": top}))
EOF
}

run_fragdem() {  # threads rep
  local w=$1 rep=$2 log="$tmp/fragdem_t${1}_r${2}"
  "$bin" --geom "$geom" --threads "$w" --warm "$nwarm" --steps "$nsteps" --json "$log.json" >"$log.out" 2>&1 \
    || { echo "fragdem failed, see $log.out" >&2; cat "$log.out" >&2; exit 1; }
  local kb
  kb=$("$py" -c 'import json,sys; print(json.load(open(sys.argv[1]))["peak_rss_bytes"] / 1024)' "$log.json")
  record_peer "$log.out" fragdem "$w" "$rep" "$kb" >>"$records"
  sed -n 's/^  timed: */    fragdem t'"$w"': /p' "$log.out"
}

# A peer that fails is reported and skipped, not fatal: the other codes still run.
run_yade() {  # workers rep
  local w=$1 rep=$2 log="$tmp/yade_j${1}_r${2}"
  if ! timed "$log.time" env OMP_NUM_THREADS="$w" yade -j"$w" -n -x "$shared/peers/yade_block.py" \
      "$geom.xyzr" "$geom.platens" "$nwarm" "$nsteps" \
      </dev/null >"$log.out" 2>&1 || ! grep -q '^RESULT ' "$log.out"; then
    echo "    yade -j$w failed, see $log.out:" >&2; tail -5 "$log.out" >&2; return 0
  fi
  local kb=-1
  [ "$timev" = 1 ] && kb=$(peak_kb "$log.time")
  record_peer "$log.out" yade "$w" "$rep" "$kb" >>"$records"
  echo "    yade -j$w: $(grep '^RESULT ' "$log.out" | grep -o 'timed_s=[^ ]*')"
}

# ESyS runs a master rank besides its W workers: W + 1 processes, more than Open MPI's default
# slots (one per core) at W = nproc, which it refuses ("not enough slots") without
# --oversubscribe.  The master mostly waits for the workers.
run_esys() {  # workers rep
  local w=$1 rep=$2 log="$tmp/esys_w${1}_r${2}"
  local over=()
  [ $((w + 1)) -gt "$(nproc)" ] && over=(--oversubscribe)
  if ! timed "$log.time" env OMP_NUM_THREADS=1 mpirun "${mpi_root[@]}" "${over[@]}" -np $((w + 1)) \
      esysparticle "$shared/peers/esys_block.py" \
      "$geom.xyzr" "$geom.platens" "$nwarm" "$nsteps" "$w" </dev/null >"$log.out" 2>&1 \
      || ! grep -q '^RESULT ' "$log.out"; then
    echo "    esys $w workers failed, see $log.out:" >&2; tail -5 "$log.out" >&2; return 0
  fi
  local kb=-1
  [ "$timev" = 1 ] && kb=$(peak_kb "$log.time")
  record_peer "$log.out" esys "$w" "$rep" "$kb" >>"$records"
  echo "    esys $w workers: $(grep '^RESULT ' "$log.out" | grep -o 'timed_s=[^ ]*')"
}

for rep in $(seq 1 "$repeat"); do
  echo "== block, repeat $rep/$repeat ($nwarm untimed + $nsteps timed steps)"
  for w in $workers; do
    run_fragdem "$w" "$rep"
    if [ "$peers" = 1 ]; then
      if command -v yade >/dev/null; then run_yade "$w" "$rep"; else echo "    yade not installed" >&2; fi
      if command -v esysparticle >/dev/null && command -v mpirun >/dev/null; then run_esys "$w" "$rep"
      else echo "    esysparticle/mpirun not installed" >&2; fi
    fi
  done
done

"$py" - "$records" "$json" "$(nproc)" "$(uname -n)" <<'EOF'
import json, statistics, sys
recs = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
groups = {}
for r in recs:
    groups.setdefault((r["code"], r["workers"]), []).append(r)
summary = []
for (code, w), rs in groups.items():
    rates = sorted(r["rate"] for r in rs)
    kb = max(r["peak_kb"] for r in rs)
    summary.append({"code": code, "workers": w, "runs": len(rs), "rate_median": statistics.median(rates),
                    "rate_min": rates[0], "rate_max": rates[-1],
                    "bond_rate_median": statistics.median(r["bond_rate"] for r in rs),
                    "peak_kb": kb, "atoms": rs[0]["atoms"], "bonds": rs[0]["bonds"],
                    "bonds_end": rs[0]["bonds_end"],
                    "top_force_median": statistics.median(r["top_force"] for r in rs)})
by = {(s["code"], s["workers"]): s for s in summary}
def paired(code, w):
    # Ratios are paired: fragdem and the peer of the same repeat ran back to back, so a load
    # change on a shared machine hits both; the median of the paired ratios is shown.
    rr = [fr["rate"] / pr["rate"] for fr in groups.get(("fragdem", w), [])
          for pr in groups.get((code, w), []) if pr["repeat"] == fr["repeat"]]
    return statistics.median(rr) if rr else None
fmt = lambda x, f="%.2f": f % x if x is not None else "-"
print()
print("| workers | fragdem | Yade | ESyS | fragdem/Yade | fragdem/ESyS |")
print("|---|---|---|---|---|---|")
ratios = []
for w in sorted({s["workers"] for s in summary}):
    cell = lambda c: fmt(by[(c, w)]["rate_median"] / 1e6) if (c, w) in by else "-"
    r = {"workers": w, "fragdem_over_yade": paired("yade", w), "fragdem_over_esys": paired("esys", w)}
    ratios.append(r)
    print("| %d | %s | %s | %s | %s | %s |" % (w, cell("fragdem"), cell("yade"), cell("esys"),
          fmt(r["fragdem_over_yade"]), fmt(r["fragdem_over_esys"])))
print("(M particle-steps/s = N x timed steps / timed seconds, median of runs; ratios: median over repeats")
print(" of fragdem/peer from the same repeat, > 1 means fragdem is faster)")
print()
print("| code | workers | runs | M particle-steps/s (min-max) | M bond-steps/s | peak RSS | bonds start/end | top platen force [N] |")
print("|---|---|---|---|---|---|---|---|")
for s in sorted(summary, key=lambda s: (s["code"], s["workers"])):
    mb = "%.1f MB" % (s["peak_kb"] * 1024 / 1e6) if s["peak_kb"] > 0 else "-"
    print("| %s | %d | %d | %.3f (%.3f-%.3f) | %.3f | %s | %d / %d | %.4g |" % (
        s["code"], s["workers"], s["runs"], s["rate_median"] / 1e6, s["rate_min"] / 1e6, s["rate_max"] / 1e6,
        s["bond_rate_median"] / 1e6, mb, s["bonds"], s["bonds_end"], s["top_force_median"]))
print("(peak RSS: fragdem VmHWM of its process; peers: largest process of the tree (/usr/bin/time -v),")
print(" for ESyS one rank of W+1; top platen force: z component at the end, each code's own sign convention)")
json.dump({"machine": {"host": sys.argv[4], "cores": int(sys.argv[3])}, "runs": recs, "summary": summary,
           "ratios": ratios}, open(sys.argv[2], "w"), indent=2)
print("JSON:", sys.argv[2])
EOF
