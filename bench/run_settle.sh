#!/usr/bin/env bash
# Peer benchmark, problem A "granular settle": fragdem vs LIGGGHTS vs LAMMPS in one invocation,
# on the same machine, same geometry, same step counts.  See bench/README.md.
#
# Usage: bench/run_settle.sh [--100k] [--only-100k] [--repeat R] [--workers "1 2"]
#                            [--bin PATH] [--build-dir DIR] [--json FILE] [--keep]
#                            [--no-peers] [--settle N] [--steps N] [--steps-100k N]
#                            [--baseline PATH]
#   --100k        also run the 100,000-sphere problem (500 timed steps, as the reference figures)
#   --only-100k   run only the 100k problem
#   --repeat R    run every case R times and report the median rate (default 1)
#   --workers     fragdem threads / peer MPI ranks to run (default "1 2")
#   --bin         fragdem_bench_settle executable (default BUILD/bench/fragdem_bench_settle,
#                 built with cmake --build BUILD --target fragdem_bench_settle if missing)
#   --json FILE   write all runs and the summary as JSON (default: settle_results.json in the
#                 temporary directory, whose path is printed)
#   --keep        keep the temporary directory (geometry, logs)
#   --baseline    another fragdem_bench_settle (an older build) run right after the current one
#                 on every case: the summary adds their paired rate ratio new/baseline
set -euo pipefail

root=$(git -C "$(dirname "$0")" rev-parse --show-toplevel 2>/dev/null || (cd "$(dirname "$0")/.." && pwd))
shared="$root/../shared/bench"
build="$root/build"
bin=""
baseline=""
json=""
keep=0
peers=1
repeat=1
workers="1 2"
sizes="20k"
nsettle=1000
nsteps=1000
nsteps_100k=500

while [ $# -gt 0 ]; do
  case "$1" in
    --100k) sizes="20k 100k" ;;
    --only-100k) sizes="100k" ;;
    --repeat) repeat=$2; shift ;;
    --workers) workers=$2; shift ;;
    --bin) bin=$2; shift ;;
    --baseline) baseline=$2; shift ;;
    --build-dir) build=$2; shift ;;
    --json) json=$2; shift ;;
    --keep) keep=1 ;;
    --no-peers) peers=0 ;;
    --settle) nsettle=$2; shift ;;
    --steps) nsteps=$2; shift ;;
    --steps-100k) nsteps_100k=$2; shift ;;
    -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
    *) echo "run_settle: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done

[ -f "$shared/gen_geometry.py" ] || { echo "run_settle: $shared/gen_geometry.py not found" >&2; exit 1; }
if [ -z "$bin" ]; then
  bin="$build/bench/fragdem_bench_settle"
  if [ ! -x "$bin" ]; then
    echo "run_settle: building fragdem_bench_settle in $build"
    cmake --build "$build" --target fragdem_bench_settle -j"$(nproc)" >/dev/null
  fi
fi
[ -x "$bin" ] || { echo "run_settle: $bin is not executable" >&2; exit 1; }

# The Debian python has numpy; a pyenv shim may not.
py=python3
[ -x /usr/bin/python3 ] && py=/usr/bin/python3

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# One OpenMP thread per MPI rank for the peers (LAMMPS may be built with OpenMP).
export OMP_NUM_THREADS=1

timev=()
if [ -x /usr/bin/time ] && /usr/bin/time -v true >/dev/null 2>&1; then
  timev=(/usr/bin/time -v)
else
  echo "run_settle: /usr/bin/time not available (apt package 'time', scripts/setup --peers): no peer memory figures" >&2
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/fragdem_settle.XXXXXX")
if [ "$keep" = 0 ] && [ -z "$json" ]; then keep=1; fi   # the JSON lives there: keep it
[ "$keep" = 1 ] || trap 'rm -rf "$tmp"' EXIT
[ -n "$json" ] || json="$tmp/settle_results.json"
records="$tmp/records.jsonl"
: >"$records"

echo "run_settle: geometry and logs in $tmp"
"$py" "$shared/gen_geometry.py" "$tmp" >/dev/null

# Peak RSS in kB from a /usr/bin/time -v log (largest process of the tree; -1 if unknown).
peak_kb() { awk -F: '/Maximum resident set size/ {gsub(/ /, "", $2); print $2; found=1} END {if (!found) print -1}' "$1"; }

# Emits "loop_s procs steps atoms ke_total" from a LAMMPS/LIGGGHTS log: the last "Loop time"
# line and the last thermo row before it (KinEng, plus the rotational column for LIGGGHTS).
parse_peer() {
  awk '
    /^[ \t]*[0-9]+[ \t]+[0-9]+[ \t]+[-+0-9.eE]+/ { row = $0 }
    /^Loop time of/ { t = $4; p = $6; s = $9; m = $12; last = row }
    END {
      n = split(last, f, " ");
      ke = f[3]; if (n >= 4) ke += f[4];
      if (t == "") print "nan 0 0 0 nan"; else print t, p, s, m, ke
    }' "$1"
}

