// The reference's ray queries: the flattened scene in Embree (triangles as Embree
// triangles, spheres as user geometry calling shared/math/intersect.h, SDF objects as user
// geometry marched by shared/integrators/sphere_trace.h, instances as Embree instances of a
// scene per instanced mesh). Primitive ids are the global ids of FlatScene, like the GPU's.
#pragma once

#include "render/flat_scene.h"

#include <embree3/rtcore.h>

#include <vector>

namespace lantern::cpu {

// Steps the SDF marches of this thread have taken (the step-count view reads and resets it).
uint32_t& sdf_steps_counter();

class EmbreeScene {
  public:
    explicit EmbreeScene(const FlatScene& flat); // keeps a reference to flat
    ~EmbreeScene();
    EmbreeScene(const EmbreeScene&) = delete;
    EmbreeScene& operator=(const EmbreeScene&) = delete;

    bool closest(glm::vec3 o, glm::vec3 d, float t_max, float& t, uint32_t& prim, float& u,
                 float& v) const;
    // The closest hit's primitive in world space (an instance's triangle placed by it), as the
    // GPU's trace_surface (shaders/common/trace_queries.glsl) gives it.
    bool closest_surface(glm::vec3 o, glm::vec3 d, float t_max, float& t,
                         shader::GpuPrimitive& prim, float& u, float& v) const;
    bool occluded(glm::vec3 o, glm::vec3 d, float t_max) const;
    // The same, with SDF objects letting the ray through (their soft shadow is marched).
    bool occluded_surfaces(glm::vec3 o, glm::vec3 d, float t_max) const;

    // A batch on all cores (tbb). Same semantics as gpu::RayTracer::trace.
    std::vector<shader::GpuHit> trace(const std::vector<shader::GpuRay>& rays, bool any_hit) const;
    // The same through Embree's stream API (rtcIntersect1M / rtcOccluded1M, 256 rays a call,
    // on all cores), with the coherent-rays hint when `coherent`: the benchmark times both
    // and compares the GPU with the faster.
    std::vector<shader::GpuHit> trace_stream(const std::vector<shader::GpuRay>& rays, bool any_hit,
                                             bool coherent) const;

    double build_ms() const { return build_ms_; }
    const FlatScene& flat() const { return flat_; }

  private:
    void release();
    void attach_triangles(RTCScene scene, uint32_t first, uint32_t count, unsigned id);
    // `instance`: the global id of the instance hit, or INVALID_ID.
    bool closest_in(glm::vec3 o, glm::vec3 d, float t_max, float& t, uint32_t& prim, float& u,
                    float& v, uint32_t& instance) const;
    const FlatScene& flat_;
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    void* sphere_user_ = nullptr; // the spheres' user-geometry data
    void* sdf_user_ = nullptr;    // the SDF objects' user-geometry data
    void* csg_user_ = nullptr;    // the CSG shapes' user-geometry data
    std::vector<void*> alpha_users_; // the alpha test's data, per triangle geometry
    void* surface_ = nullptr;        // the shared surface code over the scene (instances)
    std::vector<void*> mesh_scenes_; // an RTCScene per instanced mesh
    double build_ms_ = 0.0;
};

} // namespace lantern::cpu
