#!/usr/bin/env python3
"""Renders external references for Lantern scenes with Mitsuba 3, a renderer that shares no
code with Lantern (tests/reference/README.md says how the references are used).

A Lantern JSON scene is translated into a Mitsuba 3 scene, feature by feature, only where
the two renderers define the feature the same way; anything else (Phong, Gooch, procedural
textures, metal_rough other than a white metal, spot falloff exponents, mesh files, SDFs,
other integrators) is refused with a message naming the scene and the key, so that a
reference never silently renders something else. The conventions that differ are
converted here:

  camera      Lantern's vertical field of view 2 atan(1 / plane_distance) -> perspective
              (or thinlens) with fov_axis "y"; look_at(position, position + direction, up)
  textures    image textures (without mip-maps) with their wrap mode (one for both axes), filter and uv
              transform (Mitsuba's to_uv)
  film        box pixel filter (Lantern's jittered samples are uniform over the pixel)
  max_depth   Lantern counts bounces (1 = direct light); Mitsuba counts path segments
              (2 = direct light), so Mitsuba's is Lantern's + 1
  surfaces    Lantern's reflective materials reflect on both sides: twosided wrappers
  glass       dielectric / roughdielectric (GGX, alpha = roughness^2), tint on
              transmission only (specular_transmittance), reflection untinted
  mirror      conductor with material "none" (reflectance 1) times the albedo
  metal_rough metallic 1 with a white base colour: Schlick's Fresnel with F0 = 1 is 1, so
              it is roughconductor "none" (GGX, alpha = roughness^2)
  environment Lantern's bilinear lookup in its own (u, v) layout, resampled into Mitsuba's
              layout on a grid that makes Mitsuba's interpolation equal Lantern's
              (environment_for_mitsuba)
  spot        Mitsuba's spot ramps between beam_width and cutoff_angle; the reference uses a
              ramp 0.01 degree wide at Lantern's hard cone_angle (exponent 0 only)

Each reference is the mean of P independent passes of S samples per pixel (Mitsuba's
independent sampler, seeds 0..P-1); the EXR holds the mean as R, G, B and the variance of
that mean, estimated from the spread of the passes, as variance.R, variance.G, variance.B.
Its header records the passes and samples (lantern:passes, lantern:pass_spp).

Needs: a virtual environment with `pip install mitsuba==3.9.1 numpy` (the scalar_rgb
variant; the LLVM variants do not load on machines without LLVM). Not used by CI.

Usage: mitsuba_reference.py [--passes P] [--spp S] [--out DIR] SCENE.json...
"""

import argparse
import json
import math
import os
import sys
import tempfile

import numpy as np

import mitsuba as mi

mi.set_variant("scalar_rgb")
from mitsuba import ScalarTransform4f as T  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from reference_exr import render_reference  # noqa: E402


class Untranslatable(Exception):
    pass


def refuse(where, what):
    raise Untranslatable(f"at {where}: {what}")


def vec3(v, where):
    if not (isinstance(v, list) and len(v) == 3):
        refuse(where, "expected three numbers")
    return [float(x) for x in v]


def colour(v, where):
    if isinstance(v, (int, float)):
        return [float(v)] * 3
    return vec3(v, where)


