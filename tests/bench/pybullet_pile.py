"""The peer of issue 11's contacts benchmark (tests/bench/contacts_bench.sh).

    pybullet_pile.py PARTS.glb [--frames 240] [--substeps 4] [--fps 60] [--sleeping]
    pybullet_pile.py --track-rest TRACK.csv [--fps 60]

The first form drops a `fracture` output's parts on the plane y = 0 in pybullet 3.2.7,
with what `simulate`'s `contacts 1` gives them (libsim/src/contacts/contact_world.cpp):

- each part's convex hull: its mesh vertices (in its node's frame, centred on the
  centre of mass) turned into the principal axes of its inertia tensor, as our world
  does, so the body's inertia is diagonal; each hull is written as an OBJ and loaded
  with the SAT-features flag (URDF_INITIALIZE_SAT_FEATURES, the server's
  GEOM_INITIALIZE_SAT_FEATURES), the only way pybullet gives a hull its polyhedral
  features (a hull from `vertices=` gets none). pybullet hulls the OBJ's vertices and
  keeps them as float32, the OBJ reader's type;
- the part's mass (node extras `mass`) and principal moments (the eigenvalues of
  extras `inertia`, given as localInertiaDiagonal, not computed from the shape);
- collision margin 0.5% of the part's radius (its farthest vertex from the centre of
  mass), the ground plane's margin 0; friction 0.25 and restitution 0 for every pair
  in contact, as `contacts 1` gives them: Bullet multiplies the two sides' values, so
  every body and the plane carry their square roots, as ours do;
- the solver as ours: btContactSolverInfo's defaults, where pybullet changes them
  (contactERP 0.08 -> 0.2, warm starting 0.1 -> 0.85, contact slop 1e-5 -> 0,
  residual threshold 1e-7 -> 0, island batch 0 -> 128), and 20 iterations;
- no damping (pybullet's bodies have none unless asked; set to 0 anyway), gravity
  -9.81 on y, one fixed step of dt = 1/(fps x substeps) per stepSimulation;
- no sleeping, as ours: our pieces get gravity from the Gravity action as a velocity
  change every step, which wakes them (contact_world.cpp, set_velocities). --sleeping
  gives pybullet URDF_ENABLE_SLEEPING, Bullet's default deactivation, for comparison.

DIRECT mode, maximal coordinates (btRigidBody bodies), no rendering. Only the
stepSimulation calls are timed. It prints ms per frame (substeps steps) and, like
--track-rest for our track, the largest speed over the pieces at the last frame,
from the last two frames' positions and orientations (and, here, Bullet's own
velocities too).
"""

import argparse
import csv
import json
import math
import os
import struct
import sys
import tempfile
import time

import numpy as np

COMPONENTS = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}
# What contacts_pile.txt's Bounce gives the pieces on the floor, and `contacts 1`'s
# defaults between pieces: the same 0.25 and 0.
PAIR_FRICTION, PAIR_RESTITUTION = 0.25, 0.0


def read_glb(path):
    """The parts of a fracture GLB: [(name, centre, positions (n,3), triangles (m,3), mass, inertia (3,3))]."""
    data = open(path, "rb").read()
    magic, _, _ = struct.unpack_from("<III", data, 0)
    if magic != 0x46546C67:
        sys.exit(f"{path}: not a GLB")
    offset, doc, binary = 12, None, None
    while offset < len(data):
        length, kind = struct.unpack_from("<II", data, offset)
        chunk = data[offset + 8 : offset + 8 + length]
        if kind == 0x4E4F534A:
            doc = json.loads(chunk)
        elif kind == 0x004E4942:
            binary = chunk
        offset += 8 + length

    def accessor(i):
        a = doc["accessors"][i]
        view = doc["bufferViews"][a["bufferView"]]
        dtype = np.dtype(COMPONENTS[a["componentType"]])
        width = WIDTH[a["type"]]
        start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
        stride = view.get("byteStride", dtype.itemsize * width)
        rows = np.ndarray((a["count"], width), dtype, binary, start, (stride, dtype.itemsize))
        return np.array(rows)

    parts = []

    def visit(index, parent_translation):
        node = doc["nodes"][index]
        if "rotation" in node or "scale" in node or "matrix" in node:
            sys.exit(f"{path}: node {node.get('name')} has a rotation or scale; only translations are read")
        translation = parent_translation + np.array(node.get("translation", [0, 0, 0]), dtype=np.float64)
        if "mesh" in node:
            positions, triangles, base = [], [], 0
            for prim in doc["meshes"][node["mesh"]]["primitives"]:
                if prim.get("mode", 4) != 4:
                    sys.exit(f"{path}: a primitive that is not triangles")
                p = accessor(prim["attributes"]["POSITION"]).astype(np.float64)
                t = accessor(prim["indices"]).reshape(-1, 3).astype(np.int64) + base
                positions.append(p)
                triangles.append(t)
                base += len(p)
            extras = node.get("extras", {})
            parts.append((node.get("name", str(index)), translation, np.vstack(positions), np.vstack(triangles),
                          float(extras["mass"]), np.array(extras["inertia"], dtype=np.float64).reshape(3, 3)))
        for child in node.get("children", []):
            visit(child, translation)

    scene = doc["scenes"][doc.get("scene", 0)]
    for root in scene["nodes"]:
        visit(root, np.zeros(3))
    return parts


