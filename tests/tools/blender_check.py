"""Imports a GLB in Blender and compares part world transforms with a track file.

Run as: blender -b --factory-startup --python blender_check.py -- OUT.glb TRACK.csv FPS FRAME [FRAME ...]
Prints one line per compared (frame, node) that differs by more than 1e-4, each
camera's position at each frame ("camera NAME frame F: x y z", glTF axes), each
scenery mesh, and a summary "compared N transforms, M mismatches"; exits 1 when M > 0
or nothing was compared, 0 otherwise.
"""
import csv
import sys

import numpy

numpy.bool = bool  # Blender 3.4's glTF importer uses numpy.bool, gone from numpy 1.24
import bpy  # noqa: E402
import mathutils  # noqa: E402

TOLERANCE = 1e-4


def main():
    args = sys.argv[sys.argv.index("--") + 1:]
    glb, track, fps, frames = args[0], args[1], float(args[2]), [int(f) for f in args[3:]]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    # Keyframes land on whole frames only if the scene runs at the file's rate.
    bpy.context.scene.render.fps = int(round(fps))
    bpy.context.scene.render.fps_base = bpy.context.scene.render.fps / fps
    bpy.ops.import_scene.gltf(filepath=glb)
    expected = {}
    with open(track, newline="") as f:
        for row in csv.DictReader(f):
            if int(row["frame"]) in frames:
                expected[(int(row["frame"]), row["node"])] = row
    # glTF is y-up, Blender z-up: Blender = C * glTF * C^-1.
    c = mathutils.Matrix(((1, 0, 0, 0), (0, 0, -1, 0), (0, 1, 0, 0), (0, 0, 0, 1)))
    compared = mismatches = 0
    for frame in frames:
        # The importer keys time t at Blender frame t * fps (measured: t = 0 is frame 0).
        bpy.context.scene.frame_set(frame)
        for (f, node), row in sorted(expected.items()):
            if f != frame or node not in bpy.data.objects:
                continue
            m = c.inverted() @ bpy.data.objects[node].matrix_world @ c
            t = m.to_translation()
            q = m.to_quaternion()
            want_t = mathutils.Vector((float(row["tx"]), float(row["ty"]), float(row["tz"])))
            want_q = mathutils.Quaternion((float(row["qw"]), float(row["qx"]), float(row["qy"]), float(row["qz"])))
            dt = (t - want_t).length
            dq = min((q - want_q).magnitude, (q + want_q).magnitude)
            compared += 1
            if dt > TOLERANCE or dq > TOLERANCE:
                mismatches += 1
                print(f"MISMATCH frame {frame} {node}: translation off by {dt:.3g}, rotation by {dq:.3g}")
    # Cameras (a script's `camera`), where they are at each frame, back in glTF's axes.
    for obj in sorted(bpy.data.objects, key=lambda o: o.name):
        if obj.type != "CAMERA":
            continue
        for frame in frames:
            bpy.context.scene.frame_set(frame)
            t = (c.inverted() @ obj.matrix_world @ c).to_translation()
            print(f"camera {obj.name} frame {frame}: {t.x:.4f} {t.y:.4f} {t.z:.4f}")
    # Static scenery (simulate's scenery files and Bounce domains) comes in as meshes.
    for obj in sorted(bpy.data.objects, key=lambda o: o.name):
        if obj.type == "MESH" and (obj.name.startswith("collider_") or obj.name.startswith("scenery_")):
            print(f"scenery {obj.name}: {len(obj.data.vertices)} vertices")
    print(f"compared {compared} transforms, {mismatches} mismatches")
    sys.exit(0 if compared > 0 and mismatches == 0 else 1)


main()
