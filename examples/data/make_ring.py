#!/usr/bin/env python3
"""Writes the demo's bundled model: ring.obj, ring.mtl and ring_checker.png.

A torus (major radius 1, minor radius 0.35, z up) with UVs, smooth normals and two
materials: the outer half of the tube is textured "glaze", the inner half plain
"clay". Run it again to regenerate the files; the output is deterministic.
"""
import math
import struct
import zlib

MAJOR, MINOR = 1.0, 0.35
NU, NV = 64, 24


def write_png(path, width, height, pixel):
    rows = b"".join(b"\x00" + bytes(c for x in range(width) for c in pixel(x, y)) for y in range(height))

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b""))


def main():
    write_png("ring_checker.png", 64, 64,
              lambda x, y: (230, 200, 120) if (x // 8 + y // 8) % 2 == 0 else (70, 110, 160))
    with open("ring.mtl", "w") as f:
        f.write("# Materials of the demo ring\n")
        f.write("newmtl glaze\nKd 1 1 1\nmap_Kd ring_checker.png\n\n")
        f.write("newmtl clay\nKd 0.55 0.42 0.33\n")
    lines = ["# Demo ring for shardkit: a torus with UVs, normals and two materials", "mtllib ring.mtl", "o ring"]
    for i in range(NU):
        u = 2 * math.pi * i / NU
        for j in range(NV):
            v = 2 * math.pi * j / NV
            r = MAJOR + MINOR * math.cos(v)
            lines.append(f"v {r * math.cos(u):.6f} {r * math.sin(u):.6f} {MINOR * math.sin(v):.6f}")
    for i in range(NU):
        u = 2 * math.pi * i / NU
        for j in range(NV):
            v = 2 * math.pi * j / NV
            lines.append(f"vn {math.cos(v) * math.cos(u):.6f} {math.cos(v) * math.sin(u):.6f} {math.sin(v):.6f}")
    for i in range(NU + 1):
        for j in range(NV + 1):
            lines.append(f"vt {4 * i / NU:.6f} {j / NV:.6f}")

    def vid(i, j):
        return (i % NU) * NV + (j % NV) + 1

    def tid(i, j):
        return i * (NV + 1) + j + 1

    for material, band in (("glaze", range(-NV // 4, NV // 4)), ("clay", range(NV // 4, 3 * NV // 4))):
        lines.append(f"usemtl {material}")
        for i in range(NU):
            for jj in band:
                j = jj % NV
                corners = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
                tex = [(i, jj + NV // 4), (i + 1, jj + NV // 4), (i + 1, jj + NV // 4 + 1), (i, jj + NV // 4 + 1)]
                face = " ".join(f"{vid(a, b)}/{tid(c, d)}/{vid(a, b)}" for (a, b), (c, d) in zip(corners, tex))
                lines.append("f " + face)
    with open("ring.obj", "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
