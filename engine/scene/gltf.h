// glTF 2.0 import (.gltf with embedded or external buffers, and .glb): triangles with
// their normals and first texture coordinates, metallic-roughness materials with their
// textures (KHR_materials_transmission, _ior and _emissive_strength too), the first
// perspective camera (and its animation) and KHR_lights_punctual lights. Other animation,
// skins and morph targets are not needed by our renderers and are ignored. Broken files
// throw InputError; nothing in a file can make us read out of range.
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
    // The textures those materials use (their texture indices point here), decoded to
    // linear texels; one per image and use (colour images are sRGB-decoded, data not).
    std::vector<Texture> textures;
    // One mesh per primitive of a mesh drawn once, in the file's world space, and per
    // primitive of a mesh drawn several times (by several nodes, or EXT_mesh_gpu_instancing),
    // in its own space (marked instanced); `material` indexes `materials` above.
    std::vector<TriangleMesh> meshes;
    // Where the instanced meshes are drawn (MeshInstance::mesh indexes `meshes`), in the
    // file's world space; mirroring placements included (add_instance decides).
    std::vector<MeshInstance> instances;
    std::vector<PointLight> point_lights;
    // From the first node (depth first, in scene order) with a perspective camera.
    std::optional<Camera> camera;
    float camera_aspect_ratio = 0.0f; // that camera's aspectRatio; 0 when it has none
    // That camera along the first animation that moves its node or an ancestor; empty
    // when none does.
    CameraAnimation camera_animation;
};

// Imports the default scene (else scene 0, else every root node). Warnings (skipped
// primitive modes, unsupported light types) go to stderr, or into `warnings` when given.
GltfContent import_gltf(const std::string& path, std::vector<std::string>* warnings = nullptr);

} // namespace lantern
