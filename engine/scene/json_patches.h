// The scene file's "bezier_patch" and "nurbs" shapes (docs/patches.md), read by
// json_shapes.cpp.
#pragma once

#include "scene/json_csg.h"

namespace lantern::scene_json {

// Appends the shape at `shape` ({"type": "bezier_patch", ...}) to scene.bezier_patches;
// a "file" is resolved against `base_dir`.
void read_bezier_patch(const JsonField& shape, const MaterialLookup& material,
                       const std::string& base_dir, Scene& scene);

// Appends the shape at `shape` ({"type": "implicit", ...}) to scene.implicit_surfaces.
void read_implicit(const JsonField& shape, const MaterialLookup& material, Scene& scene);

// Appends the shape at `shape` ({"type": "nurbs", ...}) to scene.nurbs_surfaces.
// Appends the shape at `shape` ({"type": "bezier_curve", ...}) to scene.bezier_curves;
// prints one warning per shape whose joins break its "continuity".
void read_bezier_curve(const JsonField& shape, const MaterialLookup& material, Scene& scene);

void read_nurbs(const JsonField& shape, const MaterialLookup& material, Scene& scene);

} // namespace lantern::scene_json
