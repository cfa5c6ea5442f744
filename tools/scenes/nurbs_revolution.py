#!/usr/bin/env python3
"""Writes scenes/geometry/nurbs-vase.json: NURBS surfaces of revolution, the notes'
Appendix C in use. The circle around the y axis is the exact rational quadratic: 9 control
points on the square around it, weights 1 and sqrt(2)/2 by turns, knots
0 0 0 1/4 1/4 1/2 1/2 3/4 3/4 1 1 1. A profile curve (r, y) revolved by it gives
P_ij = (r_j c_i.x, y_j, r_j c_i.z) with weight w_i w_j.

- a vase: a clamped cubic profile that starts on the axis (a pole at the bottom centre)
  and opens at the top;
- a torus: the same exact circle as the profile, around a centre at distance R, so the
  surface is closed both ways (genus 1) and every point lies exactly r from the ring.

Usage: tools/scenes/nurbs_revolution.py [OUT.json]
"""
import json
import math
import sys

S = math.sqrt(0.5)
CIRCLE = [(1, 0, 1), (1, 1, S), (0, 1, 1), (-1, 1, S), (-1, 0, 1), (-1, -1, S), (0, -1, 1),
          (1, -1, S), (1, 0, 1)]
CIRCLE_KNOTS = [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1]


def revolve(profile, centre=(0.0, 0.0, 0.0)):
    """profile: (r, y, w) points; rows along v (the profile), columns along u (the circle)."""
    rows = []
    for r, y, wp in profile:
        row = []
        for cx, cz, wc in CIRCLE:
            row.append([round(centre[0] + r * cx, 6), round(centre[1] + y, 6),
                        round(centre[2] + r * cz, 6), round(wp * wc, 9)])
        rows.append(row)
    return rows


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "scenes/geometry/nurbs-vase.json"
    vase_profile = [(0, 0, 1), (0.55, 0, 1), (0.7, 0.1, 1), (0.8, 0.55, 1), (0.3, 1.0, 1),
                    (0.28, 1.3, 1), (0.45, 1.5, 1)]
    vase = {"type": "nurbs", "name": "vase", "material": "glaze", "degree": [2, 3],
            "knots_u": CIRCLE_KNOTS, "knots_v": [0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1],
            "control_points": revolve(vase_profile),
            "transform": {"translate": [-0.7, 0, 0.3]},
            "tessellation": {"pixels": 0.5}}
    big, small = 0.55, 0.2
    tube = [(big + small * cx, small * cz, w) for cx, cz, w in CIRCLE]
    torus = {"type": "nurbs", "name": "torus", "material": "copper", "degree": [2, 2],
             "knots_u": CIRCLE_KNOTS, "knots_v": CIRCLE_KNOTS,
             "control_points": revolve(tube),
             "transform": {"translate": [0.9, small, -0.2]},
             "tessellation": {"pixels": 0.5}}
    scene = {
        "description": "NURBS surfaces of revolution (the notes' Appendix C): the exact rational circle "
                       "revolves a cubic vase profile (a pole at the bottom centre, open at the top) and "
                       "another exact circle (a torus, closed both ways). Tessellated when the scene is "
                       "prepared, on the GPU by kernels/nurbs_tessellate.comp and for Embree by the same "
                       "code in C++, every knot a grid line and each span halved until flat to half a "
                       "pixel. Written by tools/scenes/nurbs_revolution.py.",
        "camera": {"position": [0.4, 2.2, -4.2], "look_at": [0.1, 0.55, 0], "up": [0, 1, 0], "fov": 36},
        "film": {"width": 256, "height": 192, "spp": 64, "seed": 0},
        "integrator": {"type": "path", "max_depth": 8},
        "background": [0.3, 0.33, 0.38],
        "materials": {
            "floor": {"type": "diffuse", "albedo": [0.5, 0.5, 0.5]},
            "glaze": {"type": "metal_rough", "albedo": [0.1, 0.25, 0.6], "metallic": 0, "roughness": 0.2},
            "copper": {"type": "metal_rough", "albedo": [0.95, 0.64, 0.54], "metallic": 1, "roughness": 0.3},
            "light": {"type": "diffuse", "albedo": [0, 0, 0], "emission": [12, 11.5, 11]},
        },
        "shapes": [
            {"name": "floor", "type": "quad", "material": "floor",
             "corners": [[-8, 0, -8], [-8, 0, 8], [8, 0, 8], [8, 0, -8]]},
            {"name": "light", "type": "quad", "material": "light",
             "corners": [[-1.5, 4, -2.5], [0.5, 4, -2.5], [0.5, 4, -0.5], [-1.5, 4, -0.5]]},
            vase, torus,
        ],
    }
    with open(out, "w") as f:
        json.dump(scene, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
