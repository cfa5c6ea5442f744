"""The part of making a reference that every reference script shares: P independent passes
averaged into a mean and the variance of that mean (from the spread of the passes), written
as one EXR (R, G, B, variance.R/G/B; lantern:passes, lantern:pass_spp, lantern:scene and
lantern:renderer in the header) that tests/reference/reference_test.cpp reads. Written with
Mitsuba's Bitmap, which the reference venv has."""
import os
import sys
import time

import numpy as np

import mitsuba as mi

mi.set_variant("scalar_rgb")


def render_reference(name, render_pass, passes, spp, out, renderer, scene):
    """render_pass(p) -> H x W x 3 array of pass p (seed p); writes `out` atomically."""
    started = time.time()
    total = total2 = None
    for p in range(passes):
        img = np.asarray(render_pass(p), dtype=np.float64)
        total = img if total is None else total + img
        total2 = img * img if total2 is None else total2 + img * img
        print(f"{name}: pass {p + 1}/{passes} ({time.time() - started:.0f} s)", file=sys.stderr,
              flush=True)
    mean = total / passes
    # Variance of the mean of the passes: the unbiased sample variance over passes / passes.
    var = np.maximum(total2 / passes - mean * mean, 0.0) * passes / (passes - 1) / passes
    data = np.concatenate([mean, var], axis=2).astype(np.float32)
    bmp = mi.Bitmap(np.ascontiguousarray(data), mi.Bitmap.PixelFormat.MultiChannel,
                    ["R", "G", "B", "variance.R", "variance.G", "variance.B"])
    meta = bmp.metadata()
    meta["lantern:renderer"] = renderer
    meta["lantern:passes"] = str(passes)
    meta["lantern:pass_spp"] = str(spp)
    meta["lantern:scene"] = scene
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    bmp.write(out + ".tmp.exr")
    os.replace(out + ".tmp.exr", out)
    print(f"{name}: wrote {out} ({passes} x {spp} spp, {time.time() - started:.0f} s)",
          file=sys.stderr)
