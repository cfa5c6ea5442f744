#!/usr/bin/env python3
"""Renders the base colour that Blender's glTF importer (the format's reference
implementation) gives a model: the reference for Lantern's albedo AOV of the same model
(tests/reference/README.md).

The importer wires each material's base colour as a node graph (baseColorFactor times the
texture, through the UV mapping that KHR_texture_transform and the sampler ask for) into
the Principled BSDF's Base Color input. This script replaces every Principled BSDF by an
Emission shader of strength 1 fed by whatever fed that input, and renders with Cycles
through the model's own camera: no bounces, a one-pixel box filter (Lantern's pixel
samples are uniform over the pixel), a black world, linear EXR output. What a pixel shows
is then the mean base colour over the pixel, which is what Lantern's albedo AOV records.
sRGB images are handed to Cycles as linear float copies (linear_float_images says why).

The reference EXR has the same layout as the Mitsuba ones: R, G, B the mean of P passes
(Cycles seeds 0..P-1), variance.R/G/B the variance of that mean from the spread of the
passes, and lantern:passes, lantern:pass_spp in the header. It is written by reference_exr.py,
with Mitsuba's Bitmap.

Needs: pip install bpy==5.0.1 (Blender 5.0 as a Python module) numpy mitsuba==3.9.1.
Usage: blender_albedo.py [--passes P] [--spp S] [--size N] [--out DIR] MODEL.gltf...
"""

import argparse
import os
import sys
import tempfile

import numpy as np

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from reference_exr import render_reference  # noqa: E402


def emission_from_base_colour(material):
    """Replaces each Principled BSDF of `material` by an Emission shader fed by whatever
    fed its Base Color (or its default value), mixed with a Transparent BSDF by whatever fed
    its Alpha (the importer's alpha graph: texture alpha x vertex alpha x factor, clipped at
    the cutoff for MASK), so that what lies behind shows through where alpha < 1, as a
    first hit that alpha rejects does in Lantern's albedo AOV."""
    if not material.use_nodes:
        return 0
    nodes = material.node_tree.nodes
    links = material.node_tree.links
    replaced = 0
    for node in list(nodes):
        if node.type != "BSDF_PRINCIPLED":
            continue
        base = node.inputs["Base Color"]
        emission = nodes.new("ShaderNodeEmission")
        emission.inputs["Strength"].default_value = 1.0
        if base.is_linked:
            links.new(base.links[0].from_socket, emission.inputs["Color"])
        else:
            emission.inputs["Color"].default_value = base.default_value
        out = emission.outputs["Emission"]
        alpha = node.inputs["Alpha"]
        if alpha.is_linked or alpha.default_value < 1.0:
            mix = nodes.new("ShaderNodeMixShader")
            if alpha.is_linked:
                links.new(alpha.links[0].from_socket, mix.inputs["Fac"])
            else:
                mix.inputs["Fac"].default_value = alpha.default_value
            clear = nodes.new("ShaderNodeBsdfTransparent")
            clear.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
            links.new(clear.outputs["BSDF"], mix.inputs[1])
            links.new(out, mix.inputs[2])
            out = mix.outputs["Shader"]
        for link in list(node.outputs["BSDF"].links):
            links.new(out, link.to_socket)
        nodes.remove(node)
        replaced += 1
    return replaced


def linear_float_images():
    """Cycles filters an 8-bit sRGB texture before it decodes it (it mixes encoded values);
    Lantern, like GPU sRGB formats, decodes the texels first and filters linear values,
    and so would any renderer that stores them as floats. Every sRGB image is replaced by
    a linear float copy, so that Blender filters what Lantern filters; texel centres are
    the same either way."""
    for node_tree in [m.node_tree for m in bpy.data.materials if m.node_tree]:
        for node in node_tree.nodes:
            if node.type != "TEX_IMAGE" or node.image is None:
                continue
            image = node.image
            if image.colorspace_settings.name != "sRGB":
                continue
            w, h = image.size
            px = np.array(image.pixels[:], dtype=np.float64).reshape(-1, 4)
            rgb = px[:, :3]
            px[:, :3] = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
            linear = bpy.data.images.new(image.name + " linear", w, h, alpha=True,
                                         float_buffer=True)
            linear.colorspace_settings.name = "Linear Rec.709"
            # Colour and alpha read and filtered apart, as Lantern does (straight alpha; a
            # float image would otherwise count as premultiplied, and lose the colour of
            # texels whose alpha is 0).
            linear.alpha_mode = "CHANNEL_PACKED"
            linear.pixels = px.ravel().tolist()
            node.image = linear


def float_vertex_colours():
    """The importer stores COLOR_0 as 8-bit sRGB colour attributes, which Cycles may
    interpolate before decoding (as it filters 8-bit textures); Lantern interpolates the
    linear values. Each is replaced by a float attribute of the same linear values (the
    models' colours are exact in 8-bit sRGB, so nothing is lost by the importer's store)."""
    for mesh in bpy.data.meshes:
        for attr in list(mesh.color_attributes):
            if attr.data_type != "BYTE_COLOR":
                continue
            name, domain = attr.name, attr.domain
            values = np.array([c.color for c in attr.data], dtype=np.float32)
            mesh.color_attributes.remove(attr)
            new = mesh.color_attributes.new(name, "FLOAT_COLOR", domain)
            new.data.foreach_set("color", values.ravel())
            mesh.color_attributes.render_color_index = 0
            mesh.color_attributes.active_color_index = 0


def render_pass(model, size, spp, seed, path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=model)
    scene = bpy.context.scene
    for material in bpy.data.materials:
        emission_from_base_colour(material)
    linear_float_images()
    float_vertex_colours()
    cameras = [o for o in scene.objects if o.type == "CAMERA"]
    if not cameras:
        raise SystemExit(f"{model}: the model has no camera")
    scene.camera = cameras[0]
    world = bpy.data.worlds.new("black")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0
    scene.world = world
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = spp
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    scene.cycles.seed = seed
    scene.cycles.max_bounces = 0
    scene.cycles.transparent_max_bounces = 16  # through cut-outs (not counted as bounces)
    scene.cycles.pixel_filter_type = "BOX"
    scene.cycles.filter_width = 1.0
    scene.render.resolution_x = size
    scene.render.resolution_y = size
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.view_settings.view_transform = "Standard"
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"
    scene.render.image_settings.color_mode = "RGB"
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)
    image = bpy.data.images.load(path)
    w, h = image.size
    pixels = np.array(image.pixels[:], dtype=np.float64).reshape(h, w, image.channels)[..., :3]
    return pixels[::-1]  # Blender's rows go up from the bottom


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--passes", type=int, default=16)
    ap.add_argument("--spp", type=int, default=256)
    ap.add_argument("--size", type=int, default=48, help="image width and height (default 48)")
    ap.add_argument("--out", default=None, help="default: ../blender/ beside each model")
    ap.add_argument("models", nargs="+")
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="lantern-blender-")
    for model in a.models:
        model = os.path.abspath(model)
        name = os.path.splitext(os.path.basename(model))[0]
        out_dir = a.out or os.path.join(os.path.dirname(model), "..", "blender")
        os.makedirs(out_dir, exist_ok=True)
        render_reference(
            name, lambda p: render_pass(model, a.size, a.spp, p, os.path.join(tmp, f"{name}-{p}.exr")),
            a.passes, a.spp, os.path.join(out_dir, name + ".exr"),
            f"Blender {bpy.app.version_string} glTF importer, Cycles", os.path.basename(model))


if __name__ == "__main__":
    main()
