#!/usr/bin/env bash
# The plane-mode ratio, sturdier than one pair of runs: ours (fracture_bench) and the
# peer's (trimesh_slice.py, with our allocator settings, its faster way here) run
# alternately ROUNDS times, each a median of 15, and the ratio of each round and the
# median ratio are printed. On a VM whose speed drifts by 10% within minutes, a round's
# two figures see the same minute.
# Usage: tests/bench/plane_ratio.sh BUILD [MESH --plane A,B,C,D] [--rounds N]
set -euo pipefail
build="$1"
shift
rounds=5
args=()
while [ $# -gt 0 ]; do
  if [ "$1" = "--rounds" ]; then rounds="$2"; shift 2; else args+=("$1"); shift; fi
done
here="$(cd "$(dirname "$0")" && pwd)"
tunables="glibc.malloc.trim_threshold=1073741824:glibc.malloc.mmap_threshold=33554432:glibc.malloc.top_pad=67108864"
ratios=()
for ((r = 1; r <= rounds; r++)); do
  ours=$("$build/tests/fracture_bench" "${args[@]}" --runs 15 | sed -n 's/.*median of 15 runs: \([0-9.]*\) ms.*/\1/p')
  peer=$(GLIBC_TUNABLES="$tunables" "$build/bench-venv/bin/python" "$here/trimesh_slice.py" "${args[@]}" --runs 15 |
    sed -n 's/.*median of 15 runs: \([0-9.]*\) ms.*/\1/p')
  ratio=$(python3 -c "print(f'{$ours / $peer:.3f}')")
  ratios+=("$ratio")
  echo "round $r: shardkit $ours ms, trimesh $peer ms, ratio $ratio"
done
python3 -c "import statistics, sys; print('median ratio', statistics.median(map(float, sys.argv[1:])))" "${ratios[@]}"
