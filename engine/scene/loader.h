// Reading scenes: Lantern's JSON scene format (docs/scene-format.md) and glTF 2.0 files,
// which can be rendered directly or referenced from a JSON scene. Every problem is thrown
// as an InputError naming the file, the JSON path and the line:column.
#pragma once

#include "scene/scene.h"

#include <string>
#include <vector>

namespace lantern {

// Dispatches on the extension: .json, .gltf, .glb.
Scene load_scene_file(const std::string& path);

// Parses scene JSON text. `source` names it in messages; relative model paths resolve
// against `base_dir`.
Scene load_scene_json(const std::string& text, const std::string& source,
                      const std::string& base_dir);

// A model file (glTF, GLB, OBJ, PLY, STL: scene/mesh_file.h) as a whole scene: its own
// camera and lights when it has them, else a camera framing its bounds and a uniform white
// sky. Warnings (skipped primitives, extensions or properties it does not implement) go to
// stderr, or into `warnings` when given.
Scene load_model_scene(const std::string& path, std::vector<std::string>* warnings = nullptr);

// The built-in default scene: scenes/cornell-box.json, embedded at build time.
Scene builtin_cornell_box();

} // namespace lantern
