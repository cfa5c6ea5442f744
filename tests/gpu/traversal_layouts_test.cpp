// Every GPU BVH layout against testing every primitive on the CPU (shared/math/intersect.h) and
// against Embree on 10^5 random rays, in closest-hit and any-hit modes.
#include "gpu_support.h"
#include "support.h"

#include "../bvh/random_scene.h"

#include "bvh/gpu_layout.h"
#include "cpu/embree_scene.h"
#include "gpu/ray_tracer.h"
#include "scene/loader.h"

#include <tbb/parallel_for.h>

using namespace lantern;

namespace {

struct Agreement {
    size_t rays = 0;
    size_t same = 0;
    size_t hits = 0;
    double max_t_error = 0.0; // |t - t_ref| / (1 + t_ref): relative, absolute near 0
    double fraction() const { return rays ? double(same) / double(rays) : 0.0; }
};

Agreement agree(const std::vector<shader::GpuHit>& gpu, const std::vector<shader::GpuHit>& ref,
                bool any_hit) {
    Agreement a;
    a.rays = gpu.size();
    for (size_t i = 0; i < gpu.size(); ++i) {
        bool g = gpu[i].prim != shader::INVALID_ID, r = ref[i].prim != shader::INVALID_ID;
        if (any_hit ? g != r : gpu[i].prim != ref[i].prim) continue;
        a.same++;
        if (any_hit || !g) continue;
        a.hits++;
        a.max_t_error =
            std::max(a.max_t_error, double(std::abs(gpu[i].t - ref[i].t) / (1.0f + ref[i].t)));
    }
    return a;
}

std::vector<shader::GpuHit> brute_force(const FlatScene& flat,
                                        const std::vector<shader::GpuRay>& rays, bool any_hit) {
    std::vector<shader::GpuHit> hits(rays.size());
    tbb::parallel_for(size_t(0), rays.size(),
                      [&](size_t i) { hits[i] = test::brute_force_hit(flat, rays[i], any_hit); });
    return hits;
}

} // namespace

TEST_CASE("every GPU layout finds what testing every primitive finds") {
    for (size_t spheres : {size_t(0), size_t(60)}) { // triangles only, and a mixed scene
        Scene scene = test::random_soup(1500, spheres, 31);
        FlatScene flat = flatten_scene(scene);
        auto rays = test::random_rays(12000, 77);
        auto closest = brute_force(flat, rays, false);
        auto occluded = brute_force(flat, rays, true);
        for (BvhLayout layout : all_layouts()) {
            gpu::RayTracer tracer(test::gpu_context(), scene, layout);
            Agreement c = agree(tracer.trace(rays, false), closest, false);
            Agreement o = agree(tracer.trace(rays, true), occluded, true);
            INFO(layout_name(layout) << ", " << spheres << " spheres: closest " << c.same << " / "
                                     << c.rays << " (hits " << c.hits << "), any-hit " << o.same);
            CHECK(c.fraction() >= 0.9999);
            CHECK(c.hits > rays.size() / 10);
            CHECK(c.max_t_error <= 1e-5);
            CHECK(o.fraction() >= 0.9999);
            CHECK_NO_VALIDATION_MESSAGES();
        }
    }
}

TEST_CASE("every GPU layout agrees with Embree on 10^5 random rays") {
    Scene scene = test::random_soup(20000, 300, 5);
    FlatScene flat = flatten_scene(scene);
    cpu::EmbreeScene embree(flat);
    auto rays = test::random_rays(100000, 8);
    auto closest = embree.trace(rays, false);
    auto occluded = embree.trace(rays, true);
    for (BvhLayout layout : all_layouts()) {
        gpu::RayTracer tracer(test::gpu_context(), scene, layout);
        Agreement c = agree(tracer.trace(rays, false), closest, false);
        Agreement o = agree(tracer.trace(rays, true), occluded, true);
        INFO(layout_name(layout) << ": closest " << c.same << " / " << c.rays << ", any-hit "
                                 << o.same);
        CHECK(c.fraction() >= 0.9999);
        CHECK(c.hits > rays.size() / 2);
        CHECK(c.max_t_error <= 1e-4);
        CHECK(o.fraction() >= 0.9999);
        CHECK_NO_VALIDATION_MESSAGES();
    }
}

TEST_CASE("every GPU layout agrees with Embree on the Stanford bunny (10^5 random rays)") {
    std::string path = test::shared_data_path("meshes/bunny.glb");
    SKIP_WITHOUT(path);
    Scene scene = load_scene_file(path);
    FlatScene flat = flatten_scene(scene);
    cpu::EmbreeScene embree(flat);
    // Rays from around the bunny's box, towards and through it.
    Aabb box;
    for (const auto& p : flat.primitives)
        box.grow(glm::vec3(p.p0));
    auto rays = test::random_rays(100000, 9, 1.0f);
    for (auto& r : rays) {
        glm::vec3 o = box.center() + glm::vec3(r.origin_tmin) * box.extent();
        r.origin_tmin = glm::vec4(o, 0.0f);
    }
    auto closest = embree.trace(rays, false);
    auto occluded = embree.trace(rays, true);
    for (BvhLayout layout : all_layouts()) {
        gpu::RayTracer tracer(test::gpu_context(), scene, layout);
        Agreement c = agree(tracer.trace(rays, false), closest, false);
        Agreement o = agree(tracer.trace(rays, true), occluded, true);
        INFO(layout_name(layout) << ": closest " << c.same << " / " << c.rays << " (hits " << c.hits
                                 << "), any-hit " << o.same);
        CHECK(c.fraction() >= 0.9999);
        CHECK(c.hits > rays.size() / 20);
        CHECK(c.max_t_error <= 1e-4);
        CHECK(o.fraction() >= 0.9999);
        CHECK_NO_VALIDATION_MESSAGES();
    }
}

TEST_CASE("a GPU layout over an empty scene misses everything") {
    Scene scene;
    scene.materials.push_back(Material{});
    auto rays = test::random_rays(100, 1);
    for (BvhLayout layout : all_layouts()) {
        gpu::RayTracer tracer(test::gpu_context(), scene, layout);
        auto hits = tracer.trace(rays, false);
        size_t misses = 0;
        for (const auto& h : hits)
            misses += h.prim == shader::INVALID_ID;
        CHECK(misses == rays.size());
        CHECK_NO_VALIDATION_MESSAGES();
    }
}
