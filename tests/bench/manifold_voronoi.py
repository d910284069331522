"""The peer of `fracture --points`: manifold3d builds the same Voronoi cells and
intersects each with the mesh, as a Voronoi fracture written on manifold3d would.

    manifold_voronoi.py MESH --seeds N [--write-points FILE] [--runs R] [--cells hull|trim]

Seeds are N points uniform in the mesh's bounding box from numpy's default_rng(1)
(written to FILE for `fracture --points`). Each cell is the convex hull of its Voronoi
vertices (`--cells hull`: scipy's half-space intersection of the bisectors with its
Delaunay neighbours and the box, then Manifold.hull_points) or the box trimmed by
those bisectors (`--cells trim`: Manifold.trim_by_plane). Timed: building every cell
and intersecting it with the mesh (`mesh ^ cell`), after the mesh is loaded. Prints
the median of R runs, the non-empty pieces and their volume sum against the mesh's.
"""
import argparse
import pathlib
import statistics
import sys
import time

import manifold3d
import numpy as np
import scipy.spatial
import trimesh

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from trimesh_slice import load_tristrip_ply  # noqa: E402  (igea stores triangle strips)


def load(path):
    if path.endswith(".ply") and b"tristrips" in open(path, "rb").read(400):
        mesh = load_tristrip_ply(path)
    else:
        mesh = trimesh.load(path, force="mesh", process=False)
    mesh.merge_vertices()
    solid = manifold3d.Manifold(manifold3d.Mesh(vert_properties=np.asarray(mesh.vertices, dtype=np.float32),
                                                tri_verts=np.asarray(mesh.faces, dtype=np.uint32)))
    if solid.status() != manifold3d.Error.NoError:
        raise SystemExit(f"manifold3d refuses {path}: {solid.status()}")
    return mesh, solid


def neighbours(seeds):
    tri = scipy.spatial.Delaunay(seeds)
    indptr, indices = tri.vertex_neighbor_vertices
    return [indices[indptr[i]:indptr[i + 1]] for i in range(len(seeds))]


def bisector(si, sj):
    """Unit normal n and offset d with n.x >= d on si's side."""
    n = si - sj
    length = np.linalg.norm(n)
    return n / length, (si @ si - sj @ sj) / 2 / length


def cell_by_trim(box, seeds, i, nbrs):
    cell = box
    for j in nbrs:
        n, d = bisector(seeds[i], seeds[j])
        cell = cell.trim_by_plane(tuple(n), float(d))
    return cell


def cell_by_hull(lo, hi, seeds, i, nbrs):
    rows = []
    for j in nbrs:  # scipy wants A.x + b <= 0
        n, d = bisector(seeds[i], seeds[j])
        rows.append(np.append(-n, d))
    for k in range(3):
        e = np.zeros(3)
        e[k] = 1
        rows.append(np.append(e, -hi[k]))
        rows.append(np.append(-e, lo[k]))
    hs = scipy.spatial.HalfspaceIntersection(np.array(rows), seeds[i])
    return manifold3d.Manifold.hull_points(hs.intersections)


def fracture(solid, seeds, nbrs, lo, hi, cells):
    box = manifold3d.Manifold.cube(tuple(hi - lo)).translate(tuple(lo))
    pieces = []
    for i in range(len(seeds)):
        cell = cell_by_trim(box, seeds, i, nbrs[i]) if cells == "trim" else cell_by_hull(lo, hi, seeds, i, nbrs[i])
        piece = solid ^ cell
        if not piece.is_empty():
            pieces.append(piece)
    return pieces


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mesh")
    ap.add_argument("--seeds", type=int, default=200)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--write-points")
    ap.add_argument("--cells", choices=("hull", "trim"), default="hull")
    args = ap.parse_args()
    mesh, solid = load(args.mesh)
    lo, hi = mesh.bounds[0].astype(float), mesh.bounds[1].astype(float)
    seeds = np.random.default_rng(1).uniform(lo, hi, (args.seeds, 3))
    if args.write_points:
        with open(args.write_points, "w") as f:
            f.write("# %d seeds uniform in the bounding box, numpy default_rng(1)\n" % args.seeds)
            for s in seeds:
                f.write("%r %r %r\n" % tuple(float(v) for v in s))
    # Slightly larger than the mesh, so no cell face coincides with a mesh face.
    pad = 1e-3 * (hi - lo)
    lo, hi = lo - pad, hi + pad
    times, pieces = [], []
    for _ in range(args.runs):
        start = time.perf_counter()
        nbrs = neighbours(seeds)
        pieces = fracture(solid, seeds, nbrs, lo, hi, args.cells)
        times.append(time.perf_counter() - start)
    volume = sum(p.volume() for p in pieces)
    parts = sum(len(p.decompose()) for p in pieces)
    print(f"manifold3d {manifold3d.__version__ if hasattr(manifold3d, '__version__') else ''} ({args.cells} cells): "
          f"{len(mesh.faces)} triangles, {args.seeds} seeds -> {len(pieces)} cells, {parts} parts, volume sum "
          f"{volume:.9g} of {solid.volume():.9g}")
    print(f"median of {args.runs} runs: {statistics.median(times) * 1000:.1f} ms")


main()
