#!/usr/bin/env python3
"""Writes the glTF 2.0 test models of tests/reference/gltf/, deterministically. Each is a
few textured quads in the plane z = 0 facing +z, with a perspective camera at z = 4 looking
down -z, so that Lantern and Blender see them through the model's own camera. The texture
is tests/reference/textures/small.png (image 0) or cutout.png (image 1), embedded as data
URIs. Vertex colours are linear values that 8-bit sRGB holds exactly (Blender's importer
stores them so).

  textured.gltf        a base colour texture
  factor-texture.gltf  baseColorFactor times the texture
  transformed.gltf     KHR_texture_transform: offset, rotation and scale
  samplers.gltf        clamp-to-edge, mirrored repeat and nearest samplers, on texture
                       coordinates that run from -0.5 to 1.5
  vertex-colors.gltf   COLOR_0 times baseColorFactor times the texture (glTF's base colour)
  texcoord1.gltf       a texture read through TEXCOORD_1, beside one through TEXCOORD_0
  alpha-mask.gltf      alphaMode MASK (cutoff 0.5) with the alpha of textures/cutout.png,
                       in front of an opaque textured quad
  alpha-blend.gltf     alphaMode BLEND: an alpha factor of 0.8 times vertex alphas, in front
                       of an opaque quad
  instanced.gltf       a mesh drawn by three nodes, and one drawn five times by
                       EXT_mesh_gpu_instancing

Check them with the Khronos validator (npm install gltf-validator), through
tools/reference/validate_gltf.js (tests/reference/README.md). Needs only the Python
standard library.
"""
import base64
import json
import os
import struct

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.join(here, "..", "..", "tests", "reference")
out_dir = os.path.join(root, "gltf")
os.makedirs(out_dir, exist_ok=True)
images = []
for name in ["small", "cutout"]:
    with open(os.path.join(root, "textures", name + ".png"), "rb") as f:
        images.append({"uri": "data:image/png;base64," + base64.b64encode(f.read()).decode(),
                       "name": name})


def srgb_exact(k):
    """The linear value of 8-bit sRGB code k."""
    c = k / 255.0
    return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4


def quads(centres, half, uv_lo, uv_hi, z=0.0):
    """Positions, uvs and indices of square quads facing +z, counter-clockwise seen from
    the camera; uv (uv_lo, uv_lo) at the top-left corner (glTF: v down the image)."""
    pos, uv, idx = [], [], []
    for cx, cy in centres:
        base = len(pos)
        for (dx, dy), (u, v) in [((-1, 1), (uv_lo, uv_lo)), ((-1, -1), (uv_lo, uv_hi)),
                                 ((1, -1), (uv_hi, uv_hi)), ((1, 1), (uv_hi, uv_lo))]:
            pos.append((cx + dx * half, cy + dy * half, z))
            uv.append((u, v))
        idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return pos, uv, idx


