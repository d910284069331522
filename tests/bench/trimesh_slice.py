#!/usr/bin/env python3
"""The peer for fracture_bench: trimesh's slice_plane(cap=True), once per half.

Usage: trimesh_slice.py [MESH] [--plane A,B,C,D] [--runs N]
Without MESH it builds the same 262,144-triangle torus as fracture_bench. Prints the
median time for both halves (each a slice_plane call with cap=True) of N runs.
"""
import argparse
import statistics
import time

import numpy as np
import trimesh


def torus(nu=512, nv=256):
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    u, v = 2 * np.pi * i / nu, 2 * np.pi * j / nv
    r = 1.0 + 0.35 * np.cos(v)
    vertices = np.stack([r * np.cos(u), r * np.sin(u), 0.35 * np.sin(v)], axis=-1).reshape(-1, 3)
    at = lambda a, b: (a % nu) * nv + (b % nv)
    a, b, c, d = at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)
    faces = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    return trimesh.Trimesh(vertices, faces, process=False)


def load_tristrip_ply(path):
    """trimesh reads a PLY whose faces are `element tristrips` as a point cloud; unroll it."""
    with open(path, "rb") as f:
        header = []
        while not header or header[-1] != "end_header":
            header.append(f.readline().decode("ascii").strip())
        vertex_count = next(int(h.split()[2]) for h in header if h.startswith("element vertex"))
        vertices = np.frombuffer(f.read(12 * vertex_count), dtype="<f4").reshape(-1, 3).astype(np.float64)
        f.read(4)  # the one strip list's length
        strip = np.frombuffer(f.read(), dtype="<i4")
    faces = []
    start = 0
    for end in list(np.flatnonzero(strip == -1)) + [len(strip)]:
        s = strip[start:end]
        for k in range(len(s) - 2):
            tri = (s[k], s[k + 1], s[k + 2]) if k % 2 == 0 else (s[k + 1], s[k], s[k + 2])
            if len(set(tri)) == 3:
                faces.append(tri)
        start = end + 1
    return trimesh.Trimesh(vertices, np.array(faces), process=False)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mesh", nargs="?")
    ap.add_argument("--plane", default="0.05,0.02,1,-0.013")
    ap.add_argument("--runs", type=int, default=7)
    args = ap.parse_args()
    a, b, c, d = (float(x) for x in args.plane.split(","))
    if not args.mesh:
        mesh = torus()
    elif b"tristrips" in open(args.mesh, "rb").read(400):
        mesh = load_tristrip_ply(args.mesh)
    else:
        mesh = trimesh.load(args.mesh, force="mesh")
    normal = np.array([a, b, c])
    # A point on the plane a.x + b.y + c.z + d = 0.
    origin = -d * normal / normal.dot(normal)
    times, volumes = [], None
    for _ in range(args.runs):
        start = time.perf_counter()
        above = mesh.slice_plane(origin, normal, cap=True)
        below = mesh.slice_plane(origin, -normal, cap=True)
        times.append((time.perf_counter() - start) * 1000)
        volumes = (above.volume, below.volume, above.is_watertight, below.is_watertight)
    print(f"mesh {args.mesh or 'torus(512x256)'}: {len(mesh.faces)} triangles")
    print(f"trimesh {trimesh.__version__} slice_plane(cap=True) both halves, median of {args.runs} runs: "
          f"{statistics.median(times):.1f} ms")
    print(f"  volumes {volumes[0]:.6f} + {volumes[1]:.6f} = {volumes[0] + volumes[1]:.6f} "
          f"(input {mesh.volume:.6f}); watertight {volumes[2]}, {volumes[3]}")


if __name__ == "__main__":
    main()
