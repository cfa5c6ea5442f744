// GLSL code generation of SDF objects: each object's node tree becomes one function built
// from the shared primitive and operator functions (shaders/shared/sdf_*.h), and the file
// that holds them ("generated/sdf_scene.glsl") defines what shared/integrators/sphere_trace.h expects.
// The path tracer compiles kernels/pathtrace.comp with it at load time
// (vk::compile_kernel, cached by hash); shaders/generated/sdf_scene.glsl is the file for no
// objects, so every kernel also compiles at build time.
#pragma once

#include "scene/sdf_tree.h"

#include <string>
#include <vector>

namespace lantern::sdf {

// The include path the kernels use for the generated functions.
inline const char* kGeneratedInclude = "generated/sdf_scene.glsl";

std::string scene_glsl(const std::vector<SdfObject>& objects);

} // namespace lantern::sdf
