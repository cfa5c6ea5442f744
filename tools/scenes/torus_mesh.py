#!/usr/bin/env python3
"""Writes a torus as an OBJ triangle mesh: ring radius R in the xz plane, tube radius r,
N segments around the ring and M around the tube, each quad split into two triangles, the
seams shared (a closed surface of genus 1). The mesh of scenes/geometry/curvature.json,
whose Gaussian curvature has a closed form: cos(v) / (r (R + r cos(v))) at tube angle v.

Usage: tools/scenes/torus_mesh.py OUT.obj [--R 1] [--r 0.4] [--n 64] [--m 32]
"""
import argparse
import math

p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
p.add_argument("out")
p.add_argument("--R", type=float, default=1.0)
p.add_argument("--r", type=float, default=0.4)
p.add_argument("--n", type=int, default=64)
p.add_argument("--m", type=int, default=32)
a = p.parse_args()
with open(a.out, "w") as f:
    f.write(f"# torus R={a.R} r={a.r}, {a.n} x {a.m} (tools/scenes/torus_mesh.py)\n")
    for i in range(a.n):
        u = 2 * math.pi * i / a.n
        for j in range(a.m):
            v = 2 * math.pi * j / a.m
            rho = a.R + a.r * math.cos(v)
            f.write(f"v {rho * math.cos(u):.6f} {a.r * math.sin(v):.6f} {rho * math.sin(u):.6f}\n")
    for i in range(a.n):
        for j in range(a.m):
            k00 = i * a.m + j + 1
            k10 = ((i + 1) % a.n) * a.m + j + 1
            k01 = i * a.m + (j + 1) % a.m + 1
            k11 = ((i + 1) % a.n) * a.m + (j + 1) % a.m + 1
            f.write(f"f {k00} {k01} {k11}\nf {k00} {k11} {k10}\n")
