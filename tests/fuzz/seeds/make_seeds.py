#!/usr/bin/env python3
"""Writes the committed seed inputs of the mesh targets: one tetrahedron in every
format and variant the readers take (ASCII and binary, side files, data URIs).
make_seeds.py BUILD_DIR also writes the parts, animation and EXR seeds with the
release tools. Run from anywhere; files land beside this script."""
import base64
import json
import pathlib
import struct
import subprocess
import sys

here = pathlib.Path(__file__).resolve().parent
root = here.parent.parent.parent
MARKER = b"\n#shardkit-fuzz-side-file\n"
P = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
T = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def write(target, name, data):
    (here / target).mkdir(exist_ok=True)
    (here / target / name).write_bytes(data if isinstance(data, bytes) else data.encode())


obj = "mtllib fuzz.mtl\n" + "".join(f"v {x} {y} {z}\n" for x, y, z in P)
obj += "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nusemtl red\ng tet\n"
obj += "".join(f"f {a+1}/1/1 {b+1}/2/1 {c+1}/3/1\n" for a, b, c in T[:2])
obj += "usemtl blue\n" + "".join(f"f {a+1}//1 {b+1}//1 {c+1}//1\n" for a, b, c in T[2:])
mtl = "newmtl red\nKd 1 0 0\nd 0.5\nPr 0.3\nPm 0.1\nmap_Kd tex.png\nnewmtl blue\nKd 0 0 1\n"
write("obj", "tet_with_mtl.obj", obj.encode() + MARKER + mtl.encode())

header = "ply\nformat {}\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n" \
         "property float nx\nproperty float ny\nproperty float nz\nproperty float u\nproperty float v\n" \
         "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
ascii_body = "".join(f"{x} {y} {z} 0 0 1 {x} {y}\n" for x, y, z in P) + "".join(f"3 {a} {b} {c}\n" for a, b, c in T)
write("ply", "tet_ascii.ply", header.format("ascii 1.0") + ascii_body)
binary = b"".join(struct.pack("<8f", x, y, z, 0, 0, 1, x, y) for x, y, z in P)
binary += b"".join(struct.pack("<B3i", 3, a, b, c) for a, b, c in T)
write("ply", "tet_binary.ply", header.format("binary_little_endian 1.0").encode() + binary)

stl = "solid tet\n" + "".join(
    "facet normal 0 0 0\nouter loop\n" + "".join(f"vertex {P[i][0]} {P[i][1]} {P[i][2]}\n" for i in t) +
    "endloop\nendfacet\n" for t in T) + "endsolid tet\n"
write("stl", "tet_ascii.stl", stl)
write("stl", "tet_binary.stl", b"\0" * 80 + struct.pack("<I", 4) + b"".join(
    struct.pack("<12fH", 0, 0, 0, *P[t[0]], *P[t[1]], *P[t[2]], 0) for t in T))

write("off", "tet.off", "OFF\n4 4 6\n" + "".join(f"{x} {y} {z}\n" for x, y, z in P) +
      "".join(f"3 {a} {b} {c}\n" for a, b, c in T))

write("points", "tet_corners.txt", "# the tetrahedron's corners\n" + "".join(f"{x} {y} {z}\n" for x, y, z in P))
write("points", "tet_corners.ply", "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n" + "".join(f"{x} {y} {z}\n" for x, y, z in P))


def gltf_document(uri):
    positions = b"".join(struct.pack("<3f", *p) for p in P)
    indices = b"".join(struct.pack("<3H", *t) for t in T)
    blob = positions + indices
    doc = {
        "asset": {"version": "2.0"},
        "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "tet", "mesh": 0, "translation": [1, 2, 3], "scale": [2, 2, 2]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
        "materials": [{"name": "stone", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.5, 0.5, 1]}}],
        "buffers": [{"byteLength": len(blob)}],
        "bufferViews": [{"buffer": 0, "byteLength": len(positions), "target": 34962},
                        {"buffer": 0, "byteOffset": len(positions), "byteLength": len(indices), "target": 34963}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 1]},
                      {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"}],
    }
    if uri:
        doc["buffers"][0]["uri"] = uri
    return doc, blob


doc, blob = gltf_document("fuzz.bin")
write("gltf", "tet_external.gltf", json.dumps(doc).encode() + MARKER + blob)
doc, blob = gltf_document("data:application/octet-stream;base64," + base64.b64encode(blob).decode())
write("gltf", "tet_data_uri.gltf", json.dumps(doc))
doc, blob = gltf_document(None)
text = json.dumps(doc).encode()
text += b" " * (-len(text) % 4)
blob += b"\0" * (-len(blob) % 4)
write("glb", "tet.glb", struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text) + 8 + len(blob)) +
      struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(blob), b"BIN\0") + blob)

if len(sys.argv) > 1:
    build = pathlib.Path(sys.argv[1]).resolve() / "cli"
    work = here / "_work"
    work.mkdir(exist_ok=True)
    (work / "tet.obj").write_text("".join(f"v {x} {y} {z}\n" for x, y, z in P) +
                                  "".join(f"f {a+1} {b+1} {c+1}\n" for a, b, c in T))
    subprocess.run([build / "fracture", work / "tet.obj", "-o", here / "parts" / "tet_parts.glb", "-q",
                    "--plane", "1,0,0,-0.2", "--plane", "0,1,0,-0.3"], check=True)
    subprocess.run([build / "fracture", work / "tet.obj", "-o", here / "parts" / "tet_levels.glb", "-q",
                    "--levels", "2", "--level-counts", "2,2"], check=True)
    subprocess.run([build / "simulate", here / "parts" / "tet_parts.glb", root / "examples" / "scripts" /
                    "blast.txt", "-o", work / "anim.glb", "-q"], check=True)
    subprocess.run([build / "render", work / "anim.glb", "-o", here / "exr" / "tet_frame.exr", "--frames", "20",
                    "--size", "24x16", "--samples", "1", "-q"], check=True)
    (here / "animation").mkdir(exist_ok=True)
    (work / "anim.glb").rename(here / "animation" / "tet_blast.glb")
    for f in work.iterdir():
        f.unlink()
    work.rmdir()
