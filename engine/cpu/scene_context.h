// What every C++ context of the shared, context-included shader code needs (see
// docs/architecture.md): the scene arrays that GLSL binds as storage buffers, and the two
// ray queries that GLSL answers with its BVH traversal, answered here by Embree. A
// context derives from it and includes the shared files in its body.
#pragma once

#include "cpu/embree_scene.h"
#include "render/flat_scene.h"

namespace lantern::cpu {

// The two ray queries that GLSL answers with its BVH traversal, answered by Embree: the base
// of every C++ context (the scene's, the radiosity estimators' and display's).
struct EmbreeQueries {
    const EmbreeScene* embree;

    bool trace_closest(glm::vec3 o, glm::vec3 d, float t_max, float& t, uint32_t& prim_index,
                       float& u, float& v) const {
        return embree->closest(o, d, t_max, t, prim_index, u, v);
    }
    bool trace_occluded(glm::vec3 o, glm::vec3 d, float t_max) const {
        return embree->occluded(o, d, t_max);
    }
    bool trace_surface(glm::vec3 o, glm::vec3 d, float t_max, float& t,
                       shader::GpuPrimitive& prim, float& u, float& v) const {
        return embree->closest_surface(o, d, t_max, t, prim, u, v);
    }
};

struct SceneContext : EmbreeQueries {
    shader::FrameParams frame;
    const shader::GpuPrimitive* primitives;
    const shader::GpuMaterial* materials;
    const shader::GpuEmitter* emitters;
    const shader::GpuPointLight* point_lights;
    const shader::GpuTexture* textures;
    const glm::vec4* texels;
    const shader::GpuTriangleShading* shading;
    const float* env_cdf;
};

inline SceneContext make_scene_context(const shader::FrameParams& frame, const FlatScene& flat,
                                       const EmbreeScene& embree) {
    return SceneContext{{&embree},
                        frame,
                        flat.primitives.data(),
                        flat.materials.data(),
                        flat.emitters.data(),
                        flat.point_lights.data(),
                        flat.textures.data(),
                        flat.texels.data(),
                        flat.shading.data(),
                        flat.env_cdf.data()};
}

} // namespace lantern::cpu
