#!/usr/bin/env bash
# The shot (examples/Makefile) as Slurm jobs: the terrain and the parts as two jobs,
# the simulation after both, then the frames as a job array, one task a chunk of
# the Makefile's CHUNKS. Each job runs the Makefile's own target, so the recipes live
# in one place. Waits for the frames, and exits non-zero if any job failed.
#
#   examples/slurm/shot.sh OUT [BUILD]      (docs/scale.md)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
out="$(mkdir -p "$1" && cd "$1" && pwd)"
build="$(cd "${2:-$here/../../build}" && pwd)"
mk="make --no-print-directory -C $here/.. OUT=$out BUILD=$build"
chunks="$($mk -s chunk-count)"
terrain=$(sbatch --parsable --job-name=terrain --output="$out/slurm-%x-%j.log" --wrap "$mk $out/terrain.glb")
parts=$(sbatch --parsable --job-name=parts --output="$out/slurm-%x-%j.log" --wrap "$mk $out/parts.glb")
shot=$(sbatch --parsable --job-name=shot --dependency="afterok:$terrain:$parts" --output="$out/slurm-%x-%j.log" \
  --wrap "$mk $out/shot.glb")
sbatch --wait --job-name=frames --dependency="afterok:$shot" --array="0-$((chunks - 1))" \
  --output="$out/slurm-%x-%A_%a.log" --wrap "$mk chunk-\$SLURM_ARRAY_TASK_ID"
