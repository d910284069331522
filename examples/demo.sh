#!/usr/bin/env bash
# The default demo: break the bundled ring with three planes, throw the parts with a
# blast that trails smoke; then the shot so far (examples/Makefile): the ring in glued
# pieces over the seed's terrain. Says what came out.
# Usage: examples/demo.sh [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-build}"
fracture="$build/cli/fracture"
simulate="$build/cli/simulate"
out="out/demo"
mkdir -p "$out"

# z = 0.1 cuts across the tube (annulus caps with a hole), x = 0.3 and y = -0.2 cut
# through the ring's sides, so the parts are separate arcs, not halves.
"$fracture" "$here/data/ring.obj" -o "$out/ring_parts.glb" --report "$out/ring_report.json" \
  --plane 0,0,1,-0.1 --plane 1,0,0,-0.3 --plane 0,1,0,0.2 --density 2.4

node -e '
const r = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
const closed = r.parts.filter((p) => p.closed).length;
console.log(`fracture: ${r.input}: ${r.mesh.triangles} triangles -> ${r.part_count} parts, ${closed} of them closed`);
console.log(`  output: ${process.argv[2]} (one node per part, caps in material "interior")`);
console.log(`  report: ${process.argv[1]}`);
console.log(`  volume: input ${r.input_volume.toFixed(6)}, parts ${r.part_volume_sum.toFixed(6)}, relative error ${r.volume_error.toExponential(2)}`);
for (const p of r.parts)
  console.log(`  ${p.name}: volume ${p.volume.toFixed(5)}, mass ${p.mass.toFixed(5)}, ${p.triangles} triangles, ${p.cap_count} caps, closed ${p.closed}`);
' "$out/ring_report.json" "$out/ring_parts.glb"

"$simulate" "$out/ring_parts.glb" "$here/scripts/smoke_trails.txt" -o "$out/ring_blast.glb" \
  --track "$out/ring_blast_track.csv" --particle-track "$out/ring_smoke.csv" --key-tolerance 1e-5
node -e '
const fs = require("fs");
const rows = fs.readFileSync(process.argv[1], "utf8").trim().split("\n").slice(1);
const frames = new Set(rows.map((r) => r.split(",")[0])).size;
const smoke = fs.readFileSync(process.argv[2], "utf8").trim().split("\n").length - 1;
console.log(`simulate: ${process.argv[3]}: ${frames} frames of ${rows.length / frames} parts thrown by a blast, with smoke`);
console.log(`  baked animation: ${process.argv[4]} (animation "simulate", smoke in the SHARDKIT_particles extension)`);
console.log(`  part track: ${process.argv[1]}`);
console.log(`  smoke track: ${process.argv[2]} (${smoke} particle rows)`);
' "$out/ring_blast_track.csv" "$out/ring_smoke.csv" "$here/scripts/smoke_trails.txt" "$out/ring_blast.glb"

# Every 10th frame of the blast as EXR (colour, depth, normals, part ids) with an
# sRGB PNG preview beside each, small enough to keep `make demo` quick. The camera is
# fixed, closer than the automatic one, which frames every part over the whole
# flight, far-flung ones included.
render="$build/cli/render"
mkdir -p "$out/frames"
"$render" "$out/ring_blast.glb" -o "$out/frames/ring_blast_%04d.exr" --frames 0-119:10 --size 640x360 --png \
  --eye 10,6,14 --target 0,-1,0 --contact-sheet "$out/contact_sheet.png" -q
echo "render: $out/ring_blast.glb: frames 0-110, every 10th, at 640x360, 4x MSAA (software OpenGL)"
echo "  contact sheet of the 12 frames: $out/contact_sheet.png"
echo "  EXR frames (R,G,B,A, Z, N.X,N.Y,N.Z, id): $out/frames/ring_blast_0000.exr ... ring_blast_0110.exr"
echo "  PNG previews: $out/frames/ring_blast_0000.png ... ring_blast_0110.png"

# The shot so far (examples/Makefile): the ring, broken into 24 glued pieces, falls on
# the seed's fault-line terrain, a blast breaks it, a camera from the script follows.
make --no-print-directory -C "$here" -j2 BUILD="$(cd "$build" && pwd)" OUT="$(pwd)/out/shot" > /dev/null
echo "shot: out/shot/shot.glb: the ring in 24 glued Voronoi pieces over fault-line terrain, 3 s, camera 'follow'"
echo "  terrain: out/shot/terrain.glb (65 x 65 points, 800 faults); script: out/shot/shot.txt"
echo "  frames: out/shot/frames/0000.exr ... 0087.exr (every 3rd, 640x360, with PNG previews)"
echo "  contact sheet: out/shot/contact_sheet.png"
