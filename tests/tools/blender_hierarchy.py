"""Imports a fracture GLB in Blender and checks its part hierarchy.

Run as: blender -b --factory-startup --python blender_hierarchy.py -- PARTS.glb
For every part node: its Blender parent is the node its extras.parent names (none
for -1), and its world location is its extras.centre_of_mass within 1e-4. Prints
one line per mismatch and "checked N parts (L leaves with meshes), M mismatches";
exits 1 when M > 0 or nothing was checked.
"""
import sys

import numpy

numpy.bool = bool  # Blender 3.4's glTF importer uses numpy.bool, gone from numpy 1.24
import bpy  # noqa: E402

TOLERANCE = 1e-4


def main():
    glb = sys.argv[sys.argv.index("--") + 1]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=glb)
    parts = {o.name: o for o in bpy.data.objects if "centre_of_mass" in o.keys()}
    names = sorted(parts)
    mismatches, leaves = 0, 0
    for name in names:
        o = parts[name]
        parent = int(o["parent"])
        want = None if parent < 0 else names[parent]
        got = o.parent.name if o.parent is not None and o.parent.name in parts else None
        if got != want:
            print(f"{name}: parent {got}, extras say {want}")
            mismatches += 1
        com = [float(v) for v in o["centre_of_mass"]]
        world = o.matrix_world.translation
        # Blender's importer turns glTF's +Y up into +Z up: (x, y, z) -> (x, -z, y).
        expected = (com[0], -com[2], com[1])
        if max(abs(world[k] - expected[k]) for k in range(3)) > TOLERANCE:
            print(f"{name}: world {tuple(world)}, extras say {expected}")
            mismatches += 1
        leaves += o.type == "MESH"
    print(f"checked {len(names)} parts ({leaves} leaves with meshes), {mismatches} mismatches")
    sys.exit(1 if mismatches or not names else 0)


main()
