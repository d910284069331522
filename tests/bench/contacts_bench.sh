#!/usr/bin/env bash
# issue 11's contacts benchmark: N Voronoi cells of a 1 m box (density 1000, its bottom
# 0.5 m above the ground plane y = 0) fall and come to rest, dt = 1/240, 240 frames,
# through `simulate` with contacts (tests/bench/contacts_pile.txt) and through
# pybullet 3.2.7 with the same hulls, masses, inertias and settings
# (tests/bench/pybullet_pile.py). Prints ms per 1/60 frame for both, their ratio, and
# the largest speed over the pieces at the last frame on each side.
#
#   tests/bench/contacts_bench.sh [BUILD] [--pieces N]... [--runs R]
#
# Ours: the wall time of `simulate` with 241 frames (frame 0, the initial state, and 240
# stepped ones) minus that of the same command with 1 frame (reading, setting up the
# world, writing; no step), over 240 frames, on every core (the narrow phase runs on the
# parallel layer; the bits are the same for any thread count). The GLB's animation is
# written in both runs.
# pybullet: stepSimulation alone, timed inside the script, with Bullet's contact
# breaking threshold and with our padding (--padded-as-ours); the faster counts. Each
# figure is the median of R runs.
set -euo pipefail
build=build
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then build="$1"; shift; fi
pieces=() runs=1
while [ $# -gt 0 ]; do
  case "$1" in
    --pieces) pieces+=("$2"); shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    *) echo "contacts_bench.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[ ${#pieces[@]} -gt 0 ] || pieces=(100 1000)
here="$(cd "$(dirname "$0")" && pwd)"
venv="$build/bench-venv"
python="$venv/bin/python"
fracture="$build/cli/fracture"
simulate="$build/cli/simulate"
work="$build/contacts-bench"
mkdir -p "$work"
for tool in "$fracture" "$simulate" "$python"; do
  [ -x "$tool" ] || { echo "contacts_bench.sh: $tool is missing (cmake --build $build --target fracture simulate; run_benchmarks.sh makes the venv)" >&2; exit 2; }
done

# The box: 1 m on each side, from y = 0.5 to 1.5, centred on x = z = 0.
box="$work/box.obj"
cat > "$box" <<'OBJ'
v -0.5 0.5 -0.5
v 0.5 0.5 -0.5
v 0.5 1.5 -0.5
v -0.5 1.5 -0.5
v -0.5 0.5 0.5
v 0.5 0.5 0.5
v 0.5 1.5 0.5
v -0.5 1.5 0.5
f 1 4 3
f 1 3 2
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 4 8 7
f 4 7 3
f 1 5 8
f 1 8 4
f 2 3 7
f 2 7 6
OBJ
sed 's/^frames .*/frames 1/' "$here/contacts_pile.txt" > "$work/contacts_pile_1.txt"

wall() {  # command...: prints its wall time in seconds
  local t0 t1
  t0=$(date +%s.%N)
  "$@"
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

for n in "${pieces[@]}"; do
  parts="$work/box_$n.glb"
  [ -f "$parts" ] || "$fracture" "$box" --voronoi "$n" --seed 1 --density 1000 -o "$parts" -q
  echo "== contacts: $n Voronoi cells of a 1 m box dropped 0.5 m onto a plane, dt 1/240, 240 frames"
  ours=()
  for ((r = 0; r < runs; ++r)); do
    full=$(wall "$simulate" "$parts" "$here/contacts_pile.txt" -o "$work/pile_$n.glb" -q)
    one=$(wall "$simulate" "$parts" "$work/contacts_pile_1.txt" -o "$work/pile_${n}_1.glb" -q)
    ours+=("$(echo "($full - $one) * 1000 / 240" | bc -l)")
    printf '  ours run %d: %.2f s for 240 frames, %.2f s for 1 frame: %.1f ms a frame\n' $((r + 1)) "$full" "$one" "${ours[-1]}"
  done
  ours_ms=$(printf '%s\n' "${ours[@]}" | median)
  # The at-rest check reads the last two frames of the track (one more run, not timed).
  "$simulate" "$parts" "$here/contacts_pile.txt" -o "$work/pile_$n.glb" --track "$work/pile_$n.csv" -q
  "$python" "$here/pybullet_pile.py" --track-rest "$work/pile_$n.csv" --fps 60
  # pybullet twice: with Bullet's 0.02-unit contact breaking threshold (our contact
  # distances) and with ours as its padding (fewer pairs; its contacts then start
  # nearer). The peer's figure is the faster of the two.
  peer_ms=
  for padding in "" --padded-as-ours; do
    peer=()
    for ((r = 0; r < runs; ++r)); do
      out=$("$python" "$here/pybullet_pile.py" "$parts" --frames 240 --substeps 4 --sleeping $padding 2>&1 | grep -v '^pybullet build time')
      printf '%s\n' "${padding:+  (--padded-as-ours) }$out"
      line=$(printf '%s\n' "$out" | grep '^pybullet ms/frame')
      peer+=("${line##* }")
    done
    ms=$(printf '%s\n' "${peer[@]}" | median)
    if [ -z "$peer_ms" ] || [ "$(echo "$ms < $peer_ms" | bc -l)" = 1 ]; then peer_ms=$ms; fi
  done
  printf '  %d pieces: ours %.1f ms a frame, pybullet %.1f ms a frame, ratio %.2f (target <= 0.5)\n' \
    "$n" "$ours_ms" "$peer_ms" "$(echo "$ours_ms / $peer_ms" | bc -l)"
  if [ "$n" = 1000 ]; then
    # Ours only (pybullet has no glue): the same cells glued, a blast breaking them.
    echo "== contacts: the 1000 cells glued (contacts_glued.txt), dropped, then blasted at 1 s"
    sed 's/^frames .*/frames 1/' "$here/contacts_glued.txt" > "$work/contacts_glued_1.txt"
    full=$(wall "$simulate" "$parts" "$here/contacts_glued.txt" -o "$work/glued_$n.glb" -q)
    one=$(wall "$simulate" "$parts" "$work/contacts_glued_1.txt" -o "$work/glued_${n}_1.glb" -q)
    printf '  ours, glued: %.1f ms a frame\n' "$(echo "($full - $one) * 1000 / 240" | bc -l)"
  fi
done
