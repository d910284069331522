#!/usr/bin/env python3
"""The peer for render_bench: one pyrender frame of the same scene, same camera, same size.

Usage: pyrender_frame.py DIR/NAME.glb [--runs N] [--size WxH]
Reads the GLB render_bench --write wrote and its camera (DIR/NAME.camera), loads it
with trimesh into a pyrender scene with one directional light at the camera, and
prints the median time of N OffscreenRenderer.render() calls after one warm-up frame.

pyrender's offscreen path draws into a 4x multisampled framebuffer (fixed: it has no
setting for the sample count), blits it to a single-sample one and reads back 8-bit
RGB and float depth, which it linearises with numpy. On OSMesa, which has no
framebuffer objects, it draws into the OSMesa buffer at one sample instead. That is its fastest path: there
is no way to skip the depth read or the linearisation.

The platform is PYOPENGL_PLATFORM: egl (the default here, headless) or osmesa.
"""
import argparse
import os
import statistics
import sys
import time

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")

import numpy as np  # noqa: E402
import pyrender  # noqa: E402
import trimesh  # noqa: E402


def look_at(eye, target, up):
    """The camera-to-world pose of a camera at eye looking at target (OpenGL: -z forward)."""
    forward = target - eye
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    true_up = np.cross(right, forward)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = right, true_up, -forward, eye
    return pose


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scene")
    ap.add_argument("--runs", type=int, default=15)
    ap.add_argument("--size", default="1920x1080")
    args = ap.parse_args()
    width, height = (int(x) for x in args.size.split("x"))
    values = [float(x) for x in open(os.path.splitext(args.scene)[0] + ".camera").read().split()]
    eye, target, up = (np.array(values[i : i + 3]) for i in (0, 3, 6))
    yfov, znear, zfar = values[9:12]

    loaded = trimesh.load(args.scene, force="scene")
    scene = pyrender.Scene.from_trimesh_scene(loaded, bg_color=[0, 0, 0, 0])
    triangles = sum(len(g.faces) for g in loaded.geometry.values())
    pose = look_at(eye, target, up)
    scene.add(pyrender.PerspectiveCamera(yfov=yfov, znear=znear, zfar=zfar or None, aspectRatio=width / height), pose=pose)
    scene.add(pyrender.DirectionalLight(intensity=3.0), pose=pose)
    renderer = pyrender.OffscreenRenderer(width, height)
    renderer.render(scene)  # warm-up: uploads the meshes, compiles the shaders
    # OSMesa has no framebuffer objects, so pyrender draws there at one sample.
    samples = "1 sample" if os.environ["PYOPENGL_PLATFORM"] == "osmesa" else "4x MSAA"
    times = []
    for _ in range(args.runs):
        start = time.perf_counter()
        color, depth = renderer.render(scene)
        times.append((time.perf_counter() - start) * 1000)
    renderer.delete()
    covered = float((depth > 0).mean())
    print(f"pyrender {pyrender.__version__} ({os.environ['PYOPENGL_PLATFORM']}): {os.path.basename(args.scene)}: "
          f"{len(loaded.geometry)} meshes, {triangles} triangles, {width}x{height}, {samples}, {covered:.0%} of pixels covered")
    print(f"  render frame (draw, resolve, read back RGB + depth) median of {args.runs}: {statistics.median(times):.1f} ms")


if __name__ == "__main__":
    sys.exit(main())
