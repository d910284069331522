#!/usr/bin/env bash
# Renders the golden images tests/pipeline/render_cli_test.cpp compares against.
# Run it only when a change to the renderer is meant to change pictures, look at
# the PNG previews it leaves in BUILD_DIR/goldens-work, and commit the EXRs.
# Usage: tests/goldens/make_goldens.sh [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
examples="$here/../../examples"
build="${1:-build}"
work="$build/goldens-work"
mkdir -p "$work"

# The inputs the tests make too: the demo ring cut by the demo's three planes, and
# those parts thrown by the smoke-trails blast.
"$build/cli/fracture" "$examples/data/ring.obj" -o "$work/ring_parts.glb" \
  --plane 0,0,1,-0.1 --plane 1,0,0,-0.3 --plane 0,1,0,0.2 -q
"$build/cli/simulate" "$work/ring_parts.glb" "$examples/scripts/smoke_trails.txt" -o "$work/ring_blast.glb" -q

# 160x90, 4 samples. The parts at rest from the automatic camera; frame 20 of the
# blast (parts in flight, smoke) from a fixed camera near enough to see them.
"$build/cli/render" "$work/ring_parts.glb" -o "$work/ring_parts_160x90.exr" --size 160x90 --samples 4 --png -q
"$build/cli/render" "$work/ring_blast.glb" -o "$work/ring_blast_%04d_160x90.exr" --frames 20 --size 160x90 \
  --samples 4 --eye 3,2.5,5 --target 0,0,0 --fov 40 --png -q
cp "$work/ring_parts_160x90.exr" "$work/ring_blast_0020_160x90.exr" "$here/"
echo "goldens written to $here; previews: $work/ring_parts_160x90.png $work/ring_blast_0020_160x90.png"