run_fragdem() {  # size threads rep steps [binary code]
  local size=$1 w=$2 rep=$3 steps=$4 exe=${5:-$bin} code=${6:-fragdem}
  local log="$tmp/${code}_${1}_t${2}_r${3}"
  "$exe" --geom "$tmp/settle_$size" --threads "$w" --settle "$nsettle" --steps "$steps" \
         --json "$log.json" >"$log.out" 2>&1 || { echo "fragdem failed, see $log.out" >&2; cat "$log.out" >&2; exit 1; }
  "$py" - "$log.json" "$size" "$rep" "$code" >>"$records" <<'EOF'
import json, sys
j = json.load(open(sys.argv[1]))
print(json.dumps({"code": sys.argv[4], "size": sys.argv[2], "workers": j["threads"], "repeat": int(sys.argv[3]),
                  "atoms": j["particles"], "steps": j["timed_steps"], "timed_s": j["timed_s"],
                  "rate": j["particle_steps_per_s"], "peak_kb": j["peak_rss_bytes"] / 1024,
                  "ke_end": j["kinetic_end_J"], "ke_settled": j["kinetic_after_settle_J"],
                  "contacts_settled": j["contacts_after_settle"], "contacts_end": j["contacts_end"],
                  "rebuilds_timed": j["rebuilds_timed"]}))
EOF
  sed -n 's/^  timed: */    /p' "$log.out"
}

