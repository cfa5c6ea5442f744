#!/usr/bin/env python3
"""Writes the seed corpus under fuzz/corpus/<target>/ for the libFuzzer targets: glTF and GLB
models (fuzz_gltf), PNG, JPEG and OpenEXR images (fuzz_texture) and OpenEXR renders
(fuzz_exr), each tiny and each meant to reach a different part of a reader. Standard library
only; the output is the same on every run (no timestamps, fixed zlib level). JPEGs need
libjpeg-turbo's cjpeg (apt-get install libjpeg-turbo-progs); without it the JPEGs already in
the corpus are left as they are. Usage: fuzz/make_seeds.py [CORPUS_DIR] (default fuzz/corpus).
"""

import base64
import json
import os
import shutil
import struct
import subprocess
import sys
import zlib

ROOT = os.path.dirname(os.path.abspath(__file__))


def write(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(data)


# --------------------------------------------------------------------------------------
# PNG: every colour type and bit depth the format has, each row with a different filter
# type, optionally Adam7-interlaced.

CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}  # colour type -> samples per pixel


def png_chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))


def pack_row(pixels, depth):
    """A row of pixels (tuples of samples) as bytes."""
    if depth == 16:
        return b"".join(struct.pack(">H", s) for p in pixels for s in p)
    if depth == 8:
        return bytes(s for p in pixels for s in p)
    out, acc, bits = bytearray(), 0, 0
    for p in pixels:
        for s in p:
            acc = (acc << depth) | s
            bits += depth
            if bits == 8:
                out.append(acc)
                acc, bits = 0, 0
    if bits:
        out.append(acc << (8 - bits))
    return bytes(out)


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    if pa <= pb and pa <= pc:
        return a
    return b if pb <= pc else c


