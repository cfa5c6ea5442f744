// The Scene IR flattened into the arrays both backends trace and shade: one primitive list
// (all world-space triangles in mesh order, then all spheres, then one box per SDF object,
// whose trees are kept beside it, then one box per CSG shape, whose trees are node records
// among the shading extras, then one PRIM_INSTANCE per mesh instance, then the
// triangles of the instanced meshes in their own space, mesh after mesh; a primitive's index
// here is its global id), the materials, the emitters for next-event estimation and the point lights, in the
// GPU's struct layouts (shaders/shared/data/scene_data.h).
#pragma once

#include "core/aabb.h"
#include "scene/scene.h"
#include "shared/data/scene_data.h"

#include <vector>

namespace lantern {

// An instanced mesh's triangles: primitives [first, first + count), in its own space.
struct FlatPrototype {
    uint32_t first = 0;
    uint32_t count = 0;
    Aabb bounds; // in its own space
    // The mesh's convex hull vertices (render/convex_hull.h), whose placed images bound an
    // instance tightly; the eight corners of `bounds` where the mesh has no hull (flat).
    std::vector<glm::vec3> hull;
};

// An instance: primitive instance_first + its index, placing prototype `prototype`.
struct FlatInstance {
    uint32_t prototype = 0;
    glm::mat4 object_to_world{1.0f};
};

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
    uint32_t csg_count = 0; // PRIM_CSG primitives (CSG shapes, then traced implicit surfaces), after the SDF objects' boxes
    bool alpha_tested = false; // some primitive has PRIM_ALPHA_TESTED
    bool layered_materials = false; // some metal_rough material has layers (Material::has_layers)
    uint32_t instance_first = 0; // global id of the first PRIM_INSTANCE (after the CSG boxes)
    std::vector<FlatInstance> instances;
    std::vector<FlatPrototype> prototypes;
    // The primitives a one-level BVH holds: all but the instanced meshes' triangles.
    uint32_t world_primitive_count() const {
        return instance_first + uint32_t(instances.size());
    }
    std::vector<SdfObject> sdf_objects; // PRIM_SDF primitive k marches sdf_objects[k]
};

FlatScene flatten_scene(const Scene& scene);

// The box around everything in the world (instances by their world boxes).
Aabb world_bounds(const FlatScene& flat);

// Total surface area in the world (an instance's by its mesh's area times its transform's
// |det|^(2/3), exact for similarities).
double world_surface_area(const FlatScene& flat);

// The frame parameters of a scene (camera basis, film size, depth, light counts).
shader::FrameParams make_frame_params(const Scene& scene, const FlatScene& flat);

// One ray through the centre of every pixel (row-major, top row first), t in (0, inf).
std::vector<shader::GpuRay> camera_rays(const shader::FrameParams& frame);

} // namespace lantern