def normalize(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def check_keys(obj, allowed, where):
    for k in obj:
        if k not in allowed:
            refuse(f"{where}.{k}", "not translated to Mitsuba (no exact equivalent here)")


# ---- transforms: M = T R S, R = Rz Ry Rx (degrees), or a column-major matrix ----

def transform_matrix(t, where):
    if t is None:
        return np.identity(4)
    if "matrix" in t:
        m = np.array(t["matrix"], dtype=float).reshape(4, 4).T
        return m
    s = t.get("scale", 1)
    s = [float(s)] * 3 if isinstance(s, (int, float)) else vec3(s, where + ".scale")
    rx, ry, rz = [math.radians(a) for a in t.get("rotate", [0, 0, 0])]
    tr = t.get("translate", [0, 0, 0])
    Rx = np.array([[1, 0, 0], [0, math.cos(rx), -math.sin(rx)], [0, math.sin(rx), math.cos(rx)]])
    Ry = np.array([[math.cos(ry), 0, math.sin(ry)], [0, 1, 0], [-math.sin(ry), 0, math.cos(ry)]])
    Rz = np.array([[math.cos(rz), -math.sin(rz), 0], [math.sin(rz), math.cos(rz), 0], [0, 0, 1]])
    m = np.identity(4)
    m[:3, :3] = Rz @ Ry @ Rx @ np.diag(s)
    m[:3, 3] = tr
    return m


def apply(m, p):
    return list((m @ np.array([p[0], p[1], p[2], 1.0]))[:3])


def lantern_environment_lookup(img, u, v):
    """Lantern's environment lookup (shaders/shared/integrators/environment.h): bilinear
    between texel centres ((i + 0.5) / W, (j + 0.5) / H), wrapping in u, clamped in v."""
    h, w = img.shape[:2]
    px = u * w - 0.5
    py = v * h - 0.5
    x0 = np.floor(px).astype(int)
    y0 = np.floor(py).astype(int)
    fx = (px - x0)[None, :, None]
    fy = (py - y0)[:, None, None]
    xa, xb = x0 % w, (x0 + 1) % w
    ya, yb = np.clip(y0, 0, h - 1), np.clip(y0 + 1, 0, h - 1)
    top = img[ya][:, xa] * (1 - fx) + img[ya][:, xb] * fx
    bottom = img[yb][:, xa] * (1 - fx) + img[yb][:, xb] * fx
    return top * (1 - fy) + bottom * fy


def environment_for_mitsuba(lantern, ku=5, qv=2):
    """Lantern's environment map in Mitsuba's layout. Mitsuba's envmap also interpolates
    bilinearly, but centres its columns at u_M = (i + 0.5) / W with u_M = u - 0.5 (its
    u = atan2(x, -z) / 2 pi against Lantern's 0.5 + that), and its rows at j / (H - 1) (the
    first and last rows on the poles). The image handed to it samples Lantern's lookup on a
    finer grid whose lines include every line through Lantern's texel centres (where its
    interpolant has kinks): ku (odd) columns per Lantern column, 2 qv rows per Lantern row
    plus one. Mitsuba's bilinear interpolation of those samples is then Lantern's own,
    exactly."""
    h, w = lantern.shape[:2]
    ww, hh = ku * w, 2 * qv * h + 1
    u = ((np.arange(ww) + 0.5) / ww + 0.5) % 1.0
    v = np.arange(hh) / (hh - 1)
    return np.ascontiguousarray(lantern_environment_lookup(lantern, u, v).astype(np.float32))


def uv_transform(t, where):
    """Lantern's (and glTF's KHR_texture_transform) T(offset) R(rotation) S(scale), rotation
    in degrees: u' = cos r sx u + sin r sy v + ox, v' = -sin r sx u + cos r sy v + oy."""
    check_keys(t, {"offset", "rotation", "scale"}, where)
    ox, oy = t.get("offset", [0, 0])
    r = math.radians(float(t.get("rotation", 0)))
    sc = t.get("scale", 1)
    sx, sy = (sc, sc) if isinstance(sc, (int, float)) else sc
    c, s = math.cos(r), math.sin(r)
    return mi.ScalarTransform3f([[c * sx, s * sy, ox], [-s * sx, c * sy, oy], [0, 0, 1]])


# ---- the scene ----

class Translator:
    def __init__(self, path):
        self.path = path
        self.dir = os.path.dirname(os.path.abspath(path))
        with open(path) as f:
            self.doc = json.load(f)
        self.tmp = tempfile.mkdtemp(prefix="lantern-mitsuba-")
        self.textures = {}

    def file(self, name):
        return name if os.path.isabs(name) else os.path.join(self.dir, name)

    def camera(self, film):
        c = self.doc.get("camera", {})
        check_keys(c, {"position", "direction", "look_at", "up", "plane_distance", "fov",
                       "aperture_radius", "focus_distance"}, "camera")
        pos = vec3(c.get("position", [0, 0, 0]), "camera.position")
        if "look_at" in c:
            target = vec3(c["look_at"], "camera.look_at")
            direction = normalize(sub(target, pos))
            default_focus = math.sqrt(sum(x * x for x in sub(target, pos)))
        else:
            direction = normalize(vec3(c.get("direction", [0, 0, 1]), "camera.direction"))
            default_focus = 1.0
        up = vec3(c.get("up", [0, 1, 0]), "camera.up")
        if "fov" in c:
            fov = float(c["fov"])
        else:
            fov = math.degrees(2 * math.atan(1 / float(c.get("plane_distance", 2))))
        aperture = float(c.get("aperture_radius", 0))
        cam = {
            "to_world": T().look_at(origin=pos, target=add(pos, direction), up=up),
            "fov": fov,
            "fov_axis": "y",
            "near_clip": 1e-4,
            "far_clip": 1e7,
            "film": film,
        }
        if aperture > 0:
            cam["type"] = "thinlens"
            cam["aperture_radius"] = aperture
            cam["focus_distance"] = float(c.get("focus_distance", default_focus))
        else:
            cam["type"] = "perspective"
        return cam

    def texture(self, name, where, as_colour):
        tex = self.doc.get("textures", {}).get(name)
        if tex is None:
            refuse(where, f"unknown texture '{name}'")
        twhere = f"textures.{name}"
        if tex.get("type") != "image":
            refuse(twhere + ".type", "only image textures are translated (Mitsuba's procedural "
                   "textures are not Lantern's)")
        check_keys(tex, {"type", "file", "srgb", "wrap", "filter", "uv_transform", "mipmaps"},
                   twhere)
        if tex.get("mipmaps", True) and tex.get("filter", "linear") != "nearest":
            refuse(twhere + ".mipmaps", "Mitsuba 3's bitmap has no mip-maps: give the image "
                   '"mipmaps": false (or the nearest filter)')
        f = self.file(tex["file"])
        srgb = tex.get("srgb", as_colour and not f.lower().endswith(".exr"))
        wrap = tex.get("wrap", "repeat")
        if isinstance(wrap, list):
            if wrap[0] != wrap[1]:
                refuse(twhere + ".wrap", "Mitsuba's bitmap has one wrap mode for both axes")
            wrap = wrap[0]
        d = {"type": "bitmap", "filename": f, "raw": not srgb,
             "filter_type": "nearest" if tex.get("filter", "linear") == "nearest" else "bilinear",
             "wrap_mode": wrap}
        if "uv_transform" in tex:
            d["to_uv"] = uv_transform(tex["uv_transform"], twhere + ".uv_transform")
        return d

    def colour_or_texture(self, m, where, default):
        albedo = colour(m.get("albedo", default), where + ".albedo")
        if "base_color_texture" not in m:
            return {"type": "rgb", "value": albedo}
        tex = self.texture(m["base_color_texture"], where + ".base_color_texture", True)
        if albedo == [1.0, 1.0, 1.0]:
            return tex
        refuse(where + ".albedo", "a texture times an albedo other than 1 is not translated")

    def bsdf(self, name, m):
        where = f"materials.{name}"
        t = m.get("type")
        common = {"type", "albedo", "emission", "two_sided"}
        if t == "diffuse":
            check_keys(m, common | {"base_color_texture"}, where)
            return {"type": "twosided",
                    "bsdf": {"type": "diffuse",
                             "reflectance": self.colour_or_texture(m, where, [0.8] * 3)}}
        if t == "mirror":
            check_keys(m, common, where)
            return {"type": "twosided",
                    "bsdf": {"type": "conductor", "material": "none",
                             "specular_reflectance": {"type": "rgb", "value":
                                                      colour(m.get("albedo", [1, 1, 1]), where)}}}
        if t == "glass":
            check_keys(m, common | {"ior", "roughness"}, where)
            ior = float(m.get("ior", 1.5))
            r = float(m.get("roughness", 0))
            b = {"int_ior": ior, "ext_ior": 1.0,
                 "specular_transmittance": {"type": "rgb", "value":
                                            colour(m.get("albedo", [1, 1, 1]), where)}}
            if r < 0.02:  # Lantern's SMOOTH_ROUGHNESS
                b["type"] = "dielectric"
            else:
                b.update({"type": "roughdielectric", "distribution": "ggx", "alpha": r * r})
            return b
        if t == "metal_rough":
            check_keys(m, common | {"roughness", "metallic"}, where)
            if float(m.get("metallic", 0)) != 1 or colour(m.get("albedo", [0.8] * 3), where) != [1.0] * 3:
                refuse(where, "metal_rough is translated only as a white metal (metallic 1, albedo "
                       "[1, 1, 1]): its Schlick Fresnel is then 1, Mitsuba's conductor 'none'")
            r = float(m.get("roughness", 0.5))
            return {"type": "twosided",
                    "bsdf": {"type": "roughconductor", "material": "none", "distribution": "ggx",
                             "alpha": max(r * r, 1e-4)}}
        refuse(where + ".type", f"material type '{t}' has no exact Mitsuba equivalent")

    def emitter(self, m, where):
        e = colour(m.get("emission", [0, 0, 0]), where + ".emission")
        if max(e) <= 0:
            return None
        if m.get("two_sided", False):
            refuse(where + ".two_sided", "two-sided emitters are not translated")
        return {"type": "area", "radiance": {"type": "rgb", "value": e}}

    def mesh(self, name, positions, uvs, material):
        faces = [(0, 1, 2)] if len(positions) == 3 else [(0, 1, 2), (0, 2, 3)]
        props = mi.Properties()
        props["bsdf"] = self.bsdfs[material]
        if self.emitters.get(material) is not None:
            props["emitter"] = mi.load_dict(self.emitters[material])
        mesh = mi.Mesh(name, len(positions), len(faces), props=props,
                       has_vertex_normals=False, has_vertex_texcoords=True)
        params = mi.traverse(mesh)
        params["vertex_positions"] = [x for p in positions for x in p]
        params["faces"] = [i for f in faces for i in f]
        # Both put (u, v) = (0, 0) at the image's top-left corner (checked by a probe render).
        params["vertex_texcoords"] = [float(x) for uv in uvs for x in uv]
        params.update()
        return mesh

    def shapes(self):
        out = {}
        for i, s in enumerate(self.doc.get("shapes", [])):
            where = f"shapes[{i}]"
            t = s.get("type")
            material = s.get("material")
            if material not in self.bsdfs:
                refuse(where + ".material", f"unknown material '{material}'")
            m = transform_matrix(s.get("transform"), where + ".transform")
            if t == "sphere":
                check_keys(s, {"type", "name", "material", "center", "radius", "transform"}, where)
                c = apply(m, vec3(s["center"], where + ".center"))
                scale = abs(np.linalg.det(m[:3, :3])) ** (1 / 3)
                d = {"type": "sphere", "center": c, "radius": float(s["radius"]) * scale,
                     "bsdf": self.bsdfs[material]}
                if self.emitters.get(material) is not None:
                    d["emitter"] = self.emitters[material]
                out[f"shape{i}"] = d
            elif t in ("quad", "triangle"):
                key = "corners" if t == "quad" else "vertices"
                check_keys(s, {"type", "name", "material", key, "transform"}, where)
                pts = [apply(m, vec3(p, f"{where}.{key}[{j}]")) for j, p in enumerate(s[key])]
                if np.linalg.det(m[:3, :3]) < 0:
                    refuse(where + ".transform", "mirroring transforms are not translated")
                uvs = [(0, 0), (1, 0), (1, 1), (0, 1)] if t == "quad" else [(0, 0), (1, 0), (0, 1)]
                out[f"shape{i}"] = self.mesh(s.get("name", where), pts, uvs, material)
            else:
                refuse(where + ".type", f"shape type '{t}' is not translated")
        return out

    def lights(self):
        out = {}
        for i, l in enumerate(self.doc.get("lights", [])):
            where = f"lights[{i}]"
            t = l.get("type")
            if t == "point":
                check_keys(l, {"type", "position", "intensity"}, where)
                out[f"light{i}"] = {"type": "point", "position": vec3(l["position"], where),
                                    "intensity": {"type": "rgb", "value":
                                                  colour(l.get("intensity", 1), where)}}
            elif t == "spot":
                check_keys(l, {"type", "position", "direction", "intensity", "exponent",
                               "cone_angle"}, where)
                if float(l.get("exponent", 0)) != 0:
                    refuse(where + ".exponent", "Mitsuba's spot has no cos^m falloff")
                if "cone_angle" not in l:
                    refuse(where, "a spot without cone_angle is not translated")
                p = vec3(l["position"], where)
                cone = float(l["cone_angle"])
                out[f"light{i}"] = {
                    "type": "spot",
                    "to_world": T().look_at(origin=p, target=add(p, vec3(l["direction"], where)),
                                            up=[0.0, 1.0, 0.0] if abs(normalize(l["direction"])[1]) < 0.99
                                            else [1.0, 0.0, 0.0]),
                    "intensity": {"type": "rgb", "value": colour(l.get("intensity", 1), where)},
                    "cutoff_angle": cone, "beam_width": cone - 0.01}
            elif t == "directional":
                check_keys(l, {"type", "direction", "irradiance", "intensity"}, where)
                e = l.get("irradiance", l.get("intensity", 1))
                out[f"light{i}"] = {"type": "directional",
                                    "direction": vec3(l["direction"], where),
                                    "irradiance": {"type": "rgb", "value": colour(e, where)}}
            else:
                refuse(where + ".type", f"light type '{t}' is not translated")
        return out

    def environment(self):
        if "environment" in self.doc:
            e = self.doc["environment"]
            check_keys(e, {"file", "intensity"}, "environment")
            src = self.file(e["file"])
            lantern = np.array(mi.Bitmap(src).convert(mi.Bitmap.PixelFormat.RGB,
                                                      mi.Struct.Type.Float32, False))
            resampled = os.path.join(self.tmp, "environment.exr")
            mi.Bitmap(environment_for_mitsuba(lantern)).write(resampled)
            return {"type": "envmap", "filename": resampled, "scale": float(e.get("intensity", 1))}
        bg = colour(self.doc.get("background", [0, 0, 0]), "background")
        if max(bg) <= 0:
            return None
        return {"type": "constant", "radiance": {"type": "rgb", "value": bg}}

    def scene(self, spp, seed):
        doc = self.doc
        check_keys(doc, {"description", "camera", "film", "integrator", "background",
                         "environment", "textures", "materials", "shapes", "lights"}, "scene")
        f = doc.get("film", {})
        check_keys(f, {"width", "height", "resolution", "spp", "seed"}, "film")
        w, h = f.get("resolution", [f.get("width", 256), f.get("height", 256)])
        integ = doc.get("integrator", "path")
        if isinstance(integ, str):
            integ = {"type": integ}
        if integ.get("type", "path") != "path":
            refuse("integrator.type", "only the path tracer has a Mitsuba reference")
        check_keys(integ, {"type", "max_depth"}, "integrator")
        film = {"type": "hdrfilm", "width": int(w), "height": int(h), "rfilter": {"type": "box"},
                "pixel_format": "rgb", "component_format": "float32"}
        cam = self.camera(film)
        cam["sampler"] = {"type": "independent", "sample_count": spp, "seed": seed}
        self.bsdfs = {}
        self.emitters = {}
        for name, m in doc.get("materials", {}).items():
            self.bsdfs[name] = mi.load_dict(self.bsdf(name, m))
            self.emitters[name] = self.emitter(m, f"materials.{name}")
        scene = {"type": "scene",
                 "integrator": {"type": "path", "max_depth": int(integ.get("max_depth", 8)) + 1,
                                "hide_emitters": False},
                 "camera": cam}
        scene.update(self.shapes())
        scene.update(self.lights())
        env = self.environment()
        if env is not None:
            scene["environment"] = env
        return scene


def render_scene_reference(path, out_dir, passes, spp):
    tr = Translator(path)
    name = os.path.splitext(os.path.basename(path))[0]
    render_reference(name, lambda p: mi.render(mi.load_dict(tr.scene(spp, p)), spp=spp, seed=p),
                     passes, spp, os.path.join(out_dir, name + ".exr"),
                     f"Mitsuba {mi.__version__} scalar_rgb", os.path.basename(path))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--passes", type=int, default=16, help="independent passes (default 16)")
    ap.add_argument("--spp", type=int, default=256, help="samples per pixel per pass (default 256)")
    ap.add_argument("--out", default=None, help="output directory (default: beside each scene, "
                    "in ../mitsuba/)")
    ap.add_argument("scenes", nargs="+")
    a = ap.parse_args()
    if a.passes < 2:
        ap.error("--passes must be at least 2 (the variance comes from their spread)")
    status = 0
    for s in a.scenes:
        out_dir = a.out or os.path.join(os.path.dirname(os.path.abspath(s)), "..", "mitsuba")
        os.makedirs(out_dir, exist_ok=True)
        try:
            render_scene_reference(s, out_dir, a.passes, a.spp)
        except Untranslatable as e:
            print(f"{s}: {e}", file=sys.stderr)
            status = 2
        except (OSError, ValueError, KeyError) as e:
            print(f"{s}: {e}", file=sys.stderr)
            status = 2
    return status


if __name__ == "__main__":
    sys.exit(main())