run_peer() {  # code exe input size ranks rep steps
  local code=$1 exe=$2 input=$3 size=$4 w=$5 rep=$6 steps=$7 log="$tmp/${1}_${4}_np${5}_r${6}"
  local xhi yhi
  read -r _ xhi _ yhi _ _ <"$tmp/settle_$size.box"
  "${timev[@]}" -o "$log.time" mpirun -np "$w" "$exe" -in "$input" -log none \
      -var data "$tmp/settle_$size.data" -var xhi "$xhi" -var yhi "$yhi" \
      -var nsettle "$nsettle" -var nsteps "$steps" >"$log.out" 2>&1 \
      || { echo "$code failed, see $log.out" >&2; tail -20 "$log.out" >&2; exit 1; }
  local kb=-1
  [ ${#timev[@]} -gt 0 ] && kb=$(peak_kb "$log.time")
  read -r t p s m ke < <(parse_peer "$log.out")
  echo "{\"code\": \"$code\", \"size\": \"$size\", \"workers\": $p, \"repeat\": $rep, \"atoms\": $m, \"steps\": $s, \"timed_s\": $t, \"rate\": $(awk -v m="$m" -v s="$s" -v t="$t" 'BEGIN {print m * s / t}'), \"peak_kb\": $kb, \"ke_end\": $ke}" >>"$records"
  echo "    $code np $w: $s steps in $t s -> $(awk -v m="$m" -v s="$s" -v t="$t" 'BEGIN {printf "%.3f", m * s / t / 1e6}') M particle-steps/s"
}

for size in $sizes; do
  steps=$nsteps
  [ "$size" = 100k ] && steps=$nsteps_100k
  for rep in $(seq 1 "$repeat"); do
    echo "== settle $size, repeat $rep/$repeat ($nsettle untimed + $steps timed steps)"
    for w in $workers; do
      run_fragdem "$size" "$w" "$rep" "$steps"
      [ -n "$baseline" ] && run_fragdem "$size" "$w" "$rep" "$steps" "$baseline" fragdem_baseline
      if [ "$peers" = 1 ]; then
        command -v liggghts >/dev/null && run_peer liggghts liggghts "$shared/peers/liggghts_settle.in" "$size" "$w" "$rep" "$steps"
        command -v lmp >/dev/null && run_peer lammps lmp "$shared/peers/lammps_settle.in" "$size" "$w" "$rep" "$steps"
      fi
    done
  done
done

"$py" - "$records" "$json" "$(nproc)" "$(uname -n)" <<'EOF'
import json, statistics, sys
recs = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
groups = {}
for r in recs:
    groups.setdefault((r["size"], r["code"], r["workers"]), []).append(r)
summary = []
for (size, code, w), rs in groups.items():
    rates = sorted(r["rate"] for r in rs)
    kb = max(r["peak_kb"] for r in rs)
    s = {"size": size, "code": code, "workers": w, "runs": len(rs), "rate_median": statistics.median(rates),
         "rate_min": rates[0], "rate_max": rates[-1], "peak_kb": kb, "atoms": rs[0]["atoms"],
         "bytes_per_particle": kb * 1024 / rs[0]["atoms"] if kb > 0 else None,
         "ke_end": statistics.median(r["ke_end"] for r in rs)}
    if code.startswith("fragdem"):
        s["contacts_settled"] = rs[0]["contacts_settled"]
        s["contacts_end"] = rs[0]["contacts_end"]
        s["rebuilds_timed"] = rs[0]["rebuilds_timed"]
    summary.append(s)
by = {(s["size"], s["code"], s["workers"]): s for s in summary}
print()
print("| size | workers | fragdem | LIGGGHTS | LAMMPS | fragdem/LIGGGHTS | fragdem/LAMMPS | fragdem/faster peer |")
print("|---|---|---|---|---|---|---|---|")
ratios = []
for size in dict.fromkeys(s["size"] for s in summary):
    for w in sorted({s["workers"] for s in summary if s["size"] == size}):
        f = by.get((size, "fragdem", w)); l = by.get((size, "liggghts", w)); m = by.get((size, "lammps", w))
        cell = lambda s: "%.2f" % (s["rate_median"] / 1e6) if s else "-"
        peers = [s for s in (l, m) if s]
        best = max(peers, key=lambda s: s["rate_median"]) if peers else None
        # Ratios are paired: fragdem and the peer of the same repeat ran back to back, so a
        # load change on a shared machine hits both; the median of the paired ratios is shown.
        def paired(code):
            rr = []
            for fr in groups.get((size, "fragdem", w), []):
                for pr in groups.get((size, code, w), []):
                    if pr["repeat"] == fr["repeat"]:
                        rr.append(fr["rate"] / pr["rate"])
            return statistics.median(rr) if rr else None
        r = {"size": size, "workers": w, "fragdem_over_liggghts": paired("liggghts"),
             "fragdem_over_lammps": paired("lammps")}
        if best:
            r["faster_peer"] = best["code"]
            r["fragdem_over_faster_peer"] = paired(best["code"])
        ratios.append(r)
        fmt = lambda x: "%.2f" % x if x is not None else "-"
        print("| %s | %d | %s | %s | %s | %s | %s | %s |" % (size, w, cell(f), cell(l), cell(m),
              fmt(r["fragdem_over_liggghts"]), fmt(r["fragdem_over_lammps"]), fmt(r.get("fragdem_over_faster_peer"))))
print("(M particle-steps/s, median of runs; ratios: median over repeats of fragdem/peer from the same")
print(" repeat, > 1 means fragdem is faster; faster peer = higher median rate)")
print()
print("| size | code | workers | peak RSS | bytes/particle | KE at end [J] | contacts settled / end |")
print("|---|---|---|---|---|---|---|")
for s in sorted(summary, key=lambda s: (s["size"], s["code"], s["workers"])):
    bpp = "%.0f" % s["bytes_per_particle"] if s["bytes_per_particle"] else "-"
    mb = "%.1f MB" % (s["peak_kb"] * 1024 / 1e6) if s["peak_kb"] > 0 else "-"
    c = "%d / %d" % (s["contacts_settled"], s["contacts_end"]) if "contacts_end" in s else "-"
    print("| %s | %s | %d | %s | %s | %.3e | %s |" % (s["size"], s["code"], s["workers"], mb, bpp, s["ke_end"], c))
print("(peak RSS: fragdem VmHWM of its process; peers: largest process under mpirun, i.e. per rank)")
# New binary against the baseline, paired by repeat (they ran back to back).
base_ratios = []
for (size, code, w), rs in groups.items():
    if code != "fragdem":
        continue
    old = {r["repeat"]: r["rate"] for r in groups.get((size, "fragdem_baseline", w), [])}
    pairs = [r["rate"] / old[r["repeat"]] for r in rs if r["repeat"] in old]
    if pairs:
        base_ratios.append({"size": size, "workers": w, "new_over_baseline": statistics.median(pairs)})
if base_ratios:
    print()
    print("| size | workers | fragdem | baseline | new/baseline |")
    print("|---|---|---|---|---|")
    for r in base_ratios:
        n, b = by[(r["size"], "fragdem", r["workers"])], by[(r["size"], "fragdem_baseline", r["workers"])]
        print("| %s | %d | %.3f | %.3f | %.3f |" % (r["size"], r["workers"], n["rate_median"] / 1e6,
                                                 b["rate_median"] / 1e6, r["new_over_baseline"]))
    ratios.extend(base_ratios)
json.dump({"machine": {"host": sys.argv[4], "cores": int(sys.argv[3])}, "runs": recs, "summary": summary,
           "ratios": ratios}, open(sys.argv[2], "w"), indent=2)
print("JSON:", sys.argv[2])
EOF
