#!/usr/bin/env bash
# make fuzz: runs every libFuzzer target for FUZZ_SECONDS wall seconds on FUZZ_JOBS
# processes (CPU time = seconds x jobs; the default 300 x 2 is the 10 CPU-minutes a
# target gets before an issue calls it fuzzed), on a seed corpus kept between runs.
#   tests/fuzz/run_fuzzers.sh FUZZ_BUILD RELEASE_BUILD OUT [TARGET...]
# A finding (crash, sanitizer report, broken invariant, leak, timeout over 10 s, more
# than 2 GB) lands in OUT/findings/TARGET/; minimise it with
#   FUZZ_BUILD/tests/fuzz/fuzz_TARGET -minimize_crash=1 -runs=10000 FILE
# and commit the result under tests/fuzz/regressions/TARGET/ with the fix.
set -euo pipefail
fuzz_build=$(realpath "$1") release_build=$(realpath "$2") out=$(realpath -m "$3")
shift 3
here="$(cd "$(dirname "$0")" && pwd)"
seconds=${FUZZ_SECONDS:-300}
jobs=${FUZZ_JOBS:-2}
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(obj ply stl off gltf glb drc parts animation script exr points)
mkdir -p "$out"
[ -d "$out/corpus" ] || python3 "$here/make_corpus.py" "$release_build" "$out/corpus"
summary="$out/summary.tsv"
[ -f "$summary" ] || printf 'target\tseconds\tjobs\tcpu_minutes\texecutions\tcorpus\tfindings\n' > "$summary"
for target in "${targets[@]}"; do
  exe="$fuzz_build/tests/fuzz/fuzz_$target"
  corpus="$out/corpus/$target" findings="$out/findings/$target" logs="$out/logs/$target"
  [ -x "$exe" ] || { echo "fuzz: no $exe (build the fuzzers first)"; exit 2; }
  mkdir -p "$corpus" "$findings" "$logs"
  dict=()
  [ -f "$here/dict_$target.txt" ] && dict=(-dict="$here/dict_$target.txt")
  echo "fuzz: $target for ${seconds}s on $jobs processes"
  # bash's `time` reports the CPU seconds of the fuzzing processes (user + system).
  TIMEFORMAT='%U %S'
  cpu=$( { time (cd "$logs" && rm -f fuzz-*.log && "$exe" -max_total_time="$seconds" -jobs="$jobs" -workers="$jobs" \
     -timeout=10 -rss_limit_mb=2048 -max_len=262144 -print_final_stats=1 \
     -artifact_prefix="$findings/" "${dict[@]}" "$corpus" "$here/regressions/$target" >/dev/null 2>&1 || true) ; } 2>&1 )
  cpu_minutes=$(echo "$cpu" | awk '{printf "%.1f", ($1 + $2) / 60}')

  executions=$(cat "$logs"/fuzz-*.log | sed -n 's/^stat::number_of_executed_units: *//p' | awk '{s+=$1} END {print s+0}')
  found=$(find "$findings" -type f | wc -l)
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$target" "$seconds" "$jobs" "$cpu_minutes" "$executions" "$(ls "$corpus" | wc -l)" "$found" >> "$summary"
  echo "fuzz: $target: $executions executions in $cpu_minutes CPU-minutes, $found findings"
done
column -t "$summary"
