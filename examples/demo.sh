#!/usr/bin/env bash
# The default demo: the seed's shot (examples/Makefile, examples/shot/README.md).
# Ships from a level file, each broken into glued Voronoi pieces, fly over fault-line
# terrain; each is hit, bursts into pieces that trail smoke and land, seen by the
# script's camera. Says what came out and where.
# Usage: examples/demo.sh [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$(cd "${1:-build}" && pwd)"
out="$(pwd)/out/shot"

started=$SECONDS
make --no-print-directory -C "$here" -j"$(nproc)" BUILD="$build" OUT="$out" > /dev/null
took=$((SECONDS - started))

ships=$(grep -c "waits at" "$out/shot.txt")
pieces=$(awk -F, 'NR > 1 && $1 == 0' "$out/shot_track.csv" | wc -l)
frames=$(ls "$out"/frames/*.exr | wc -l)
echo "shot: $ships ships of $here/shot/levels.txt in $pieces glued Voronoi pieces over fault-line terrain ($took s)"
echo "  level_to_shot: $out/fleet.glb (the ships), $out/seeds.txt (their Voronoi seeds)"
echo "  script: $out/shot.txt (flight, hits, smoke, camera 'game'; a simulate script to read and edit)"
echo "  terrain: $out/terrain.glb (3 boards of 65 x 65 points, 800 faults each)"
echo "  fracture: $out/parts.glb (one node per piece, caps in material \"interior\")"
echo "  simulate: $out/shot.glb (baked animation, terrain, smoke, camera), track $out/shot_track.csv"
echo "  render: $frames frames, every 3rd, 640x360, EXR (beauty, Z, N, id) with PNG previews:"
echo "    $out/frames/0000.exr ... 0147.exr"
echo "  contact sheet: $out/contact_sheet.png"
