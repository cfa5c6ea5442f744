// The reference's ray queries: the flattened scene in Embree (triangles as Embree
// triangles, spheres as user geometry calling shared/math/intersect.h, SDF objects as user
// geometry marched by shared/integrators/sphere_trace.h). Primitive ids are the global ids of
// FlatScene, like the GPU's.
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
    const FlatScene& flat_;
    RTCDevice device_ = nullptr;
    RTCScene scene_ = nullptr;
    void* sphere_user_ = nullptr; // the spheres' user-geometry data
    void* sdf_user_ = nullptr;    // the SDF objects' user-geometry data
    void* alpha_user_ = nullptr;  // the alpha test's data (alpha-tested triangles)
    double build_ms_ = 0.0;
};

} // namespace lantern::cpu