def model(name, meshes, materials, textures, samplers=None, extensions_used=None, nodes_fn=None):
    """meshes: list of (positions, uvs, indices, material index[, extra attributes]), one
    node each; the extras map "COLOR_0" to RGBA tuples and "TEXCOORD_1" to uv pairs.
    nodes_fn(add_floats), when given, returns the mesh nodes instead (add_floats(values,
    type) stores float vectors in an accessor and returns its index)."""
    blob = b""
    views, accessors, gl_meshes, nodes = [], [], [], []
    for mesh in meshes:
        pos, uv, idx, mat = mesh[:4]
        extras = mesh[4] if len(mesh) > 4 else {}
        def add(data, target):
            nonlocal blob
            while len(blob) % 4:
                blob += b"\0"
            views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data),
                          "target": target})
            blob += data
            return len(views) - 1
        p = add(b"".join(struct.pack("<3f", *v) for v in pos), 34962)
        t = add(b"".join(struct.pack("<2f", *v) for v in uv), 34962)
        i = add(b"".join(struct.pack("<H", v) for v in idx), 34963)
        lo = [min(v[k] for v in pos) for k in range(3)]
        hi = [max(v[k] for v in pos) for k in range(3)]
        accessors += [
            {"bufferView": p, "componentType": 5126, "count": len(pos), "type": "VEC3",
             "min": lo, "max": hi},
            {"bufferView": t, "componentType": 5126, "count": len(uv), "type": "VEC2"},
            {"bufferView": i, "componentType": 5123, "count": len(idx), "type": "SCALAR"}]
        a = len(accessors) - 3
        attributes = {"POSITION": a, "TEXCOORD_0": a + 1}
        for key, values in sorted(extras.items()):
            n = len(values[0])
            view = add(b"".join(struct.pack("<%df" % n, *v) for v in values), 34962)
            accessors.append({"bufferView": view, "componentType": 5126, "count": len(values),
                              "type": "VEC%d" % n})
            attributes[key] = len(accessors) - 1
        gl_meshes.append({"primitives": [{"attributes": attributes, "indices": a + 2,
                                          "material": mat}]})
        nodes.append({"mesh": len(gl_meshes) - 1})
    if nodes_fn:
        def add_floats(values, gl_type):
            nonlocal blob
            while len(blob) % 4:
                blob += b"\0"
            n = len(values[0])
            data = b"".join(struct.pack("<%df" % n, *v) for v in values)
            views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)})
            blob += data
            accessors.append({"bufferView": len(views) - 1, "componentType": 5126,
                              "count": len(values), "type": gl_type})
            return len(accessors) - 1
        nodes = nodes_fn(add_floats)
    nodes.append({"camera": 0, "translation": [0, 0, 4]})
    doc = {
        "asset": {"version": "2.0", "generator": "Lantern tools/reference/make_gltf_models.py"},
        "scene": 0,
        "scenes": [{"nodes": [k for k in range(len(nodes))
                              if not any(k in n.get("children", []) for n in nodes)]}],
        "nodes": nodes,
        "cameras": [{"type": "perspective",
                     "perspective": {"yfov": 0.6, "aspectRatio": 1.0, "znear": 0.01}}],
        "meshes": gl_meshes,
        "materials": materials,
        "textures": textures,
        "images": images[:1 + max(t["source"] for t in textures)],
        "buffers": [{"byteLength": len(blob),
                     "uri": "data:application/octet-stream;base64," +
                            base64.b64encode(blob).decode()}],
        "bufferViews": views,
        "accessors": accessors,
    }
    if samplers:
        doc["samplers"] = samplers
    if extensions_used:
        doc["extensionsUsed"] = extensions_used
    path = os.path.join(out_dir, name + ".gltf")
    with open(path, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    print("wrote", path)


def matte(texture, factor=None, extensions=None, tex_coord=0, alpha=None):
    info = {"index": texture}
    if extensions:
        info["extensions"] = extensions
    if tex_coord:
        info["texCoord"] = tex_coord
    pbr = {"baseColorTexture": info, "metallicFactor": 0.0, "roughnessFactor": 1.0}
    if factor:
        pbr["baseColorFactor"] = factor
    m = {"pbrMetallicRoughness": pbr}
    if alpha:
        m.update(alpha)
    return m


one = [quads([(0, 0)], 0.9, 0.0, 1.0) + (0,)]
model("textured", one, [matte(0)], [{"source": 0}])
model("factor-texture", one, [matte(0, [0.9, 0.55, 0.3, 1.0])], [{"source": 0}])
model("transformed", one,
      [matte(0, extensions={"KHR_texture_transform":
                            {"offset": [0.2, 0.1], "rotation": 0.5, "scale": [1.5, 2.0]}})],
      [{"source": 0}], extensions_used=["KHR_texture_transform"])
pos3 = []
for k, (cx, cy) in enumerate([(-0.6, 0.5), (0.6, 0.5), (0.0, -0.6)]):
    p, uv, idx = quads([(cx, cy)], 0.5, -0.5, 1.5)
    pos3.append((p, uv, idx, k))
model("samplers", pos3, [matte(0), matte(1), matte(2)],
      [{"source": 0, "sampler": 0}, {"source": 0, "sampler": 1}, {"source": 0, "sampler": 2}],
      samplers=[{"wrapS": 33071, "wrapT": 33071},
                {"wrapS": 33648, "wrapT": 33648},
                {"magFilter": 9728, "minFilter": 9728}])

# Vertex colours: four corners of codes chosen so that 8-bit sRGB holds them exactly.
corners = [(srgb_exact(r), srgb_exact(g), srgb_exact(b), 1.0)
           for r, g, b in [(255, 64, 64), (64, 255, 128), (128, 128, 255), (255, 255, 32)]]
p, uv, idx = quads([(0, 0)], 0.9, 0.0, 1.0)
model("vertex-colors", [(p, uv, idx, 0, {"COLOR_0": corners})],
      [matte(0, [0.9, 0.8, 0.7, 1.0])], [{"source": 0}])
# TEXCOORD_1: the left quad's texture through its second set (the first one turned a
# quarter and mirrored), the right quad's through its first.
left = quads([(-0.5, 0)], 0.45, 0.0, 1.0)
right = quads([(0.5, 0)], 0.45, 0.0, 1.0)
second = [(v, u) for u, v in left[1]]
model("texcoord1", [left + (0, {"TEXCOORD_1": second}), right + (1,)],
      [matte(0, tex_coord=1), matte(0)], [{"source": 0}])
# Alpha: the cut-out (or blended) quad in front of an opaque textured one further back
# (texture 0: cutout.png, texture 1: small.png).
front = quads([(0.1, 0.1)], 0.8, 0.0, 1.0, z=0.3)
back = quads([(-0.1, -0.1)], 0.9, 0.0, 1.0, z=-0.3)
model("alpha-mask", [front + (0,), back + (1,)],
      [matte(0, alpha={"alphaMode": "MASK", "alphaCutoff": 0.5}), matte(1)],
      [{"source": 1}, {"source": 0}])
fade = [(1.0, 1.0, 1.0, k / 255.0) for k in [255, 128, 64, 255]]  # 8-bit alpha is linear
# BLEND: small.png (opaque) with a factor alpha of 0.8 times vertex alphas, in front of
# the cut-out texture's quad as an opaque one. (Alpha stays in [0.2, 0.8]: where it is near
# 0, Lantern's hits of the front quad are too rare for a few hundred samples to estimate
# their variance, while Cycles mixes the two colours without noise.)
model("alpha-blend", [front + (0, {"COLOR_0": fade}), back + (1,)],
      [matte(1, [1.0, 1.0, 1.0, 0.8], alpha={"alphaMode": "BLEND"}), matte(0)],
      [{"source": 1}, {"source": 0}])
# Instances: one textured quad drawn by three nodes (moved, turned, stretched), and a
# factor-times-texture quad drawn five times by one node's EXT_mesh_gpu_instancing (its
# translations, rotations about z and scales; at different depths, not overlapping in one
# plane), inside a turned parent node.
def instanced_nodes(add_floats):
    import math
    def about_z(a):
        return [0.0, 0.0, math.sin(a / 2), math.cos(a / 2)]
    tr = add_floats([(-0.6 + 0.3 * k, -0.55 + 0.05 * k, 0.04 * k) for k in range(5)], "VEC3")
    rot = add_floats([tuple(about_z(0.35 * k)) for k in range(5)], "VEC4")
    sc = add_floats([(0.8 + 0.1 * k, 1.2 - 0.1 * k, 1.0) for k in range(5)], "VEC3")
    return [
        {"mesh": 0, "translation": [-0.55, 0.45, 0.0]},
        {"mesh": 0, "translation": [0.1, 0.5, 0.1], "rotation": about_z(0.6)},
        {"mesh": 0, "translation": [0.65, 0.35, -0.1], "scale": [0.7, 1.3, 1.0]},
        {"children": [4], "rotation": about_z(-0.15)},
        {"mesh": 1, "extensions": {"EXT_mesh_gpu_instancing": {
            "attributes": {"TRANSLATION": tr, "ROTATION": rot, "SCALE": sc}}}},
    ]


model("instanced", [quads([(0, 0)], 0.25, 0.0, 1.0) + (0,), quads([(0, 0)], 0.11, 0.0, 1.0) + (1,)],
      [matte(0), matte(0, [0.9, 0.55, 0.3, 1.0])], [{"source": 0}],
      extensions_used=["EXT_mesh_gpu_instancing"], nodes_fn=instanced_nodes)
