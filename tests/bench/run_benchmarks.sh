#!/usr/bin/env bash
# `make bench`: our figures and the peers' on the same machine, same meshes.
# trimesh, numpy, pyrender and pybullet run in a private virtual environment (build/bench-venv)
# made on first use.
set -euo pipefail
build="${1:-build}"
here="$(cd "$(dirname "$0")" && pwd)"
bench="$build/tests/fracture_bench"
venv="$build/bench-venv"
shared="$here/../../../shared/data/meshes"

# .installed keeps the requirements it was made from, so a changed list reinstalls.
if ! cmp -s "$here/requirements.txt" "$venv/.installed"; then
  python3 -m venv "$venv" && "$venv/bin/pip" install -q -r "$here/requirements.txt" &&
    cp "$here/requirements.txt" "$venv/.installed"
fi

# Our tools keep freed memory for their next phase (cli/common/tool.cpp, mallopt);
# the peer is run both as it comes and with the same allocator settings through glibc's
# tunables, and its faster figure is the one to compare.
same_allocator="glibc.malloc.trim_threshold=1073741824:glibc.malloc.mmap_threshold=33554432:glibc.malloc.top_pad=67108864"
trimesh_slice() {
  "$venv/bin/python" "$here/trimesh_slice.py" "$@"
  echo "  (with our allocator settings:)"
  GLIBC_TUNABLES="$same_allocator" "$venv/bin/python" "$here/trimesh_slice.py" "$@"
}

echo "== one plane through a 262,144-triangle torus, both halves capped"
"$bench" --runs 15
trimesh_slice --runs 15

if [ -f "$shared/common3d/igea.ply" ]; then
  # igea stores triangle strips; trimesh_slice.py unrolls them itself.
  echo "== one plane through igea (268,686 triangles, closed)"
  "$bench" "$shared/common3d/igea.ply" --plane 0.2,1,0.1,0.03 --runs 15
  trimesh_slice "$shared/common3d/igea.ply" --plane 0.2,1,0.1,0.03 --runs 15
fi
if [ -f "$shared/libigl/armadillo.obj" ]; then
  echo "== one plane through the armadillo (86,482 triangles, closed)"
  "$bench" "$shared/libigl/armadillo.obj" --plane 0,1,0,-0.3 --runs 15
  trimesh_slice "$shared/libigl/armadillo.obj" --plane 0,1,0,-0.3 --runs 15
fi

# The same ratio with ours and the peer's alternated, five rounds (plane_ratio.sh).
echo "== plane-mode ratio, alternated: torus, then igea"
"$here/plane_ratio.sh" "$build" --rounds 5
if [ -f "$shared/common3d/igea.ply" ]; then
  "$here/plane_ratio.sh" "$build" "$shared/common3d/igea.ply" --plane 0.2,1,0.1,0.03 --rounds 5
fi

# Voronoi cells: 200 seeds uniform in the bounding box (numpy default_rng(1), written as
# a points file) through a 200k+ mesh and a 3-5k one, ours against manifold3d building
# the same cells and intersecting each with the mesh; then 1000 seeds per core count.
voronoi() {  # MESH LABEL SEEDS
  local points="$build/bench-seeds-$2-$3.txt"
  echo "== $3 seeds (uniform in the bounding box, numpy default_rng(1)) through $2"
  "$venv/bin/python" "$here/manifold_voronoi.py" "$1" --seeds "$3" --write-points "$points" --runs 3 --cells hull
  "$venv/bin/python" "$here/manifold_voronoi.py" "$1" --seeds "$3" --runs 3 --cells trim
  "$bench" "$1" --points "$points" --runs 7
}
if [ -f "$shared/common3d/igea.ply" ]; then
  voronoi "$shared/common3d/igea.ply" igea 200
fi
if [ -f "$shared/bunny_npm/bunny.obj" ]; then
  voronoi "$shared/bunny_npm/bunny.obj" bunny 200
fi
if [ -f "$shared/common3d/igea.ply" ]; then
  echo "== 1000 seeds through igea, by thread count"
  "$venv/bin/python" "$here/manifold_voronoi.py" "$shared/common3d/igea.ply" --seeds 1000 \
    --write-points "$build/bench-seeds-igea-1000.txt" --runs 1 --cells trim
  for t in 1 2; do "$bench" "$shared/common3d/igea.ply" --points "$build/bench-seeds-igea-1000.txt" --runs 5 --threads $t; done
fi

