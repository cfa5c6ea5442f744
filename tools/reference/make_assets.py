#!/usr/bin/env python3
"""Writes the images that the scenes of tests/reference/scenes/ use, deterministically:

  textures/tiles.png  64 x 64 sRGB: coloured tiles with thin dark grout and a smooth
                      gradient inside each tile, so both texel edges and bilinear
                      interpolation show
  textures/cutout.png 8 x 8 sRGB with an alpha channel (0, 0.3, 0.7, 1 by column pairs), for
                      the alpha-tested glTF models
  textures/small.png  4 x 4 sRGB: sixteen distinct colours, large enough on screen for the
                      samplers' wrap modes, filters and uv transforms to show
  textures/sky.exr    128 x 64 linear HDR environment (Lantern's layout: +Y up, the
                      centre column looking along -z): a blue-to-white sky, a warm sun
                      blob of peak 12 and a dark brown ground; smooth, so the two
                      renderers' lookups (Lantern nearest, Mitsuba bilinear) agree

Needs numpy and Mitsuba (its Bitmap writes the files); run it from anywhere.
"""
import os

import numpy as np

import mitsuba as mi

mi.set_variant("scalar_rgb")

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "reference",
                    "textures")
os.makedirs(here, exist_ok=True)

# tiles
n, tile = 64, 16
y, x = np.mgrid[0:n, 0:n]
palette = np.array([[230, 60, 40], [40, 160, 70], [50, 80, 220], [240, 200, 40],
                    [200, 70, 200], [40, 200, 210], [240, 240, 240], [120, 90, 60]], float)
idx = ((x // tile) + 3 * (y // tile)) % len(palette)
fx = (x % tile) / (tile - 1)
img = palette[idx] * (0.55 + 0.45 * fx[..., None])
grout = ((x % tile) == 0) | ((y % tile) == 0)
img[grout] = [25, 25, 25]
mi.Bitmap(np.clip(img + 0.5, 0, 255).astype(np.uint8), mi.Bitmap.PixelFormat.RGB).write(
    os.path.join(here, "tiles.png"))

# small
small = np.array([[[230, 40, 40], [40, 200, 60], [40, 60, 230], [240, 220, 40]],
                  [[250, 250, 250], [20, 20, 20], [200, 60, 200], [40, 210, 220]],
                  [[120, 80, 40], [250, 140, 20], [100, 100, 100], [160, 230, 120]],
                  [[60, 20, 120], [240, 170, 190], [10, 90, 60], [190, 190, 250]]], np.uint8)
mi.Bitmap(small, mi.Bitmap.PixelFormat.RGB).write(os.path.join(here, "small.png"))

# cutout: 8 x 8 sRGB with straight alpha in column pairs of 0, 0.3, 0.7 and 1 (8-bit 0, 77,
# 178, 255), over rows of four colours
cutout = np.zeros((8, 8, 4), np.uint8)
rows = [[240, 60, 40], [60, 200, 80], [50, 80, 230], [230, 210, 60]]
for y in range(8):
    for x in range(8):
        cutout[y, x, :3] = rows[y // 2]
        cutout[y, x, 3] = [0, 77, 178, 255][x // 2]
mi.Bitmap(cutout, mi.Bitmap.PixelFormat.RGBA).write(os.path.join(here, "cutout.png"))

# sky
w, h = 128, 64
u = (np.arange(w) + 0.5) / w
v = (np.arange(h) + 0.5) / h
phi = (u - 0.5) * 2 * np.pi          # Lantern: u = 0.5 + atan2(x, -z) / 2 pi
theta = v * np.pi                    # v = acos(y) / pi
P, TH = np.meshgrid(phi, theta)
d = np.stack([np.sin(TH) * np.sin(P), np.cos(TH), -np.sin(TH) * np.cos(P)], axis=-1)
up = np.clip(d[..., 1], 0, 1)[..., None]
sky = (1 - up) * np.array([1.0, 1.0, 1.05]) + up * np.array([0.25, 0.45, 1.0])
ground = np.array([0.12, 0.09, 0.06])
t = np.clip(d[..., 1] * 8 + 0.5, 0, 1)[..., None]   # a soft horizon
env = t * sky + (1 - t) * ground
sun = np.array([0.5, 0.6, -0.62])
sun = sun / np.linalg.norm(sun)
c = np.clip((d * sun).sum(-1), -1, 1)
env += 12 * np.exp(-(1 - c) / 0.02)[..., None] * np.array([1.0, 0.85, 0.6])
mi.Bitmap(env.astype(np.float32)).write(os.path.join(here, "sky.exr"))
print("wrote", os.path.join(here, "tiles.png"), "and", os.path.join(here, "sky.exr"))
