#!/usr/bin/env python3
"""Writes scenes/geometry/curves.json: cubic Bezier splines as tubes (the notes' curves).

A helix wire and a tuft of hair strands, each a spline of cubics made from points and
tangents (the Hermite form: a cubic from P0 with tangent T0 to P1 with T1 has control points
P0, P0 + T0 h / 3, P1 - T1 h / 3, P1), so consecutive cubics share their joint's tangent
and the joins are C1, which the scene asks for and the reader checks.
Usage: python3 tools/scenes/bezier_curves.py > scenes/geometry/curves.json
"""
import json
import math
import random


def hermite_spline(points, tangents):
    """3n + 1 control points through `points` with `tangents` (per unit parameter)."""
    out = [points[0]]
    for i in range(len(points) - 1):
        p0, p1, t0, t1 = points[i], points[i + 1], tangents[i], tangents[i + 1]
        out.append([p0[k] + t0[k] / 3.0 for k in range(3)])
        out.append([p1[k] - t1[k] / 3.0 for k in range(3)])
        out.append(p1)
    return [[round(c, 5) for c in p] for p in out]


def helix(radius, pitch, turns, steps_per_turn, centre):
    pts, tans = [], []
    n = turns * steps_per_turn
    dphi = 2 * math.pi / steps_per_turn
    for i in range(n + 1):
        phi = i * dphi
        pts.append([centre[0] + radius * math.cos(phi), centre[1] + pitch * phi / (2 * math.pi),
                    centre[2] + radius * math.sin(phi)])
        # d/di of the point: one step of phi per unit parameter
        tans.append([-radius * math.sin(phi) * dphi, pitch * dphi / (2 * math.pi),
                     radius * math.cos(phi) * dphi])
    return hermite_spline(pts, tans)


def strand(rng, root):
    """A hair from `root`: up, then bending over under its own weight."""
    pts, tans = [], []
    lean = rng.uniform(0, 2 * math.pi)
    d = [math.cos(lean), 0.0, math.sin(lean)]
    length = rng.uniform(0.9, 1.3)
    n = 4
    for i in range(n + 1):
        s = i / n
        bend = 0.9 * s * s
        pts.append([root[0] + d[0] * bend * length, root[1] + length * (s - 0.35 * s * s * s),
                    root[2] + d[2] * bend * length])
        ds = 1.0 / n
        tans.append([d[0] * 1.8 * s * length * ds, length * (1 - 1.05 * s * s) * ds,
                     d[2] * 1.8 * s * length * ds])
    return hermite_spline(pts, tans)


rng = random.Random(4)
hairs = [strand(rng, [1.0 + 0.3 * rng.uniform(-1, 1), 0.0, 0.3 * rng.uniform(-1, 1)]) for _ in range(40)]
scene = {
    "description": "Cubic Bezier splines as tubes (the notes' curves): a copper helix of 24 C1-joined cubics and a tuft of 40 hair strands, each a spline of cubics built from points and tangents so that the joins are C1, which the scene asks for (\"continuity\": \"C1\") and the reader checks. Each cubic is cut by the notes' flatness test to half a pixel, each cut a ring of vertices on rotation-minimising frames; the tubes are capped.",
    "camera": {"position": [0.3, 1.3, -4.2], "look_at": [0.2, 0.65, 0], "up": [0, 1, 0], "fov": 40},
    "film": {"width": 256, "height": 192, "spp": 64, "seed": 0},
    "integrator": {"type": "path", "max_depth": 8},
    "background": [0.25, 0.27, 0.32],
    "materials": {
        "floor": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]},
        "copper": {"type": "metal_rough", "albedo": [0.95, 0.64, 0.54], "metallic": 1, "roughness": 0.25},
        "hair": {"type": "metal_rough", "albedo": [0.35, 0.2, 0.1], "metallic": 0, "roughness": 0.4},
        "light": {"type": "diffuse", "albedo": [0, 0, 0], "emission": [12, 11.5, 11]},
    },
    "shapes": [
        {"name": "floor", "type": "quad", "material": "floor",
         "corners": [[-8, 0, -8], [-8, 0, 8], [8, 0, 8], [8, 0, -8]]},
        {"name": "light", "type": "quad", "material": "light",
         "corners": [[-1.5, 4, -2.5], [0.5, 4, -2.5], [0.5, 4, -0.5], [-1.5, 4, -0.5]]},
        {"name": "helix", "type": "bezier_curve", "material": "copper", "radius": 0.05, "sides": 12,
         "continuity": "C1", "control_points": helix(0.45, 0.32, 4, 6, [-0.7, 0.1, 0.2])},
        {"name": "hair", "type": "bezier_curve", "material": "hair", "radius": 0.008, "sides": 6,
         "continuity": "C1", "curves": hairs},
    ],
}


def dump(o):
    return json.dumps(o, separators=(", ", ": "))


lines = ["{"]
body = []
for k, v in scene.items():
    if k == "materials":
        body.append('  "materials": {\n' + ",\n".join("    %s: %s" % (json.dumps(n), dump(m)) for n, m in v.items()) + "\n  }")
    elif k == "shapes":
        body.append('  "shapes": [\n' + ",\n".join("    " + dump(s) for s in v) + "\n  ]")
    else:
        body.append("  %s: %s" % (json.dumps(k), dump(v)))
print("{\n" + ",\n".join(body) + "\n}")