# Many parts: 40 planes through nefertiti, the whole command (read, cut, write), as a
# user's wall clock sees it and as the report's timings account for it.
if [ -f "$shared/common3d/nefertiti.obj" ]; then
  echo "== 40 planes through nefertiti: the whole fracture command"
  planes=$(python3 -c "import math; print(' '.join(f'--plane {math.cos(i*0.7):.3f},{math.sin(i*1.3):.3f},{math.cos(i*2.1):.3f},{0.1*math.sin(i*3.7):.3f}' for i in range(1, 41)))")
  # shellcheck disable=SC2086
  for run in 1 2 3; do
    /usr/bin/env time -f "wall %e s" "$build/cli/fracture" "$shared/common3d/nefertiti.obj" -o "$build/bench-nefertiti.glb" \
      $planes --report "$build/bench-nefertiti.json" -q
    python3 -c "import json,sys; r=json.load(open(sys.argv[1])); t=r['timings']; print('parts', r['part_count'], ' '.join(f'{k} {v:.0f}' for k, v in t.items()), 'ms')" "$build/bench-nefertiti.json"
  done
  echo "== encoding and writing those 10,689 parts again (write_bench)"
  "$build/tests/write_bench" "$build/bench-nefertiti.glb" --runs 7 --write "$build/bench-nefertiti-again.glb"
fi

# simulate's particle engine against numpy (same steps, float32 arrays).
particles="$build/tests/particles_bench"
if [ -x "$particles" ]; then
  echo "== simulate: 1,000,000 particles, Gravity + Damping + Bounce(Plane y=0) + Move, dt = 1/60"
  "$particles" --steps 200
  "$venv/bin/python" "$here/numpy_particles.py" --steps 200
else
  echo "== simulate: skipped, $particles is not built (cmake --build $build --target particles_bench)"
fi

# simulate with contacts (issue 11): Voronoi cells of a box dropped on a plane, 100 and
# 1000 pieces, ours against pybullet on the same hulls and settings (contacts_bench.sh).
if [ -x "$build/cli/simulate" ] && [ -x "$build/cli/fracture" ]; then
  "$here/contacts_bench.sh" "$build" --pieces 100 --pieces 1000 --runs 3
else
  echo "== contacts: skipped, $build/cli/simulate or fracture is not built (cmake --build $build --target fracture simulate)"
fi

# render: one 1920x1080 frame, ours and pyrender's on the same scenes and cameras
# (render_bench writes them for the peer): at 4x MSAA against pyrender on EGL, at one
# sample against pyrender on OSMesa (no framebuffer objects there, so no MSAA), each
# peer on its fastest path. Ours is timed with every AOV (P and vectors too) and with
# the EXR written while the next frame renders, as `render` does.
render_bench="$build/tests/render_bench"
osmesa_venv="$build/bench-venv-osmesa"
if [ -x "$render_bench" ]; then
  scenes="$build/render-bench-scenes"
  mkdir -p "$scenes"
  if ! cmp -s "$here/requirements-osmesa.txt" "$osmesa_venv/.installed"; then
    python3 -m venv "$osmesa_venv" && "$osmesa_venv/bin/pip" install -q -r "$here/requirements-osmesa.txt" &&
      "$osmesa_venv/bin/pip" install -q --no-deps pyrender==0.1.45 &&
      cp "$here/requirements-osmesa.txt" "$osmesa_venv/.installed"
  fi
  echo "== render: 1920x1080, 4x MSAA, software OpenGL (llvmpipe)"
  "$render_bench" --runs 15 --write "$scenes"
  "$render_bench" --runs 15 --aov every --write "$scenes"  # leaves its last frame's EXR for exr_bench
  [ -x "$build/tests/exr_bench" ] && "$build/tests/exr_bench" "$scenes/render_bench_torus.exr" --runs 15
  "$render_bench" --runs 15 --aov rgba,z
  for scene in torus shards; do
    PYOPENGL_PLATFORM=egl "$venv/bin/python" "$here/pyrender_frame.py" "$scenes/$scene.glb" --runs 15 ||
      echo "== pyrender (EGL) could not run on $scene (see the error above)"
  done
  echo "== render: 1920x1080, one sample"
  "$render_bench" --runs 15 --samples 1 --aov every
  "$render_bench" --runs 15 --samples 1 --aov every --shading deferred
  for scene in torus shards; do
    PYOPENGL_PLATFORM=osmesa "$osmesa_venv/bin/python" "$here/pyrender_frame.py" "$scenes/$scene.glb" --runs 15 ||
      echo "== pyrender (OSMesa) could not run on $scene (see the error above)"
  done
else
  echo "== render: skipped, $render_bench is not built (cmake --build $build --target render_bench)"
fi