def quat_from_matrix(r):
    """[x, y, z, w] of a proper rotation matrix."""
    t = np.trace(r)
    if t > 0:
        s = math.sqrt(t + 1.0) * 2
        return [(r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s, 0.25 * s]
    i = int(np.argmax(np.diag(r)))
    j, k = (i + 1) % 3, (i + 2) % 3
    s = math.sqrt(1.0 + r[i, i] - r[j, j] - r[k, k]) * 2
    q = [0.0, 0.0, 0.0, 0.0]
    q[i] = 0.25 * s
    q[j] = (r[j, i] + r[i, j]) / s
    q[k] = (r[k, i] + r[i, k]) / s
    q[3] = (r[k, j] - r[j, k]) / s
    return q


def speeds(first, second, fps):
    """Largest linear and angular speed from two frames' {name: (position, [x,y,z,w])}, 1/fps apart."""
    linear, angular = [], []
    for name, (p1, q1) in second.items():
        p0, q0 = first[name]
        linear.append(np.linalg.norm(np.asarray(p1) - np.asarray(p0)) * fps)
        x0, y0, z0, w0 = q0
        x1, y1, z1, w1 = q1
        # q1 * conj(q0): the turn between the two frames
        w = w1 * w0 + x1 * x0 + y1 * y0 + z1 * z0
        v = np.array([-w1 * x0 + x1 * w0 - y1 * z0 + z1 * y0,
                      -w1 * y0 + y1 * w0 - z1 * x0 + x1 * z0,
                      -w1 * z0 + z1 * w0 - x1 * y0 + y1 * x0])
        angular.append(2 * math.atan2(np.linalg.norm(v), abs(w)) * fps)
    return np.array(linear), np.array(angular)


def report_rest(label, linear, angular, heights):
    print(f"{label} at rest check (last two frames): max speed {linear.max():.4f} m/s, max angular speed "
          f"{angular.max():.3f} rad/s, pieces above 0.01 m/s: {int((linear > 0.01).sum())} of {len(linear)}, "
          f"mean centre height {np.mean(heights):.4f} m, lowest {np.min(heights):.4f} m")


def track_rest(path, fps):
    frames = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            frames.setdefault(int(row["frame"]), {})[row["node"]] = (
                [float(row["tx"]), float(row["ty"]), float(row["tz"])],
                [float(row["qx"]), float(row["qy"]), float(row["qz"]), float(row["qw"])])
    last = max(frames)
    linear, angular = speeds(frames[last - 1], frames[last], fps)
    report_rest(f"ours (frame {last})", linear, angular, [p[1] for p, _ in frames[last].values()])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("parts", nargs="?")
    ap.add_argument("--frames", type=int, default=240)
    ap.add_argument("--substeps", type=int, default=4)
    ap.add_argument("--fps", type=float, default=60)
    ap.add_argument("--iterations", type=int, default=20)
    ap.add_argument("--sleeping", action="store_true", help="Bullet's deactivation on (ours has none)")
    ap.add_argument("--padded-as-ours", action="store_true",
                    help="contactBreakingThreshold 1%% of the largest piece's angular motion disc, the broadphase "
                         "padding ours uses (pybullet's contacts then start at that fraction of a piece's size too)")
    ap.add_argument("--track-rest", metavar="CSV", help="only the at-rest check of our track")
    args = ap.parse_args()
    if args.track_rest:
        return track_rest(args.track_rest, args.fps)
    if not args.parts:
        ap.error("PARTS.glb is required")

    import pybullet as p

    parts = read_glb(args.parts)
    dt = 1.0 / (args.fps * args.substeps)
    breaking = 0.02
    if args.padded_as_ours:
        # Bullet's angular motion disc: the distance to the centre of the shape's box
        # (in its principal frame, margin included) plus that box's half diagonal.
        discs = []
        for _, _, positions, _, _, inertia in parts:
            _, axes = np.linalg.eigh(0.5 * (inertia + inertia.T))
            local = positions @ axes
            margin = 0.005 * float(np.linalg.norm(positions, axis=1).max())
            lo, hi = local.min(axis=0) - margin, local.max(axis=0) + margin
            discs.append(np.linalg.norm((hi + lo) / 2) + np.linalg.norm((hi - lo) / 2))
        breaking = 0.01 * max(discs)
    p.connect(p.DIRECT)
    p.setGravity(0, -9.81, 0)
    p.setPhysicsEngineParameter(
        fixedTimeStep=dt, numSubSteps=0, numSolverIterations=args.iterations,
        erp=0.2, contactERP=0.2, frictionERP=0.2, globalCFM=0, contactSlop=0,
        warmStartingFactor=0.85, solverResidualThreshold=0, minimumSolverIslandSize=128,
        useSplitImpulse=1, splitImpulsePenetrationThreshold=-0.04, restitutionVelocityThreshold=0.2,
        enableConeFriction=1, enableSAT=0, contactBreakingThreshold=breaking, deterministicOverlappingPairs=0)
    flags = p.URDF_ENABLE_SLEEPING if args.sleeping else 0

    ground_shape = p.createCollisionShape(p.GEOM_PLANE, planeNormal=[0, 1, 0])
    ground = p.createMultiBody(0, ground_shape, basePosition=[0, 0, 0], useMaximalCoordinates=True, flags=flags)
    p.changeDynamics(ground, -1, lateralFriction=PAIR_FRICTION ** 0.5, restitution=PAIR_RESTITUTION ** 0.5,
                     collisionMargin=0.0)

    bodies, names = [], []
    with tempfile.TemporaryDirectory(prefix="pybullet_pile_") as folder:
        for index, (name, centre, positions, triangles, mass, inertia) in enumerate(parts):
            moments, axes = np.linalg.eigh(0.5 * (inertia + inertia.T))
            if np.linalg.det(axes) < 0:
                axes[:, 2] = -axes[:, 2]
            local = positions @ axes  # p' = R^T p, row by row
            radius = float(np.linalg.norm(positions, axis=1).max())
            obj = os.path.join(folder, f"{index}.obj")
            with open(obj, "w") as f:
                f.writelines(f"v {x:.17g} {y:.17g} {z:.17g}\n" for x, y, z in local)
                f.writelines(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in triangles)
            shape = p.createCollisionShape(p.GEOM_MESH, fileName=obj, flags=p.URDF_INITIALIZE_SAT_FEATURES)
            body = p.createMultiBody(mass, shape, basePosition=centre.tolist(), baseOrientation=quat_from_matrix(axes),
                                     useMaximalCoordinates=True, flags=flags)
            # changeDynamics sets a btRigidBody's inertia with the mass it is given: without
            # mass= it would be 0 and the body's inverse inertia infinite.
            p.changeDynamics(body, -1, lateralFriction=PAIR_FRICTION ** 0.5, restitution=PAIR_RESTITUTION ** 0.5,
                             linearDamping=0, angularDamping=0,
                             mass=mass, localInertiaDiagonal=moments.tolist(), collisionMargin=0.005 * radius)
            if index == 0:
                info = p.getDynamicsInfo(body, -1)
                print(f"first piece: mass {info[0]:.6g} (ours {mass:.6g}), inertia {tuple(round(v, 9) for v in info[2])} "
                      f"(ours {tuple(round(float(v), 9) for v in moments)}), margin {info[11]:.3g}")
            bodies.append(body)
            names.append(name)

    # pybullet reads back only a few of the settings it was given.
    params = p.getPhysicsEngineParameters()
    print("pybullet", p.getAPIVersion(), f"{len(bodies)} pieces, dt 1/{round(1 / dt)}, sleeping {'on' if args.sleeping else 'off'};",
          ", ".join(f"{k} {params[k]}" for k in ("fixedTimeStep", "numSubSteps", "numSolverIterations", "gravityAccelerationY")))

    def state():
        return {n: p.getBasePositionAndOrientation(b) for n, b in zip(names, bodies)}

    stepping = 0.0
    before_last = None
    for frame in range(1, args.frames + 1):
        if frame == args.frames:
            before_last = state()
        t0 = time.perf_counter()
        for _ in range(args.substeps):
            p.stepSimulation()
        stepping += time.perf_counter() - t0
    last = state()
    linear, angular = speeds(before_last, last, args.fps)
    report_rest(f"pybullet (frame {args.frames})", linear, angular, [pos[1] for pos, _ in last.values()])
    velocities = [p.getBaseVelocity(b) for b in bodies]
    print(f"pybullet's own velocities at the end: max {max(np.linalg.norm(v) for v, _ in velocities):.4f} m/s, "
          f"max angular {max(np.linalg.norm(w) for _, w in velocities):.3f} rad/s")
    print(f"pybullet stepping: {stepping:.2f} s for {args.frames} frames")
    print(f"pybullet ms/frame {stepping * 1000 / args.frames:.1f}")


if __name__ == "__main__":
    main()
