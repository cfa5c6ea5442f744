#!/usr/bin/env python3
"""Writes a JSON scene of N x N instances of one mesh file on a floor, each turned and scaled a
little differently: the scene of docs/performance.md's instancing figures (10^4 Stanford
bunnies against the same scene flattened with `lantern render --flatten-instances`).

Usage: tools/scenes/instance_grid.py MESH N OUT.json [--spacing S] [--spp K] [--size W H]
"""
import argparse
import json
import math
import os

p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
p.add_argument("mesh", help="a mesh or glTF file (its path is written relative to OUT's folder)")
p.add_argument("n", type=int, help="instances per side of the grid")
p.add_argument("out")
p.add_argument("--spacing", type=float, default=0.2, help="grid step (the bunny is 0.16 wide)")
p.add_argument("--spp", type=int, default=4)
p.add_argument("--size", type=int, nargs=2, default=[160, 90])
a = p.parse_args()

extent = a.spacing * (a.n - 1)
instances = []
for i in range(a.n):
    for j in range(a.n):
        k = i * a.n + j
        instances.append({
            "translate": [round(i * a.spacing - extent / 2, 5), 0, round(j * a.spacing - extent / 2, 5)],
            "rotate": [0, (k * 37) % 360, 0],
            "scale": round(0.8 + 0.4 * ((k * 7919) % 101) / 100.0, 4),
        })
half = extent / 2 + a.spacing
eye = [0, 0.15 + 0.35 * half, -half - 0.3]
scene = {
    "description": f"{a.n * a.n} instances of {os.path.basename(a.mesh)} (tools/scenes/instance_grid.py)",
    "camera": {"position": eye, "look_at": [0, 0.05, 0], "up": [0, 1, 0], "fov": 50},
    "film": {"resolution": a.size, "spp": a.spp, "seed": 0},
    "integrator": {"type": "path", "max_depth": 3},
    "background": [0.6, 0.7, 0.9],
    "materials": {
        "floor": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]},
        "clay": {"type": "diffuse", "albedo": [0.8, 0.55, 0.4]},
    },
    "shapes": [
        {"type": "quad", "material": "floor",
         "corners": [[-half, 0.033, -half], [-half, 0.033, half], [half, 0.033, half], [half, 0.033, -half]]},
        {"type": "mesh", "material": "clay",
         "file": os.path.relpath(os.path.abspath(a.mesh), os.path.dirname(os.path.abspath(a.out))),
         "instances": instances},
    ],
    "lights": [{"type": "directional", "direction": [0.4, -1, 0.6], "intensity": 2.5}],
}
with open(a.out, "w") as f:
    json.dump(scene, f, indent=None)
    f.write("\n")
