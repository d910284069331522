#!/usr/bin/env python3
"""The peer of particles_bench: the same 1,000,000 particles and steps with numpy.

Gravity(0,-9.8,0), Damping(0.99 per component), Bounce(friction 0.1, resilience 0.6,
Plane y=0) and Move at dt = 1/60, on float32 structure-of-arrays, each action one
vectorised pass as a numpy user would write it. The bounce is specialised to the plane
y = 0 (its normal is +y), and Damping's speed band (0, inf) is skipped because it
always holds: both favour numpy. Prints the median milliseconds per step.
"""
import argparse
import time

import numpy as np


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--particles", type=int, default=1_000_000)
    ap.add_argument("--steps", type=int, default=200)
    args = ap.parse_args()
    n = args.particles
    f32 = np.float32
    rng = np.random.default_rng(1)
    px = (rng.random(n) * 20 - 10).astype(f32)
    py = (rng.random(n) * 20).astype(f32)
    pz = (rng.random(n) * 20 - 10).astype(f32)
    vx, vy, vz = ((rng.random(n) * 10 - 5).astype(f32) for _ in range(3))

    dt = f32(1 / 60)
    gdt = f32(-9.8 / 60)
    damp = f32(1 - (1 - 0.99) / 60)  # the API's factor, linear in dt
    keep, res = f32(1 - 0.1), f32(0.6)
    d1 = np.empty(n, f32)
    hit = np.empty(n, bool)
    tmp = np.empty(n, bool)

    def step():
        nonlocal px, py, pz, vx, vy, vz, d1, hit  # updated in place; `+=` would otherwise make them local
        vy += gdt
        vx *= damp
        vy *= damp
        vz *= damp
        # Bounce: p and p + v dt strictly on opposite sides of y = 0.
        np.multiply(vy, dt, out=d1)
        d1 += py
        np.greater(py, 0, out=hit)
        np.less(d1, 0, out=tmp)
        hit &= tmp
        np.less(py, 0, out=tmp)
        np.logical_or(hit, tmp & (d1 > 0), out=hit)
        # Tangential part loses the friction (fric_min_vel = 0: always, unless it is 0),
        # the normal part reverses scaled by the resilience.
        vx[hit] *= keep
        vz[hit] *= keep
        vy[hit] *= -res
        # Move
        px += vx * dt
        py += vy * dt
        pz += vz * dt

    for _ in range(5):
        step()
    times = []
    for _ in range(args.steps):
        t0 = time.perf_counter()
        step()
        times.append((time.perf_counter() - t0) * 1000)
    times.sort()
    print(f"numpy {np.__version__}: {n} particles, {args.steps} steps: median {times[len(times) // 2]:.2f} ms/step "
          f"(min {times[0]:.2f})  checksum {float(py.sum(dtype=np.float64) + vy.sum(dtype=np.float64)):.6e}")


if __name__ == "__main__":
    main()
