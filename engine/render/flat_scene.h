// The Scene IR flattened into the arrays both backends trace and shade: one primitive list
// (all triangles in mesh order, then all spheres, then one box per SDF object, whose trees
// are kept beside it; a primitive's index here is its global
// id), the materials, the emitters for next-event estimation and the point lights, in the
// GPU's struct layouts (shaders/shared/data/scene_data.h).
#pragma once

#include "scene/scene.h"
#include "shared/data/scene_data.h"

#include <vector>

namespace lantern {

struct FlatScene {
    std::vector<shader::GpuPrimitive> primitives;
    std::vector<shader::GpuMaterial> materials;
    std::vector<shader::GpuEmitter> emitters;
    std::vector<shader::GpuPointLight> point_lights;
    std::vector<shader::GpuTexture> textures;
    std::vector<glm::vec4> texels;                    // every image texture's texels
    std::vector<shader::GpuTriangleShading> shading;  // per primitive (global id)
    std::vector<float> env_cdf;                       // environment-map sampling tables
    uint32_t env_cdf_width = 0, env_cdf_height = 0;
    uint32_t triangle_count = 0;
    uint32_t sphere_count = 0;
    bool alpha_tested = false; // some primitive has PRIM_ALPHA_TESTED
    std::vector<SdfObject> sdf_objects; // PRIM_SDF primitive k marches sdf_objects[k]
};

FlatScene flatten_scene(const Scene& scene);

// The frame parameters of a scene (camera basis, film size, depth, light counts).
shader::FrameParams make_frame_params(const Scene& scene, const FlatScene& flat);

// One ray through the centre of every pixel (row-major, top row first), t in (0, inf).
std::vector<shader::GpuRay> camera_rays(const shader::FrameParams& frame);

} // namespace lantern