def filter_rows(rows, bpp):
    """Filters each row with filter type (row index mod 5): None, Sub, Up, Average, Paeth."""
    out = bytearray()
    prev = bytes(len(rows[0])) if rows else b""
    for i, row in enumerate(rows):
        kind = i % 5
        f = bytearray()
        for x, v in enumerate(row):
            a = row[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            pred = [0, a, b, (a + b) // 2, paeth(a, b, c)][kind]
            f.append((v - pred) & 0xFF)
        out.append(kind)
        out += f
        prev = row
    return bytes(out)


ADAM7 = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]


def png(width, height, color_type, depth, pixel, interlace=False, palette=None, trns=None):
    """pixel(x, y) gives the tuple of samples at (x, y)."""
    bpp = max(1, CHANNELS[color_type] * depth // 8)
    image = [[pixel(x, y) for x in range(width)] for y in range(height)]
    if interlace:
        raw = b""
        for x0, y0, dx, dy in ADAM7:
            sub = [[image[y][x] for x in range(x0, width, dx)] for y in range(y0, height, dy)]
            if sub and sub[0]:
                raw += filter_rows([pack_row(r, depth) for r in sub], bpp)
    else:
        raw = filter_rows([pack_row(r, depth) for r in image], bpp)
    ihdr = struct.pack(">IIBBBBB", width, height, depth, color_type, 0, 0, 1 if interlace else 0)
    out = b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr)
    if palette is not None:
        out += png_chunk(b"PLTE", bytes(c for rgb in palette for c in rgb))
    if trns is not None:
        out += png_chunk(b"tRNS", trns)
    out += png_chunk(b"IDAT", zlib.compress(raw, 9)) + png_chunk(b"IEND", b"")
    return out


def png_seeds():
    top = {8: 255, 16: 65535, 4: 15, 2: 3, 1: 1}
    seeds = {}
    for depth in (8, 16):
        m = top[depth]
        grey = lambda x, y, m=m: (m * (x + y) // 14,)
        grey_a = lambda x, y, m=m: (m * x // 7, m * y // 7)
        rgb = lambda x, y, m=m: (m * x // 7, m * y // 7, m * ((x ^ y) & 7) // 7)
        rgba = lambda x, y, m=m: (m * x // 7, m * y // 7, m // 2, m * ((x + y) % 4) // 3)
        for name, ct, fn in (("grey", 0, grey), ("grey-alpha", 4, grey_a), ("rgb", 2, rgb),
                             ("rgba", 6, rgba)):
            seeds["png-%s-%d.png" % (name, depth)] = png(8, 8, ct, depth, fn)
            seeds["png-%s-%d-adam7.png" % (name, depth)] = png(8, 8, ct, depth, fn, interlace=True)
    palette = [(i * 36, 255 - i * 36, (i * 97) % 256) for i in range(8)]
    pal = lambda x, y: ((x + 2 * y) % 8,)
    seeds["png-palette-8.png"] = png(8, 8, 3, 8, pal, palette=palette)
    seeds["png-palette-8-adam7-trns.png"] = png(8, 8, 3, 8, pal, interlace=True, palette=palette,
                                                trns=bytes([0, 128, 255]))
    seeds["png-palette-4-odd.png"] = png(5, 3, 3, 4, pal, palette=palette)
    seeds["png-grey-1-adam7-odd.png"] = png(11, 9, 0, 1, lambda x, y: ((x + y) & 1,), interlace=True)
    seeds["png-grey-2-trns.png"] = png(6, 4, 0, 2, lambda x, y: (x % 4,), trns=struct.pack(">H", 1))
    seeds["png-rgb-8-trns.png"] = png(4, 4, 2, 8, lambda x, y: (x * 60, y * 60, 0),
                                      trns=struct.pack(">HHH", 0, 0, 0))
    return seeds


# --------------------------------------------------------------------------------------
# JPEG through cjpeg (the standard library has no JPEG encoder).

def jpeg_seeds():
    cjpeg = shutil.which("cjpeg")
    if not cjpeg:
        return None
    w, h = 16, 16
    rgb = bytes(v for y in range(h) for x in range(w)
                for v in (x * 16, y * 16, ((x * y) * 4) % 256))
    grey = bytes(((x + y) * 8) % 256 for y in range(h) for x in range(w))
    ppm = b"P6 %d %d 255\n" % (w, h) + rgb
    pgm = b"P5 %d %d 255\n" % (w, h) + grey
    runs = {
        "jpeg-baseline-420.jpg": (ppm, ["-quality", "80"]),
        "jpeg-baseline-444-restart.jpg": (ppm, ["-quality", "90", "-sample", "1x1", "-restart", "1B"]),
        "jpeg-baseline-grey.jpg": (pgm, ["-quality", "75"]),
        "jpeg-progressive-420.jpg": (ppm, ["-quality", "80", "-progressive"]),
        "jpeg-progressive-grey.jpg": (pgm, ["-quality", "60", "-progressive"]),
        "jpeg-optimized-422.jpg": (ppm, ["-quality", "70", "-optimize", "-sample", "2x1"]),
    }
    return {name: subprocess.run([cjpeg] + args, input=src, stdout=subprocess.PIPE,
                                 check=True).stdout
            for name, (src, args) in runs.items()}


# --------------------------------------------------------------------------------------
# OpenEXR, written byte by byte after the file-layout document: scanline and tiled parts,
# half, float and uint channels, no compression, ZIPS or ZIP, single- and multi-part.

UINT, HALF, FLOAT = 0, 1, 2
NO_COMPRESSION, ZIPS, ZIP = 0, 2, 3


def attr(name, kind, value):
    return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value


def chlist(channels):
    out = b""
    for name, ptype in sorted(channels):
        out += name.encode() + b"\0" + struct.pack("<iB3xii", ptype, 0, 1, 1)
    return out + b"\0"


def box(x0, y0, x1, y1):
    return struct.pack("<iiii", x0, y0, x1, y1)


def sample(ptype, v):
    if ptype == HALF:
        return struct.pack("<e", v)
    if ptype == FLOAT:
        return struct.pack("<f", v)
    return struct.pack("<I", int(abs(v) * 10))


def zip_pack(raw):
    """OpenEXR's ZIP: bytes split into even and odd halves, delta-coded, then zlib."""
    t = bytearray(raw[0::2] + raw[1::2])
    prev = t[0] if t else 0
    for i in range(1, len(t)):
        cur = t[i]
        t[i] = (cur - prev + 128 + 256) & 0xFF
        prev = cur
    packed = zlib.compress(bytes(t), 9)
    return packed if len(packed) < len(raw) else raw


class Part:
    """One image of an EXR file: window, channels, layout and extra header attributes."""

    def __init__(self, width, height, channels, compression=NO_COMPRESSION, tiles=None,
                 origin=(0, 0), display=None, meta=None, name=None, line_order=0, value=None):
        self.w, self.h = width, height
        self.channels = sorted(channels)
        self.compression = compression
        self.tiles = tiles
        self.x0, self.y0 = origin
        self.display = display or (self.x0, self.y0, self.x0 + width - 1, self.y0 + height - 1)
        self.meta = meta or {}
        self.name = name
        self.line_order = line_order
        self.value = value or (lambda c, x, y: 0.125 * (x + 1) + 0.25 * y + 0.5 * c)

    def header(self, multipart):
        h = attr("channels", "chlist", chlist(self.channels))
        h += attr("compression", "compression", bytes([self.compression]))
        h += attr("dataWindow", "box2i", box(self.x0, self.y0, self.x0 + self.w - 1,
                                             self.y0 + self.h - 1))
        h += attr("displayWindow", "box2i", box(*self.display))
        h += attr("lineOrder", "lineOrder", bytes([self.line_order]))
        h += attr("pixelAspectRatio", "float", struct.pack("<f", 1.0))
        h += attr("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0))
        h += attr("screenWindowWidth", "float", struct.pack("<f", 1.0))
        if self.tiles:
            h += attr("tiles", "tiledesc", struct.pack("<IIB", self.tiles[0], self.tiles[1], 0))
        if multipart:
            h += attr("name", "string", self.name.encode())
            h += attr("type", "string", b"tiledimage" if self.tiles else b"scanlineimage")
            h += attr("chunkCount", "int", struct.pack("<i", len(self.chunks())))
        for key, v in sorted(self.meta.items()):
            if isinstance(v, int):
                h += attr(key, "int", struct.pack("<i", v))
            else:
                h += attr(key, "string", v.encode())
        return h + b"\0"

    def pixels(self, xs, ys):
        """The uncompressed block: per line, per channel (sorted), the line's samples."""
        out = b""
        for y in ys:
            for c, (name, ptype) in enumerate(self.channels):
                out += b"".join(sample(ptype, self.value(c, x, y)) for x in xs)
        return out

    def chunks(self):
        """(chunk header fields, packed data) in offset-table order."""
        out = []
        xs_all = range(self.x0, self.x0 + self.w)
        if self.tiles:
            tw, th = self.tiles
            for ty in range((self.h + th - 1) // th):
                for tx in range((self.w + tw - 1) // tw):
                    xs = range(self.x0 + tx * tw, min(self.x0 + self.w, self.x0 + (tx + 1) * tw))
                    ys = range(self.y0 + ty * th, min(self.y0 + self.h, self.y0 + (ty + 1) * th))
                    data = self.pixels(xs, ys)
                    if self.compression != NO_COMPRESSION:
                        data = zip_pack(data)
                    out.append((struct.pack("<iiii", tx, ty, 0, 0), data))
        else:
            lines = 16 if self.compression == ZIP else 1
            for y in range(self.y0, self.y0 + self.h, lines):
                data = self.pixels(xs_all, range(y, min(y + lines, self.y0 + self.h)))
                if self.compression != NO_COMPRESSION:
                    data = zip_pack(data)
                out.append((struct.pack("<i", y), data))
        return out


def exr(parts):
    multipart = len(parts) > 1
    version = 2
    if multipart:
        version |= 0x1000
    elif parts[0].tiles:
        version |= 0x200
    head = b"\x76\x2f\x31\x01" + struct.pack("<I", version)
    head += b"".join(p.header(multipart) for p in parts)
    if multipart:
        head += b"\0"
    all_chunks = [p.chunks() for p in parts]
    table_size = 8 * sum(len(c) for c in all_chunks)
    pos = len(head) + table_size
    tables, body = b"", b""
    for index, (part, chunks) in enumerate(zip(parts, all_chunks)):
        order = list(range(len(chunks)))
        if part.line_order == 1 and not part.tiles:
            order.reverse()  # DECREASING_Y: blocks stored bottom first, table still by y
        offsets = [0] * len(chunks)
        for i in order:
            fields, data = chunks[i]
            chunk = (struct.pack("<i", index) if multipart else b"") + fields
            chunk += struct.pack("<i", len(data)) + data
            offsets[i] = pos + len(body)
            body += chunk
        tables += b"".join(struct.pack("<Q", o) for o in offsets)
    return head + tables + body


RGB = [("R", FLOAT), ("G", FLOAT), ("B", FLOAT)]
RGB_HALF = [("R", HALF), ("G", HALF), ("B", HALF)]
META = {"lantern:spp": 8, "lantern:seed": 1, "lantern:sample_offset": 0,
        "lantern:scene": "scenes/cornell.json", "lantern:integrator": "path",
        "lantern:backend": "cpu", "lantern:device": "embree", "lantern:nonfinite": 0}


def exr_seeds():
    layers = RGB + [("albedo.R", HALF), ("albedo.G", HALF), ("albedo.B", HALF),
                    ("N.X", FLOAT), ("N.Y", FLOAT), ("N.Z", FLOAT), ("Z", FLOAT)]
    return {
        "exr-scanline-float.exr": exr([Part(4, 4, RGB)]),
        "exr-scanline-half-rgba-zips-meta.exr":
            exr([Part(5, 3, RGB_HALF + [("A", HALF)], ZIPS, meta=META)]),
        "exr-scanline-layers-zip-meta.exr": exr([Part(6, 17, layers, ZIP, meta=META)]),
        "exr-scanline-decreasing-y.exr": exr([Part(3, 5, RGB, line_order=1,
                                                   meta={"lantern:spp": 4, "lantern:seed": 2})]),
        "exr-scanline-uint-id.exr": exr([Part(4, 2, RGB + [("id", UINT)], ZIPS)]),
        "exr-crop-in-frame-meta.exr":
            exr([Part(4, 3, RGB, ZIPS, origin=(2, 1), display=(0, 0, 7, 5),
                      meta=dict(META, **{"lantern:sample_offset": 8}))]),
        "exr-negative-origin.exr": exr([Part(3, 3, RGB_HALF, origin=(-2, -1),
                                             display=(-2, -1, 2, 2))]),
        "exr-tiled-half.exr": exr([Part(7, 5, RGB_HALF, tiles=(4, 4))]),
        "exr-tiled-float-zip-meta.exr": exr([Part(8, 8, RGB + [("Z", FLOAT)], ZIP,
                                                  tiles=(4, 4), meta=META)]),
        "exr-multipart-scanline-tiled-meta.exr":
            exr([Part(4, 4, RGB, ZIPS, meta=META, name="beauty"),
                 Part(4, 4, RGB_HALF + [("A", HALF)], tiles=(2, 2), name="aux")]),
        "exr-multipart-half-float.exr":
            exr([Part(3, 2, RGB_HALF, name="a"), Part(3, 2, RGB, ZIP, name="b")]),
        # A radiance film's exact sums (render --sums): 4 channels x 4 UINT words.
        "exr-film-radiance-sums.exr": exr([Part(3, 2, RGB + [
            ("sums.%02d%s" % (c, w), UINT) for c in range(4) for w in ("wl", "wh", "fl", "fh")],
            ZIPS, meta=dict(META, **{"lantern:film": "radiance"}))]),
        # Readable by OpenEXR but refused by Lantern (no B channel): the error path.
        "exr-missing-blue.exr": exr([Part(2, 2, [("R", FLOAT), ("G", FLOAT)])]),
    }


# --------------------------------------------------------------------------------------
# glTF 2.0: GLB with a PNG in a bufferView, data URIs, interleaving, every component type
# Lantern reads, a sparse accessor, scenes, cameras, lights and node transforms.

ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
UBYTE, USHORT, UINT32, F32 = 5121, 5123, 5125, 5126
SHORT = 5122


class Builder:
    """Collects buffer data, views and accessors of one glTF buffer."""

    def __init__(self):
        self.data = bytearray()
        self.views, self.accessors = [], []

    def view(self, blob, target=None, stride=None):
        while len(self.data) % 4:
            self.data.append(0)
        v = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(blob)}
        if target:
            v["target"] = target
        if stride:
            v["byteStride"] = stride
        self.data += blob
        self.views.append(v)
        return len(self.views) - 1

    def accessor(self, view, ctype, count, kind, offset=0, normalized=False, bounds=None):
        a = {"bufferView": view, "componentType": ctype, "count": count, "type": kind}
        if offset:
            a["byteOffset"] = offset
        if normalized:
            a["normalized"] = True
        if bounds:
            a["min"], a["max"] = bounds
        self.accessors.append(a)
        return len(self.accessors) - 1

    def floats(self, values, kind, per):
        blob = struct.pack("<%df" % len(values), *values)
        count = len(values) // per
        bounds = None
        if kind == "VEC3":  # POSITION needs min and max
            cols = [values[i::3] for i in range(3)]
            bounds = ([min(c) for c in cols], [max(c) for c in cols])
        return self.accessor(self.view(blob, ARRAY_BUFFER), F32, count, kind, bounds=bounds)

    def indices(self, values, ctype):
        fmt = {UBYTE: "B", USHORT: "H", UINT32: "I"}[ctype]
        return self.accessor(self.view(struct.pack("<%d%s" % (len(values), fmt), *values),
                                       ELEMENT_ARRAY_BUFFER), ctype, len(values), "SCALAR")


QUAD_POS = [-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0]
QUAD_NRM = [0, 0, 1] * 4
QUAD_UV = [0, 1, 1, 1, 1, 0, 0, 0]
QUAD_IDX = [0, 1, 2, 0, 2, 3]


def quad(b, index_type=USHORT, uv=F32):
    """A unit quad's primitive; with no index type, its two triangles' six vertices."""
    if not index_type:
        pos = [c for i in QUAD_IDX for c in QUAD_POS[3 * i:3 * i + 3]]
        uvs = [c for i in QUAD_IDX for c in QUAD_UV[2 * i:2 * i + 2]]
        attrs = {"POSITION": b.floats(pos, "VEC3", 3), "TEXCOORD_0": b.floats(uvs, "VEC2", 2)}
        return {"attributes": attrs, "material": 0}
    attrs = {"POSITION": b.floats(QUAD_POS, "VEC3", 3), "NORMAL": b.floats(QUAD_NRM, "VEC3", 3)}
    if uv == F32:
        attrs["TEXCOORD_0"] = b.floats(QUAD_UV, "VEC2", 2)
    elif uv == UBYTE:
        # Vertex elements start on 4-byte boundaries: two bytes of UV, two of padding.
        blob = b"".join(bytes([255 * QUAD_UV[2 * i], 255 * QUAD_UV[2 * i + 1], 0, 0])
                        for i in range(4))
        attrs["TEXCOORD_0"] = b.accessor(b.view(blob, ARRAY_BUFFER, stride=4), UBYTE, 4, "VEC2",
                                         normalized=True)
    else:
        blob = struct.pack("<8H", *(65535 * v for v in QUAD_UV))
        attrs["TEXCOORD_0"] = b.accessor(b.view(blob, ARRAY_BUFFER), USHORT, 4, "VEC2",
                                         normalized=True)
    prim = {"attributes": attrs, "material": 0}
    if index_type:
        prim["indices"] = b.indices(QUAD_IDX, index_type)
    return prim


def camera_node(camera=0):
    return {"camera": camera, "translation": [0, 0, 4]}


def gltf_doc(b, meshes, nodes, extra=None, uri=None):
    doc = {"asset": {"version": "2.0", "generator": "lantern fuzz/make_seeds.py"},
           "scene": 0, "scenes": [{"nodes": list(range(len(nodes)))}], "nodes": nodes,
           "meshes": meshes, "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.6, 0.4, 1]}}],
           "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "aspectRatio": 1.5}}],
           "bufferViews": b.views, "accessors": b.accessors,
           "buffers": [{"byteLength": len(b.data)}]}
    if uri is not None:
        doc["buffers"][0]["uri"] = uri
    doc.update(extra or {})
    return doc


def data_uri(mime, blob):
    return "data:%s;base64,%s" % (mime, base64.b64encode(blob).decode())


def as_gltf(doc):
    return json.dumps(doc, indent=1, sort_keys=True).encode() + b"\n"


def as_glb(doc, blob):
    js = json.dumps(doc, separators=(",", ":"), sort_keys=True).encode()
    js += b" " * (-len(js) % 4)
    blob = bytes(blob) + b"\0" * (-len(blob) % 4)
    body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(blob), 0x004E4942) + blob
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def gltf_seeds():
    seeds = {}
    texture_png = png(4, 4, 6, 8, lambda x, y: (x * 80, y * 80, 128, 255 - x * 20))

    # GLB: the PNG lives in a bufferView; one material uses it for all four texture slots.
    b = Builder()
    prim = quad(b)
    prim["attributes"]["TEXCOORD_1"] = prim["attributes"]["TEXCOORD_0"]
    image_view = b.view(texture_png)
    doc = gltf_doc(b, [{"primitives": [prim]}], [{"mesh": 0}, camera_node()], {
        "images": [{"bufferView": image_view, "mimeType": "image/png", "name": "checker"}],
        "samplers": [{"magFilter": 9728, "minFilter": 9728, "wrapS": 33648, "wrapT": 33071}],
        "textures": [{"source": 0, "sampler": 0}],
        "materials": [{"name": "textured",
                       "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                                "metallicRoughnessTexture": {"index": 0},
                                                "metallicFactor": 0.5, "roughnessFactor": 0.25},
                       "normalTexture": {"index": 0, "scale": 0.5},
                       "emissiveTexture": {"index": 0, "texCoord": 1},
                       "emissiveFactor": [1, 0.5, 0.25], "doubleSided": True}]})
    doc["buffers"][0]["byteLength"] = len(b.data)
    seeds["glb-png-in-bufferview.glb"] = as_glb(doc, b.data)

    # .gltf with the buffer and the image as data URIs.
    b = Builder()
    prim = quad(b)
    doc = gltf_doc(b, [{"primitives": [prim]}], [{"mesh": 0}], {
        "images": [{"uri": data_uri("image/png", png(2, 2, 2, 8, lambda x, y: (255 * x, 255 * y, 0)))}],
        "textures": [{"source": 0}],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]},
        uri=None)
    doc["buffers"][0]["uri"] = data_uri("application/octet-stream", bytes(b.data))
    seeds["gltf-data-uris.gltf"] = as_gltf(doc)

    # Interleaved POSITION, NORMAL, TEXCOORD_0 in one view with byteStride 32, no indices.
    b = Builder()
    verts = []
    for i in range(6):
        p = QUAD_POS[3 * QUAD_IDX[i]:3 * QUAD_IDX[i] + 3]
        uv = QUAD_UV[2 * QUAD_IDX[i]:2 * QUAD_IDX[i] + 2]
        verts += p + [0, 0, 1] + uv
    v = b.view(struct.pack("<%df" % len(verts), *verts), ARRAY_BUFFER, stride=32)
    pos = b.accessor(v, F32, 6, "VEC3", 0, bounds=([-1, -1, 0], [1, 1, 0]))
    nrm = b.accessor(v, F32, 6, "VEC3", 12)
    uvs = b.accessor(v, F32, 6, "VEC2", 24)
    prim = {"attributes": {"POSITION": pos, "NORMAL": nrm, "TEXCOORD_0": uvs}, "material": 0}
    doc = gltf_doc(b, [{"primitives": [prim]}], [{"mesh": 0}, camera_node()])
    seeds["gltf-interleaved-stride.gltf"] = as_gltf_embedded(doc, b)

    # Every index and texcoord component type, a non-indexed primitive, a line primitive
    # (skipped) and a primitive without a material.
    b = Builder()
    prims = [quad(b, UBYTE, F32), quad(b, USHORT, UBYTE), quad(b, UINT32, USHORT), quad(b, None, F32)]
    lines = {"attributes": {"POSITION": prims[0]["attributes"]["POSITION"]}, "mode": 1}
    plain = {"attributes": {"POSITION": prims[1]["attributes"]["POSITION"]},
             "indices": prims[1]["indices"]}
    meshes = [{"primitives": prims[:2]}, {"primitives": prims[2:] + [lines, plain]}]
    nodes = [{"mesh": 0, "translation": [-1.5, 0, 0]}, {"mesh": 1, "translation": [1.5, 0, 0]}]
    seeds["gltf-component-types.gltf"] = as_gltf_embedded(gltf_doc(b, meshes, nodes), b)

    # Vertex colours (normalized RGBA bytes, and float RGB) and the alpha modes.
    b = Builder()
    prims = [quad(b), quad(b)]
    rgba = bytes([255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0, 255, 255, 255, 64])
    prims[0]["attributes"]["COLOR_0"] = b.accessor(b.view(rgba, ARRAY_BUFFER), UBYTE, 4, "VEC4",
                                                   normalized=True)
    prims[1]["attributes"]["COLOR_0"] = b.floats([1, 0.5, 0.25] * 4, "VEC3", 3)
    prims[1]["material"] = 1
    doc = gltf_doc(b, [{"primitives": prims}], [{"mesh": 0}, camera_node()], {
        "materials": [{"alphaMode": "MASK", "alphaCutoff": 0.4,
                       "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 0.9]}},
                      {"alphaMode": "BLEND", "doubleSided": True}]})
    seeds["gltf-colors-alpha.gltf"] = as_gltf_embedded(doc, b)

    # A sparse POSITION accessor (one substitution over the view's values).
    b = Builder()
    prim = quad(b)
    sparse_idx = b.view(struct.pack("<H", 1))
    sparse_val = b.view(struct.pack("<3f", 2, -1, 0))
    b.accessors[prim["attributes"]["POSITION"]]["sparse"] = {
        "count": 1, "indices": {"bufferView": sparse_idx, "componentType": USHORT},
        "values": {"bufferView": sparse_val}}
    b.accessors[prim["attributes"]["POSITION"]]["max"][0] = 2
    seeds["gltf-sparse-accessor.gltf"] = as_gltf_embedded(
        gltf_doc(b, [{"primitives": [prim]}], [{"mesh": 0}]), b)

    # Two scenes (the second is the default), cameras of both types, a node hierarchy with
    # matrix and TRS transforms, punctual lights and material extensions.
    b = Builder()
    prim = quad(b)
    nodes = [
        {"name": "root", "children": [1, 2], "rotation": [0, 0.3826834, 0, 0.9238795],
         "scale": [2, 2, 2]},
        {"name": "matrix child", "mesh": 0,
         "matrix": [1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, -1, 0, 1]},
        {"name": "trs child", "mesh": 0, "translation": [0, 1, -1], "children": [3]},
        {"name": "grandchild light", "translation": [0, 2, 0],
         "extensions": {"KHR_lights_punctual": {"light": 0}}},
        {"name": "ortho camera", "camera": 1, "translation": [0, 0, 5]},
        {"name": "perspective camera", "camera": 0,
         "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0.5, 6, 1]},
        {"name": "spot", "rotation": [-0.7071068, 0, 0, 0.7071068], "translation": [0, 3, 0],
         "extensions": {"KHR_lights_punctual": {"light": 1}}},
        {"name": "other scene", "mesh": 0},
    ]
    doc = gltf_doc(b, [{"primitives": [prim]}], nodes, {
        "scene": 1,
        "scenes": [{"name": "unused", "nodes": [7]}, {"name": "main", "nodes": [0, 4, 5, 6]}],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.05, "zfar": 100}},
                    {"type": "orthographic",
                     "orthographic": {"xmag": 2, "ymag": 2, "znear": 0.1, "zfar": 50}}],
        "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_emissive_strength",
                           "KHR_materials_ior", "KHR_materials_transmission"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "point", "color": [1, 0.9, 0.8], "intensity": 20, "range": 10},
            {"type": "spot", "intensity": 50,
             "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.6}}]}},
        "materials": [{"emissiveFactor": [1, 1, 1],
                       "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4},
                                      "KHR_materials_ior": {"ior": 1.33},
                                      "KHR_materials_transmission": {"transmissionFactor": 0.9}}}]})
    seeds["gltf-scenes-cameras-hierarchy.gltf"] = as_gltf_embedded(doc, b)

    # No "scene" and no "scenes": the roots are the nodes nobody lists as a child.
    b = Builder()
    prim = quad(b, UINT32)
    doc = gltf_doc(b, [{"primitives": [prim]}],
                   [{"children": [1], "translation": [0, 0, -1]}, {"mesh": 0}, camera_node()])
    del doc["scene"], doc["scenes"]
    seeds["gltf-no-scenes.gltf"] = as_gltf_embedded(doc, b)

    # Instances: a mesh two nodes share (one mirrored), and EXT_mesh_gpu_instancing with
    # float translations and scales and normalized short rotations.
    b = Builder()
    prim = quad(b)
    tr = b.floats([0, 0, 0, 1, 0, 0, 2, 0.5, 0], "VEC3", 3)
    sc = b.floats([1, 1, 1, 0.5, 2, 1, 1, 1, 1], "VEC3", 3)
    rot = b.accessor(b.view(struct.pack("<12h", 0, 0, 0, 32767, 0, 0, 23170, 23170,
                                        0, 23170, 0, 23170)), SHORT, 3, "VEC4", normalized=True)
    nodes = [{"mesh": 0, "translation": [0, 0, -1]}, {"mesh": 0, "scale": [-1, 1, 1]},
             {"mesh": 0, "extensions": {"EXT_mesh_gpu_instancing": {
                 "attributes": {"TRANSLATION": tr, "ROTATION": rot, "SCALE": sc}}}},
             camera_node()]
    doc = gltf_doc(b, [{"primitives": [prim]}], nodes,
                   {"extensionsUsed": ["EXT_mesh_gpu_instancing"]})
    seeds["gltf-instances.gltf"] = as_gltf_embedded(doc, b)

    # GLB: the clearcoat, specular and sheen layers with every one of their textures (the
    # PNG in a bufferView), one of them through KHR_texture_transform on TEXCOORD_1.
    b = Builder()
    prim = quad(b)
    prim["attributes"]["TEXCOORD_1"] = prim["attributes"]["TEXCOORD_0"]
    image_view = b.view(texture_png)
    layers = ["KHR_materials_clearcoat", "KHR_materials_specular", "KHR_materials_sheen",
              "KHR_texture_transform"]
    doc = gltf_doc(b, [{"primitives": [prim]}], [{"mesh": 0}, camera_node()], {
        "extensionsUsed": layers,
        "images": [{"bufferView": image_view, "mimeType": "image/png"}],
        "textures": [{"source": 0}],
        "materials": [{"name": "layered", "normalTexture": {"index": 0},
                       "extensions": {
            "KHR_materials_clearcoat": {
                "clearcoatFactor": 1, "clearcoatRoughnessFactor": 0.3,
                "clearcoatTexture": {"index": 0},
                "clearcoatRoughnessTexture": {"index": 0, "texCoord": 1},
                "clearcoatNormalTexture": {"index": 0, "scale": 0.5}},
            "KHR_materials_specular": {
                "specularFactor": 0.5, "specularColorFactor": [1, 0.8, 0.6],
                "specularTexture": {"index": 0}, "specularColorTexture": {"index": 0}},
            "KHR_materials_sheen": {
                "sheenColorFactor": [0.5, 0.9, 0.5], "sheenRoughnessFactor": 0.4,
                "sheenColorTexture": {"index": 0},
                "sheenRoughnessTexture": {"index": 0, "extensions": {"KHR_texture_transform": {
                    "offset": [0.5, 0], "rotation": 0.3, "scale": [2, 2], "texCoord": 1}}}}}}]})
    doc["buffers"][0]["byteLength"] = len(b.data)
    seeds["glb-layer-textures.glb"] = as_glb(doc, b.data)

    # A camera on an animated rig: the rig turns (LINEAR rotation, normalized shorts), the
    # camera slides (CUBICSPLINE translation) and steps its scale (STEP); the read samples
    # every frame of the clip.
    b = Builder()
    prim = quad(b)

    def keys(times):
        return b.accessor(b.view(struct.pack("<%df" % len(times), *times)), F32, len(times),
                          "SCALAR", bounds=([min(times)], [max(times)]))

    def vectors(values, kind, per):
        return b.accessor(b.view(struct.pack("<%df" % len(values), *values)), F32,
                          len(values) // per, kind)

    turn = b.accessor(b.view(struct.pack("<8h", 0, 0, 0, 32767, 0, 23170, 0, 23170)), SHORT, 2,
                      "VEC4", normalized=True)
    samplers = [{"input": keys([0, 1]), "output": turn},
                {"input": keys([0, 0.5, 2]), "interpolation": "CUBICSPLINE",
                 "output": vectors([1, 0, 0, 0, 0, 4, 1, 0, 0] + [1, 0, 0, 1, 0, 4, 1, 0, 0] +
                                   [1, 0, 0, 2, 1, 4, 1, 0, 0], "VEC3", 3)},
                {"input": keys([0, 1]), "interpolation": "STEP",
                 "output": vectors([1, 1, 1, 2, 2, 2], "VEC3", 3)}]
    channels = [{"sampler": 0, "target": {"node": 1, "path": "rotation"}},
                {"sampler": 1, "target": {"node": 2, "path": "translation"}},
                {"sampler": 2, "target": {"node": 2, "path": "scale"}}]
    nodes = [{"mesh": 0}, {"children": [2]}, camera_node()]
    doc = gltf_doc(b, [{"primitives": [prim]}], nodes,
                   {"animations": [{"samplers": samplers, "channels": channels}]})
    doc["scenes"] = [{"nodes": [0, 1]}]
    seeds["gltf-camera-animation.gltf"] = as_gltf_embedded(doc, b)
    return seeds


def as_gltf_embedded(doc, b):
    doc["buffers"] = [{"byteLength": len(b.data),
                       "uri": data_uri("application/octet-stream", bytes(b.data))}]
    return as_gltf(doc)


# --------------------------------------------------------------------------------------
# SDF scenes for fuzz_sdf: every node kind, with transforms, materials, smooth operators,
# both Bezier methods, bounds and both normal estimates, a few nodes per scene so that the
# mutations stay far below the node limit.

def sdf_scene(objects):
    doc = {"camera": {"position": [0, 1, -4], "look_at": [0, 0, 0]},
           "film": {"width": 8, "height": 8, "spp": 1},
           "integrator": {"type": "whitted"},
           "materials": {"a": {"type": "diffuse", "albedo": [0.7, 0.6, 0.5]},
                         "b": {"type": "mirror"}, "c": {"type": "glass"}},
           "sdf": objects}
    return json.dumps(doc, indent=1).encode()


def sdf_seeds():
    leaf = {
        "sphere": {"radius": 0.5},
        "box": {"half_size": [0.4, 0.3, 0.2]},
        "rounded_box": {"half_size": [0.4, 0.3, 0.2], "radius": 0.05},
        "cylinder": {"radius": 0.2},
        "capped_cylinder": {"radius": 0.2, "half_height": 0.6},
        "torus": {"major_radius": 0.6, "minor_radius": 0.15},
        "capsule": {"a": [-0.5, 0, 0], "b": [0.5, 0, 0], "radius": 0.1},
        "cone": {"radius": 0.4, "height": 0.8},
        "plane": {"normal": [0, 1, 0], "offset": 0.5},
        "ellipsoid": {"radii": [0.5, 0.3, 0.4]},
        "octahedron": {"size": 0.5},
    }
    unbounded = {"cylinder", "plane"}
    seeds = {}
    for kind, params in leaf.items():
        obj = {"material": "a", "root": dict({"type": kind}, **params)}
        if kind in unbounded:
            obj["bounds"] = {"min": [-1, -1, -1], "max": [1, 1, 1]}
        seeds["sdf-leaf-%s.json" % kind.replace("_", "-")] = sdf_scene([obj])
    sphere = {"type": "sphere", "radius": 0.3}
    boxed = {"type": "box", "half_size": [0.3, 0.3, 0.3],
             "transform": {"translate": [0.2, 0, 0], "rotate": [0, 30, 0]}}
    for op in ("union", "intersection", "difference"):
        seeds["sdf-%s.json" % op] = sdf_scene(
            [{"material": "a", "root": {"type": op, "children": [sphere, dict(boxed, material="b")]}}])
        seeds["sdf-smooth-%s.json" % op] = sdf_scene(
            [{"material": "a", "normals": "central",
              "root": {"type": "smooth_" + op, "radius": 0.1, "children": [sphere, boxed]}}])
    unary = {
        "twist": {"rate": 1.5}, "bend": {"rate": 0.5}, "round": {"radius": 0.05},
        "onion": {"thickness": 0.02}, "displace": {"amplitude": 0.05, "frequency": 4},
        "repeat": {"period": [1, 0, 1]}, "repeat_limited": {"period": [0.8, 0, 0], "copies": [2, 0, 0]},
    }
    for op, params in unary.items():
        obj = {"material": "a", "root": dict({"type": op, "child": boxed}, **params)}
        if op == "repeat":
            obj["bounds"] = {"min": [-2, -1, -2], "max": [2, 1, 2]}
        seeds["sdf-%s.json" % op.replace("_", "-")] = sdf_scene([obj])
    curve = [[-1, 0, 0], [-0.3, 1, 0], [0.3, -1, 0], [1, 0, 0]]
    seeds["sdf-bezier.json"] = sdf_scene([
        {"material": "a", "root": {"type": "bezier", "points": curve, "radius": 0.1, "segments": 12}},
        {"material": "b", "lipschitz": 1.5, "root": {"type": "bezier", "points": curve, "radius": 0.05,
                                                    "method": "adaptive", "max_depth": 5, "flatness": 0.01,
                                                    "transform": {"scale": [1, 2, 1]}}}])
    return seeds

# --------------------------------------------------------------------------------------
# Mesh files for fuzz_mesh: OBJ (triangles, quads, a concave polygon, negative and
# slashed indices, texture coordinates, normals, groups and materials), PLY (ASCII and
# binary little- and big-endian, with normals, texture coordinates and polygons) and STL
# (ASCII and binary).

def mesh_seeds():
    seeds = {}
    seeds["quad.obj"] = b"""# a quad and a triangle
o shape
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0.5 2 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
f 1/1/1 2/2/1 3/3/1 4/4/1
f -3//1 -2//1 -1//1
"""
    seeds["concave.obj"] = b"""mtllib missing.mtl
g arrow
usemtl paint
v 0 0 0
v 4 0 0
v 4 4 0
v 2 1 0
v 0 4 0
f 1 2 3 4 5
l 1 2
p 3
"""
    # An OBJ that is its own MTL (fuzz_mesh writes each OBJ input as input.mtl too): the
    # OBJ reader skips the material lines, the MTL reader the geometry.
    seeds["self-mtl.obj"] = b"""mtllib input.mtl
newmtl red
Kd 0.8 0.1 0.1
Ke 1 0.5 0.25
d 0.5
newmtl plain
Ka 0 0 0
o first
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 1 0
vt 1 1
vn 0 0 1
usemtl red
f 1/1/1 2/2/1 3/3/1
usemtl plain
f 1//1 3//1 4//1
g second
usemtl nothing
f 1 2 4
usemtl red
f 2/2 3/3 4/1
"""
    seeds["textured-mtl.obj"] = b"""mtllib input.mtl
newmtl painted
Kd 1 1 1
map_Kd -s 2 2 1 texture.png
v 0 0 0
v 1 0 0
v 0 1 0
vt 0 0
vt 1 0
vt 0 1
usemtl painted
f 1/1 2/2 3/3
"""
    ply_header = ("ply\nformat %s 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                  "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
                  "property float s\nproperty float t\nelement face 2\n"
                  "property list uchar int vertex_indices\nend_header\n")
    verts = [(0, 0, 0, 0, 0, 1, 0, 0), (1, 0, 0, 0, 0, 1, 1, 0), (1, 1, 0, 0, 0, 1, 1, 1),
             (0, 1, 0, 0, 0, 1, 0, 1)]
    faces = [(0, 1, 2), (0, 2, 3)]
    text = ply_header % "ascii"
    text += "".join(" ".join(str(v) for v in vert) + "\n" for vert in verts)
    text += "".join("3 " + " ".join(str(i) for i in f) + "\n" for f in faces)
    seeds["quad-ascii.ply"] = text.encode()
    for order, name in (("<", "binary_little_endian"), (">", "binary_big_endian")):
        blob = (ply_header % name).encode()
        blob += b"".join(struct.pack(order + "8f", *vert) for vert in verts)
        blob += b"".join(struct.pack(order + "B3i", 3, *f) for f in faces)
        seeds["quad-%s.ply" % name.split("_")[1]] = blob
    seeds["pentagon.ply"] = (b"ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\n"
                             b"property float y\nproperty float z\nelement face 1\n"
                             b"property list uchar int vertex_indices\nend_header\n"
                             b"0 0 0\n4 0 0\n4 4 0\n2 1 0\n0 4 0\n5 0 1 2 3 4\n")
    # Elements and properties the reader reads past: colours, a per-face uv list, an edge
    # element, integer positions of every width, and vertex_index for the corner list.
    seeds["extras.ply"] = (b"ply\nformat ascii 1.0\ncomment extras\nobj_info none\n"
                           b"element vertex 3\nproperty short x\nproperty int8 y\nproperty double z\n"
                           b"property uchar red\nproperty uint16 green\nproperty uint blue\n"
                           b"property float texture_u\nproperty float texture_v\n"
                           b"element face 1\nproperty list int8 uint vertex_index\n"
                           b"property list uchar float texcoord\nelement edge 1\n"
                           b"property int vertex1\nproperty int32 vertex2\nend_header\n"
                           b"0 0 0 255 0 0 0 0\n1 0 0 0 65535 0 1 0\n0 1 0.5 0 0 4294967295 0 1\n"
                           b"3 0 1 2 6 0 0 1 0 0 1\n0 1\n")
    order = "<"
    blob = (b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n"
            b"property double y\nproperty double z\nproperty uchar alpha\nelement face 1\n"
            b"property list ushort ushort vertex_indices\nelement material 1\nproperty float ambient\n"
            b"end_header\n")
    for v in ((0, 0, 0), (1, 0, 0), (0, 1, 0)):
        blob += struct.pack(order + "3dB", *v, 7)
    blob += struct.pack(order + "4H", 3, 0, 1, 2) + struct.pack(order + "f", 0.5)
    seeds["doubles-little.ply"] = blob
    def ascii_solid(name, normal, corners):
        text = "solid %s\nfacet normal %s\n outer loop\n" % (name, normal)
        text += "".join("  vertex %s\n" % c for c in corners)
        return (text + " endloop\nendfacet\nendsolid %s\n" % name).encode()
    seeds["two-solids.stl"] = (ascii_solid("one", "0 0 0", ["0 0 0", "1 0 0", "0 1 0"]) +
                               ascii_solid("two", "0 0 1", ["0 0 1", "1e1 0 1", "0 -1.5e0 1"]))
    seeds["tri-ascii.stl"] = ascii_solid("tri", "0 0 1", ["0 0 0", "1 0 0", "0 1 0"])
    tris = [((0, 0, 1), (0, 0, 0), (1, 0, 0), (0, 1, 0)),
            ((0, 0, 1), (1, 0, 0), (1, 1, 0), (0, 1, 0))]
    blob = b"binary stl seed".ljust(80, b"\0") + struct.pack("<I", len(tris))
    for t in tris:
        blob += struct.pack("<12fH", *(c for v in t for c in v), 0)
    seeds["quad-binary.stl"] = blob
    return seeds


def bpt_patch(points, degrees="3 3"):
    return degrees + "\n" + "".join("%g %g %g\n" % tuple(p) for p in points)


def bpt_seeds():
    """Bezier patch files: one flat patch; two sharing an edge with a comment; a patch with
    a collapsed edge (the teapot's lid top); a curved patch in scientific notation."""
    flat = [(i, j, 0) for j in range(4) for i in range(4)]
    bump = [(i, j, 1 if 0 < i < 3 and 0 < j < 3 else 0) for j in range(4) for i in range(4)]
    moved = [(x + 3, y, z) for x, y, z in bump]
    pole = [(0, 0, 2)] * 4 + [(i, j, 2 - j / 2.0) for j in range(1, 4) for i in range(4)]
    curved = [(i * 1e-1, j * 1e-1, (i - 1.5) ** 2 * 1e-2) for j in range(4) for i in range(4)]
    return {
        "flat.bpt": ("1\n" + bpt_patch(flat)).encode(),
        "pair.bpt": ("# two patches that share an edge\n2\n" + bpt_patch(bump) +
                     bpt_patch(moved)).encode(),
        "pole.bpt": ("1\n" + bpt_patch(pole)).encode(),
        "curved.bpt": ("1\n" + "\n".join(
            "3 3" if k == 0 else "%e %e %e" % curved[k - 1] for k in range(17)) + "\n").encode(),
    }


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "corpus")
    exrs = exr_seeds()
    texture = dict(png_seeds())
    texture.update(exrs)
    jpegs = jpeg_seeds()
    if jpegs is None:
        print("make_seeds: cjpeg not found; JPEG seeds left as they are", file=sys.stderr)
    else:
        texture.update(jpegs)
    corpora = {"gltf": gltf_seeds(), "texture": texture, "exr": exrs, "sdf": sdf_seeds(),
               "mesh": mesh_seeds(), "bpt": bpt_seeds()}
    for target, seeds in corpora.items():
        for name, data in sorted(seeds.items()):
            write(os.path.join(out, target, name), data)
        print("make_seeds: %d %s seeds, %d bytes" % (len(seeds), target,
                                                      sum(len(d) for d in seeds.values())))


if __name__ == "__main__":
    main()
