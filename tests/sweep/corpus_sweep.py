#!/usr/bin/env python3
"""Corpus sweep (docs/robustness.md): every mesh in ../shared/data/meshes through the
three tools of one build, normally the ASan + UBSan one.

  corpus_sweep.py BUILD_DIR OUT_DIR [--table]

Per mesh: fracture (a first run with one plane beyond any model gives the input's
bounding box from the report; the second cuts through its centre across x and y),
fracture --voronoi 20 (for a closed mesh every part closed and the volume kept to
1e-9 unless fracture warns that the mesh intersects itself there; the GLB through the
glTF validator when tests/tools has it), simulate
(examples/scripts/blast.txt on the plane parts) and render (frame 30, 160x90, one
sample). Each step must end with exit 0, or with exit 2 and a one-line message naming
its input; exit 1, 3, a signal or any sanitizer report is a failure. Prints one row
per mesh (a Markdown table with --table) and exits 1 when any step failed, 0
when ../shared is absent (it prints that it skipped).
"""
import os
import pathlib
import subprocess
import sys
import json
import time

root = pathlib.Path(__file__).resolve().parent.parent.parent
meshes_dir = root.parent / "shared" / "data" / "meshes"
FORMATS = {".obj", ".ply", ".stl", ".off", ".gltf", ".glb", ".drc"}
SANITIZER_WORDS = ("runtime error:", "AddressSanitizer", "LeakSanitizer", "UndefinedBehaviorSanitizer",
                   "ThreadSanitizer")
# intercept_tls_get_addr=0: as `make sanitize` runs the suite (Makefile, docs/robustness.md).
env = dict(os.environ, ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0",
           UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1")


LSAN_TRACER_FAILED = "LeakSanitizer has encountered a fatal error"
tracer_reruns = 0


def run_once(args):
    done = subprocess.run([str(a) for a in args], capture_output=True, text=True, errors="replace", env=env)
    return done, done.stderr.strip()


def run(args, name):
    """One step: (ok, outcome text)."""
    global tracer_reruns
    done, err = run_once(args)
    # LeakSanitizer's exit-time scan itself can crash ("Tracer caught signal 11",
    # google/sanitizers#1353): that is no finding about the tool, so the step runs once
    # more and the summary counts it. A second crash fails the step.
    if LSAN_TRACER_FAILED in err and "ERROR:" not in err:
        tracer_reruns += 1
        done, err = run_once(args)
    if any(word in err for word in SANITIZER_WORDS):
        return False, "sanitizer report", err
    if done.returncode == 0:
        return True, "ok", err
    lines = [line for line in err.splitlines() if line]
    if done.returncode == 2 and len(lines) >= 1 and name in lines[0]:
        return True, "exit 2: " + lines[0].split(": ", 2)[-1], err  # "TOOL: INPUT: what" -> what
    return False, f"exit {done.returncode}", err


validator = root / "tests" / "tools" / "validate_gltf.mjs"
has_validator = (root / "tests" / "tools" / "node_modules").is_dir()


def cells_step(fracture, mesh, work):
    """fracture --voronoi 20: (ok, outcome, log)."""
    cells, report = work / "cells.glb", work / "cells.json"
    ok, outcome, err = run([fracture, mesh, "-o", cells, "--report", report, "-q", "--voronoi", "20", "--seed", "1"],
                           mesh.name)
    if not ok or outcome != "ok":
        return ok, outcome, err
    r = json.loads(report.read_text())
    open_parts = sum(not p["closed"] for p in r["parts"])
    # A closed mesh gives closed parts and keeps its volume, unless it intersects itself
    # where the cells cut it, which fracture says in a warning.
    said = any("intersects itself" in w for w in r["warnings"])
    if r["mesh"]["closed"] and not said and (open_parts or r["volume_error"] > 1e-9):
        return False, f"{open_parts} open parts, volume error {r['volume_error']:.2g}", err
    if has_validator:
        checked = subprocess.run(["node", str(validator), str(cells)], capture_output=True, text=True)
        if checked.returncode != 0 or not checked.stdout.startswith("errors=0 warnings=0"):
            return False, "glTF-Validator: " + checked.stdout.strip()[:200], err
    return True, f"{r['part_count']} parts", err


def sweep_one(build, mesh, work):
    fracture, simulate, render = (build / "cli" / t for t in ("fracture", "simulate", "render"))
    name = mesh.name
    parts, report = work / "parts.glb", work / "report.json"
    row = {"mesh": str(mesh.relative_to(meshes_dir))}
    ok, outcome, err = run([fracture, mesh, "-o", parts, "--report", report, "-q", "--plane", "1,0,0,-1e17"], name)
    if ok and outcome == "ok":
        box = json.loads(report.read_text())["input_bbox"]
        centre = [(a + b) / 2 for a, b in zip(box["min"], box["max"])]
        ok, outcome, err = run([fracture, mesh, "-o", parts, "--report", report, "-q",
                                "--plane", f"1,0,0,{-centre[0]!r}", "--plane", f"0,1,0,{-centre[1]!r}"], name)
        if ok and outcome == "ok":
            outcome = f"{json.loads(report.read_text())['part_count']} parts"
    row["fracture"], row["failed"], row["log"] = outcome, not ok, err
    if ok:
        ok, row["cells"], err = cells_step(fracture, mesh, work)
        row["failed"], row["log"] = not ok, err
    else:
        row["cells"] = "-"
    if not ok or not row["fracture"].endswith("parts"):
        row["simulate"] = row["render"] = "-"
        return row
    animated = work / "animated.glb"
    ok, outcome, err = run([simulate, parts, root / "examples" / "scripts" / "blast.txt", "-o", animated, "-q"],
                           "parts.glb")
    row["simulate"], row["failed"], row["log"] = outcome, not ok, err
    if not ok or outcome != "ok":
        row["render"] = "-"
        return row
    ok, outcome, err = run([render, animated, "-o", work / "frame.exr", "--frames", "30", "--size", "160x90",
                            "--samples", "1", "-q"], "animated.glb")
    row["render"], row["failed"], row["log"] = outcome, not ok, err
    return row


def main():
    build, out = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
    table = "--table" in sys.argv
    if not meshes_dir.is_dir():
        print(f"corpus sweep: skipped, {meshes_dir} is absent")
        return 0
    meshes = sorted(p for p in meshes_dir.rglob("*") if p.suffix.lower() in FORMATS and p.is_file())
    out.mkdir(parents=True, exist_ok=True)
    failures = 0
    start = time.monotonic()
    if table:
        print("| mesh | fracture | --voronoi 20 | simulate | render |\n|---|---|---|---|---|")
    for i, mesh in enumerate(meshes):
        work = out / f"{i:03d}"
        work.mkdir(exist_ok=True)
        row = sweep_one(build, mesh, work)
        failures += row["failed"]
        if table:
            print(f"| {row['mesh']} | {row['fracture']} | {row['cells']} | {row['simulate']} | {row['render']} |",
                  flush=True)
        else:
            print(f"{'FAIL' if row['failed'] else 'ok  '} {row['mesh']}: fracture {row['fracture']}; "
                  f"cells {row['cells']}; simulate {row['simulate']}; render {row['render']}", flush=True)
        if row["failed"]:
            print(row["log"][-4000:], file=sys.stderr)
    print(f"corpus sweep: {len(meshes)} meshes, {failures} failures, {tracer_reruns} steps rerun after "
          f"LeakSanitizer's tracer crashed, {time.monotonic() - start:.0f} s")
    return 1 if failures else 0


sys.exit(main())
