#!/usr/bin/env python3
"""Seed corpora for the fuzz targets: make_corpus.py BUILD_DIR OUT_DIR.

OUT_DIR/<target>/ gets the repository's own inputs, every mesh in ../shared/data/meshes
of the target's format (when that folder exists), and outputs of the release build's
tools (parts, animated GLBs, EXR frames). Files over 256 KiB are left out: libFuzzer's
speed falls with input size and the large meshes add no new structure. Side files
are joined to their main file with the marker fuzz_target.h names, and the reference
renamed to the name the target writes them under.
"""
import hashlib
import pathlib
import re
import shutil
import subprocess
import sys

MARKER = b"\n#shardkit-fuzz-side-file\n"
LIMIT = 256 * 1024
here = pathlib.Path(__file__).resolve().parent
root = here.parent.parent
shared = root.parent / "shared" / "data" / "meshes"


def add(out, target, data):
    if len(data) > LIMIT:
        return
    folder = out / target
    folder.mkdir(parents=True, exist_ok=True)
    (folder / hashlib.sha1(data).hexdigest()).write_bytes(data)


def meshes(ext):
    found = sorted(p for p in (root / "examples").rglob("*." + ext))
    if shared.is_dir():
        found += sorted(p for p in shared.rglob("*") if p.suffix.lower() == "." + ext)
    return found


def obj_with_mtl(path):
    data = path.read_bytes()
    match = re.search(rb"^mtllib[ \t]+(\S+)", data, re.M)
    if not match or not (path.parent / match.group(1).decode(errors="replace")).is_file():
        return data
    mtl = (path.parent / match.group(1).decode()).read_bytes()
    return data[: match.start(1)] + b"fuzz.mtl" + data[match.end(1):] + MARKER + mtl


def gltf_with_bin(path):
    data = path.read_bytes()
    match = re.search(rb'"uri"\s*:\s*"([^"]+\.bin)"', data)
    if not match or not (path.parent / match.group(1).decode(errors="replace")).is_file():
        return data
    binary = (path.parent / match.group(1).decode()).read_bytes()
    return data[: match.start(1)] + b"fuzz.bin" + data[match.end(1):] + MARKER + binary


def tool_outputs(build, out, work):
    fracture, simulate, render = (build / "cli" / t for t in ("fracture", "simulate", "render"))
    if not fracture.exists():
        print("make_corpus: no tools in", build, "(build first); parts/animation/exr seeds from the repository only")
        return
    ring = root / "examples" / "data" / "ring.obj"
    runs = [("ring2", ["--plane", "0,0,1,-0.1"]), ("ring4", ["--plane", "0,0,1,-0.1", "--plane", "1,0,0,-0.3"])]
    for name, planes in runs:
        parts = work / f"{name}.glb"
        subprocess.run([fracture, ring, "-o", parts, "-q", *planes], check=True)
        add(out, "parts", parts.read_bytes())
        for script in sorted((root / "examples" / "scripts").glob("*.txt")):
            animated = work / f"{name}_{script.stem}.glb"
            done = subprocess.run([simulate, parts, script, "-o", animated, "-q"])
            if done.returncode == 0:
                add(out, "animation", animated.read_bytes())
    frame = work / "frame.exr"
    subprocess.run([render, work / "ring4_blast.glb", "-o", frame, "--frames", "5", "--size", "32x18", "-q",
                    "--samples", "1"], check=True)
    add(out, "exr", frame.read_bytes())


def main():
    build, out = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
    shutil.rmtree(out, ignore_errors=True)
    for ext in ("ply", "stl", "off", "glb", "drc"):
        for path in meshes(ext):
            add(out, ext, path.read_bytes())
    for path in meshes("ply"):
        if path.stat().st_size < 262144:
            add(out, "points", path.read_bytes())  # a mesh's PLY is a point cloud with faces
    for path in meshes("obj"):
        add(out, "obj", obj_with_mtl(path))
    for path in meshes("gltf"):
        add(out, "gltf", gltf_with_bin(path))
        add(out, "parts", gltf_with_bin(path))      # foreign glTF: the parts reader's errors
        add(out, "animation", gltf_with_bin(path))
    for path in meshes("glb"):
        add(out, "parts", path.read_bytes())
        add(out, "animation", path.read_bytes())
    for script in sorted((root / "examples" / "scripts").glob("*.txt")):
        add(out, "script", script.read_bytes())
    for exr in sorted((root / "tests" / "goldens").glob("*.exr")):
        add(out, "exr", exr.read_bytes())
    for target in ("obj", "ply", "stl", "off", "gltf", "glb", "drc", "parts", "animation", "script", "exr", "points"):
        seeds = here / "seeds" / target
        if seeds.is_dir():
            for seed in sorted(seeds.iterdir()):
                add(out, target, seed.read_bytes())
    work = out / "_work"
    work.mkdir(parents=True, exist_ok=True)
    tool_outputs(build, out, work)
    shutil.rmtree(work)
    for folder in sorted(out.iterdir()):
        print(f"make_corpus: {folder.name}: {len(list(folder.iterdir()))} seeds")


main()
