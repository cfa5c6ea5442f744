// The scene file's "csg" shapes (docs/csg.md), read by json_shapes.cpp.
#pragma once

#include "scene/json_field.h"
#include "scene/scene.h"

#include <functional>

namespace lantern::scene_json {

// A material name in the scene file to its index (or an error naming the field).
using MaterialLookup = std::function<uint32_t(const JsonField&)>;

// Appends the shape at `shape` ({"type": "csg", ...}) to scene.csg_shapes.
void read_csg(const JsonField& shape, const MaterialLookup& material, Scene& scene);

} // namespace lantern::scene_json
