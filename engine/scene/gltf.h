// glTF 2.0 import (.gltf with embedded or external buffers, and .glb): triangles, base
// colours and emission, the first perspective camera and KHR_lights_punctual point lights.
// Everything else (textures, normals, animation, skins) is not needed by our renderers and
// is ignored. Broken files throw InputError; nothing in a file can make us read out of range.
#pragma once

#include "scene/scene.h"

#include <optional>
#include <string>
#include <vector>

namespace lantern {

struct GltfContent {
    // Only the materials the triangles use, named "<file name>/<material name>" (or
    // ".../material<index>" when unnamed, ".../default" for primitives without one).
    std::vector<Material> materials;
    // One mesh per primitive instance, in the file's world space; `material` indexes
    // `materials` above.
    std::vector<TriangleMesh> meshes;
    std::vector<PointLight> point_lights;
    // From the first node (depth first, in scene order) with a perspective camera.
    std::optional<Camera> camera;
    float camera_aspect_ratio = 0.0f; // that camera's aspectRatio; 0 when it has none
};

// Imports the default scene (else scene 0, else every root node). Warnings (skipped
// primitive modes, unsupported light types) go to stderr, or into `warnings` when given.
GltfContent import_gltf(const std::string& path, std::vector<std::string>* warnings = nullptr);

} // namespace lantern
