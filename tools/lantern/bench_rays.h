// The benchmark's fixed ray batches: generated once per scene, then fed identically to
// every GPU layout and to Embree.
//   primary: one ray through the centre of every pixel (flat_scene.h camera_rays);
//   shadow:  from every primary hit towards a light (a point light, else a point on an
//            emitter, else a far "sun" above the scene), any-hit, ending short of the light;
//   diffuse: from every primary hit, a cosine-distributed bounce about the normal on the
//            side the camera sees (incoherent).
// Secondary rays start at offset origins (shared/math/surface.h offset_origin). Hit points come
// from Embree's primary hits, so that every contender traces the same secondary rays.
#pragma once

#include "cpu/embree_scene.h"
#include "render/flat_scene.h"

#include <string>
#include <vector>

namespace lantern::cli {

struct RayBatch {
    std::string name;
    bool any_hit = false;
    std::vector<shader::GpuRay> rays;
};

// Primary rays for a width × height film with the scene's camera, then shadow and diffuse.
std::vector<RayBatch> make_ray_batches(const Scene& scene, const FlatScene& flat,
                                       const cpu::EmbreeScene& embree, uint32_t width,
                                       uint32_t height, uint32_t seed);

// Fraction of rays on which two batches of hits agree: the same closest primitive (or both
// missed); for any-hit batches, the same occluded / not occluded answer.
double hit_agreement(const std::vector<shader::GpuHit>& a, const std::vector<shader::GpuHit>& b,
                     bool any_hit);

} // namespace lantern::cli
