#include "cpu/embree_scene.h"

#include "core/error.h"
#include "sdf/marcher.h"
#include "shared/data/sdf_hit.h"
#include "shared/geometry/implicit_field.h"
#include "shared/math/intersect.h"
#include "shared/math/noise.h"
#include "shared/math/rng.h"
#include "shared/math/sampling.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <type_traits>

namespace lantern::cpu {

namespace {

using namespace shader;

const unsigned kTriangleGeometry = 0;
const unsigned kSphereGeometry = 1;
const unsigned kSdfGeometry = 2;
const unsigned kCsgGeometry = 3;
const unsigned kInstanceGeometry = 4; // instance k is geometry kInstanceGeometry + k

struct SphereGeometry {
    const shader::GpuPrimitive* spheres; // the FlatScene's sphere primitives
};

void sphere_bounds(const RTCBoundsFunctionArguments* args) {
    const auto* g = static_cast<const SphereGeometry*>(args->geometryUserPtr);
    const shader::GpuPrimitive& p = g->spheres[args->primID];
    float r = p.p1.x;
    args->bounds_o->lower_x = p.p0.x - r;
    args->bounds_o->lower_y = p.p0.y - r;
    args->bounds_o->lower_z = p.p0.z - r;
    args->bounds_o->upper_x = p.p0.x + r;
    args->bounds_o->upper_y = p.p0.y + r;
    args->bounds_o->upper_z = p.p0.z + r;
}

bool sphere_hit(const SphereGeometry* g, unsigned prim, RTCRayN* ray, unsigned n, unsigned i,
                float& t) {
    const shader::GpuPrimitive& p = g->spheres[prim];
    glm::vec3 o(RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i));
    glm::vec3 d(RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i));
    float t_max = RTCRayN_tfar(ray, n, i);
    return shader::intersect_sphere(o, d, glm::vec3(p.p0), p.p1.x, t_max, t) &&
           t >= RTCRayN_tnear(ray, n, i);
}

void sphere_intersect(const RTCIntersectFunctionNArguments* args) {
    const auto* g = static_cast<const SphereGeometry*>(args->geometryUserPtr);
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        float t;
        if (!sphere_hit(g, args->primID, ray, args->N, i, t)) continue;
        RTCRayN_tfar(ray, args->N, i) = t;
        RTCHitN_u(hit, args->N, i) = 0.0f;
        RTCHitN_v(hit, args->N, i) = 0.0f;
        RTCHitN_primID(hit, args->N, i) = args->primID;
        RTCHitN_geomID(hit, args->N, i) = args->geomID;
        RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
    }
}

void sphere_occluded(const RTCOccludedFunctionNArguments* args) {
    const auto* g = static_cast<const SphereGeometry*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        float t;
        if (sphere_hit(g, args->primID, args->ray, args->N, i, t))
            RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();
    }
}

// SDF objects: user geometry whose box is the object's and whose test is the sphere
// tracer of shared/integrators/sphere_trace.h over the CPU evaluator (sdf::Marcher).
struct SdfGeometry {
    const shader::GpuPrimitive* prims; // the FlatScene's PRIM_SDF primitives
    const FlatScene* flat;
};

// CSG shapes and directly traced implicit surfaces: user geometry whose box is the shape's
// and whose test is the interval walk of shared/integrators/csg.h (or its implicit root
// finder) over the flattened scene's records.
struct CsgGeometry {
    const shader::GpuPrimitive* prims; // the FlatScene's PRIM_CSG primitives
    const shader::GpuTriangleShading* shading;
#include "shared/integrators/csg.h"
};

// SDF objects and CSG shapes: p0, p1 of their primitives are their boxes.
template <class Geometry>
void box_bounds(const RTCBoundsFunctionArguments* args) {
    const auto* g = static_cast<const Geometry*>(args->geometryUserPtr);
    const shader::GpuPrimitive& p = g->prims[args->primID];
    *args->bounds_o = RTCBounds{p.p0.x, p.p0.y, p.p0.z, 0.0f, p.p1.x, p.p1.y, p.p1.z, 0.0f};
}

glm::vec3 ray_origin(RTCRayN* ray, unsigned n, unsigned i) {
    return glm::vec3(RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i));
}
glm::vec3 ray_direction(RTCRayN* ray, unsigned n, unsigned i) {
    return glm::vec3(RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i));
}

bool user_hit(CsgGeometry* g, unsigned prim, RTCRayN* ray, unsigned n, unsigned i, float& t,
              float& u, float& v) {
    return g->csg_intersect_primitive(g->prims[prim], ray_origin(ray, n, i),
                                      ray_direction(ray, n, i), RTCRayN_tfar(ray, n, i), t, u,
                                      v) &&
           t >= RTCRayN_tnear(ray, n, i);
}

bool user_hit(SdfGeometry* g, unsigned prim, RTCRayN* ray, unsigned n, unsigned i, float& t,
              float& u, float& v) {
    sdf::Marcher m{g->flat->sdf_objects.data(), uint32_t(g->flat->sdf_objects.size())};
    bool hit = m.sdf_intersect_primitive(g->prims[prim], ray_origin(ray, n, i),
                                         ray_direction(ray, n, i), RTCRayN_tfar(ray, n, i), t, u,
                                         v) &&
               t >= RTCRayN_tnear(ray, n, i);
    sdf_steps_counter() += m.sdf_steps_taken;
    return hit;
}

template <class Geometry>
void user_intersect(const RTCIntersectFunctionNArguments* args) {
    auto* g = static_cast<Geometry*>(args->geometryUserPtr);
    RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
    RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        float t, u, v;
        if (!user_hit(g, args->primID, ray, args->N, i, t, u, v)) continue;
        RTCRayN_tfar(ray, args->N, i) = t;
        RTCHitN_u(hit, args->N, i) = u;
        RTCHitN_v(hit, args->N, i) = v;
        RTCHitN_primID(hit, args->N, i) = args->primID;
        RTCHitN_geomID(hit, args->N, i) = args->geomID;
        RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
    }
}

// Set by EmbreeScene::occluded_surfaces for the query it makes on this thread.
thread_local bool skip_sdf_objects = false;

// (EmbreeScene::occluded_surfaces skips SDF objects, not CSG shapes: they are surfaces.)
template <class Geometry>
void user_occluded(const RTCOccludedFunctionNArguments* args) {
    if (skip_sdf_objects && std::is_same_v<Geometry, SdfGeometry>) return;
    auto* g = static_cast<Geometry*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        float t, u, v;
        if (user_hit(g, args->primID, args->ray, args->N, i, t, u, v))
            RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();
    }
}

// The alpha test of alpha-tested triangles (glTF MASK and BLEND): shared/integrators/texture_eval.h's
// alpha_passes over the flattened scene, in Embree's filter functions on the triangles (as
// the GPU traversals call it on a candidate hit), for closest and any-hit queries alike.
struct AlphaGeometry {
    const shader::GpuTexture* textures;
    const glm::vec4* texels;
    const shader::GpuTriangleShading* shading;
    const shader::GpuMaterial* materials;
    const shader::GpuPrimitive* primitives; // the triangles: Embree's primID is the index
#include "shared/integrators/texture_eval.h"
};

void alpha_filter(const RTCFilterFunctionNArguments* args) {
    auto* g = static_cast<AlphaGeometry*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        const shader::GpuPrimitive& p = g->primitives[RTCHitN_primID(args->hit, args->N, i)];
        if (!shader::prim_alpha_tested(p)) continue;
        glm::vec3 dir(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                      RTCRayN_dir_z(args->ray, args->N, i));
        if (!g->alpha_passes(p, RTCHitN_u(args->hit, args->N, i), RTCHitN_v(args->hit, args->N, i),
                             dir))
            args->valid[i] = 0;
    }
}

// Global id of hit (geometry, primitive, instance): triangles, then spheres, then SDF
// objects, then CSG shapes; a triangle of an instance's mesh (its scene's only geometry) by its mesh's range.
uint32_t global_id(const FlatScene& flat, unsigned geom, unsigned prim, unsigned inst) {
    if (inst != RTC_INVALID_GEOMETRY_ID)
        return flat.prototypes[flat.instances[inst - kInstanceGeometry].prototype].first + prim;
    if (geom == kTriangleGeometry) return prim;
    if (geom == kSphereGeometry) return flat.triangle_count + prim;
    if (geom == kCsgGeometry)
        return flat.triangle_count + flat.sphere_count + uint32_t(flat.sdf_objects.size()) + prim;
    return flat.triangle_count + flat.sphere_count + prim;
}

} // namespace

uint32_t& sdf_steps_counter() {
    thread_local uint32_t steps = 0;
    return steps;
}

EmbreeScene::EmbreeScene(const FlatScene& flat) : flat_(flat) {
    auto t0 = std::chrono::steady_clock::now();
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw DeviceError("Embree: rtcNewDevice failed");
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);

    surface_ = new AlphaGeometry{flat.textures.data(), flat.texels.data(), flat.shading.data(),
                                 flat.materials.data(), flat.primitives.data()};
    if (flat.triangle_count > 0) attach_triangles(scene_, 0, flat.triangle_count, kTriangleGeometry);
    // Instances: each instanced mesh in a scene of its own, placed by instance geometries.
    for (const FlatPrototype& proto : flat.prototypes) {
        RTCScene mesh_scene = rtcNewScene(device_);
        rtcSetSceneFlags(mesh_scene, RTC_SCENE_FLAG_ROBUST);
        rtcSetSceneBuildQuality(mesh_scene, RTC_BUILD_QUALITY_HIGH);
        attach_triangles(mesh_scene, proto.first, proto.count, 0);
        rtcCommitScene(mesh_scene);
        mesh_scenes_.push_back(mesh_scene);
    }
    for (size_t k = 0; k < flat.instances.size(); ++k) {
        const FlatInstance& instance = flat.instances[k];
        RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
        rtcSetGeometryInstancedScene(geom, static_cast<RTCScene>(mesh_scenes_[instance.prototype]));
        rtcSetGeometryTimeStepCount(geom, 1);
        float xfm[12];
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 3; ++r)
                xfm[3 * c + r] = instance.object_to_world[c][r];
        rtcSetGeometryTransform(geom, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
        rtcCommitGeometry(geom);
        rtcAttachGeometryByID(scene_, geom, kInstanceGeometry + unsigned(k));
        rtcReleaseGeometry(geom);
    }
    // Spheres and SDF objects: user geometry whose callbacks run the shared intersection
    // and march code.
    auto attach_user = [&](void* user, unsigned count, RTCBoundsFunction bounds,
                           RTCIntersectFunctionN intersect, RTCOccludedFunctionN occluded,
                           unsigned id) {
        RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_USER);
        rtcSetGeometryUserPrimitiveCount(geom, count);
        rtcSetGeometryUserData(geom, user);
        rtcSetGeometryBoundsFunction(geom, bounds, nullptr);
        rtcSetGeometryIntersectFunction(geom, intersect);
        rtcSetGeometryOccludedFunction(geom, occluded);
        rtcCommitGeometry(geom);
        rtcAttachGeometryByID(scene_, geom, id);
        rtcReleaseGeometry(geom);
    };
    if (flat.sphere_count > 0) {
        auto* user = new SphereGeometry{flat.primitives.data() + flat.triangle_count};
        sphere_user_ = user;
        attach_user(user, flat.sphere_count, sphere_bounds, sphere_intersect, sphere_occluded,
                    kSphereGeometry);
    }
    if (!flat.sdf_objects.empty()) {
        uint32_t first = flat.triangle_count + flat.sphere_count;
        auto* user = new SdfGeometry{flat.primitives.data() + first, &flat};
        sdf_user_ = user;
        attach_user(user, unsigned(flat.sdf_objects.size()), box_bounds<SdfGeometry>,
                    user_intersect<SdfGeometry>, user_occluded<SdfGeometry>, kSdfGeometry);
    }
    if (flat.csg_count > 0) {
        uint32_t first = flat.triangle_count + flat.sphere_count + uint32_t(flat.sdf_objects.size());
        auto* user = new CsgGeometry{flat.primitives.data() + first, flat.shading.data()};
        csg_user_ = user;
        attach_user(user, flat.csg_count, box_bounds<CsgGeometry>, user_intersect<CsgGeometry>,
                    user_occluded<CsgGeometry>, kCsgGeometry);
    }
    rtcCommitScene(scene_);
    RTCError error = rtcGetDeviceError(device_);
    if (error != RTC_ERROR_NONE) {
        release();
        throw DeviceError("Embree failed to build the scene (error " + std::to_string(int(error)) +
                          ")");
    }
    build_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Triangles [first, first + count) of the flattened scene as geometry `id` of `scene`, with
// the alpha test where the scene has alpha-tested materials.
void EmbreeScene::attach_triangles(RTCScene scene, uint32_t first, uint32_t count, unsigned id) {
    const FlatScene& flat = flat_;
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * size_t(count)));
    auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), count));
    for (uint32_t t = 0; t < count; ++t) {
        const shader::GpuPrimitive& p = flat.primitives[first + t];
        const glm::vec4* v[3] = {&p.p0, &p.p1, &p.p2};
        for (int k = 0; k < 3; ++k) {
            vertices[9 * size_t(t) + 3 * k + 0] = v[k]->x;
            vertices[9 * size_t(t) + 3 * k + 1] = v[k]->y;
            vertices[9 * size_t(t) + 3 * k + 2] = v[k]->z;
            indices[3 * size_t(t) + k] = 3 * t + k;
        }
    }
    if (flat.alpha_tested) {
        // (Inside an instance, the filter sees the ray in the mesh's space, as the GPU's
        // mesh-level walk does.)
        auto* user = new AlphaGeometry{flat.textures.data(), flat.texels.data(),
                                       flat.shading.data(), flat.materials.data(),
                                       flat.primitives.data() + first};
        alpha_users_.push_back(user);
        rtcSetGeometryUserData(geom, user);
        rtcSetGeometryIntersectFilterFunction(geom, alpha_filter);
        rtcSetGeometryOccludedFilterFunction(geom, alpha_filter);
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(scene, geom, id);
    rtcReleaseGeometry(geom);
}

EmbreeScene::~EmbreeScene() { release(); }

void EmbreeScene::release() {
    if (scene_) rtcReleaseScene(scene_);
    for (void* mesh_scene : mesh_scenes_)
        rtcReleaseScene(static_cast<RTCScene>(mesh_scene));
    mesh_scenes_.clear();
    if (device_) rtcReleaseDevice(device_);
    delete static_cast<SphereGeometry*>(sphere_user_);
    delete static_cast<SdfGeometry*>(sdf_user_);
    delete static_cast<CsgGeometry*>(csg_user_);
    for (void* user : alpha_users_)
        delete static_cast<AlphaGeometry*>(user);
    alpha_users_.clear();
    delete static_cast<AlphaGeometry*>(surface_);
    surface_ = nullptr;
    scene_ = nullptr;
    device_ = nullptr;
    sphere_user_ = nullptr;
    csg_user_ = nullptr;
    sdf_user_ = nullptr;
}

bool EmbreeScene::closest(glm::vec3 o, glm::vec3 d, float t_max, float& t, uint32_t& prim,
                          float& u, float& v) const {
    uint32_t instance;
    return closest_in(o, d, t_max, t, prim, u, v, instance);
}

bool EmbreeScene::closest_surface(glm::vec3 o, glm::vec3 d, float t_max, float& t,
                                  shader::GpuPrimitive& prim, float& u, float& v) const {
    uint32_t id, instance;
    if (!closest_in(o, d, t_max, t, id, u, v, instance)) return false;
    prim = flat_.primitives[id];
    if (instance != shader::INVALID_ID)
        prim = static_cast<AlphaGeometry*>(surface_)->instance_world_primitive(prim, instance);
    return true;
}

bool EmbreeScene::closest_in(glm::vec3 o, glm::vec3 d, float t_max, float& t, uint32_t& prim,
                             float& u, float& v, uint32_t& instance) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = o.x;
    rh.ray.org_y = o.y;
    rh.ray.org_z = o.z;
    rh.ray.dir_x = d.x;
    rh.ray.dir_y = d.y;
    rh.ray.dir_z = d.z;
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = t_max;
    rh.ray.mask = 0xffffffffu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene_, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    t = rh.ray.tfar;
    u = rh.hit.u;
    v = rh.hit.v;
    prim = global_id(flat_, rh.hit.geomID, rh.hit.primID, rh.hit.instID[0]);
    instance = rh.hit.instID[0] == RTC_INVALID_GEOMETRY_ID
                   ? shader::INVALID_ID
                   : flat_.instance_first + (rh.hit.instID[0] - kInstanceGeometry);
    return true;
}

bool EmbreeScene::occluded(glm::vec3 o, glm::vec3 d, float t_max) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray{};
    ray.org_x = o.x;
    ray.org_y = o.y;
    ray.org_z = o.z;
    ray.dir_x = d.x;
    ray.dir_y = d.y;
    ray.dir_z = d.z;
    ray.tnear = 0.0f;
    ray.tfar = t_max;
    ray.mask = 0xffffffffu;
    rtcOccluded1(scene_, &context, &ray);
    return ray.tfar < 0.0f;
}

bool EmbreeScene::occluded_surfaces(glm::vec3 o, glm::vec3 d, float t_max) const {
    skip_sdf_objects = true;
    bool hit = occluded(o, d, t_max);
    skip_sdf_objects = false;
    return hit;
}

std::vector<shader::GpuHit> EmbreeScene::trace(const std::vector<shader::GpuRay>& rays,
                                               bool any_hit) const {
    std::vector<shader::GpuHit> hits(rays.size());
    tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 1024),
                      [&](const tbb::blocked_range<size_t>& r) {
                          for (size_t i = r.begin(); i != r.end(); ++i) {
                              const shader::GpuRay& ray = rays[i];
                              glm::vec3 o(ray.origin_tmin), d(ray.direction_tmax);
                              float t_max = ray.direction_tmax.w;
                              shader::GpuHit h{t_max, shader::INVALID_ID, 0.0f, 0.0f};
                              if (any_hit) {
                                  if (occluded(o, d, t_max)) h.prim = 0;
                              } else {
                                  closest(o, d, t_max, h.t, h.prim, h.u, h.v);
                              }
                              hits[i] = h;
                          }
                      });
    return hits;
}

std::vector<shader::GpuHit> EmbreeScene::trace_stream(const std::vector<shader::GpuRay>& rays,
                                                      bool any_hit, bool coherent) const {
    constexpr size_t kChunk = 256;
    std::vector<shader::GpuHit> hits(rays.size());
    auto run = [&](const tbb::blocked_range<size_t>& r) {
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        context.flags =
            coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
        RTCRayHit batch[kChunk];
        for (size_t begin = r.begin(); begin < r.end(); begin += kChunk) {
            size_t n = std::min(kChunk, r.end() - begin);
            for (size_t k = 0; k < n; ++k) {
                const shader::GpuRay& ray = rays[begin + k];
                RTCRayHit& rh = batch[k];
                rh = RTCRayHit{};
                rh.ray.org_x = ray.origin_tmin.x;
                rh.ray.org_y = ray.origin_tmin.y;
                rh.ray.org_z = ray.origin_tmin.z;
                rh.ray.dir_x = ray.direction_tmax.x;
                rh.ray.dir_y = ray.direction_tmax.y;
                rh.ray.dir_z = ray.direction_tmax.z;
                rh.ray.tnear = 0.0f;
                rh.ray.tfar = ray.direction_tmax.w;
                rh.ray.mask = 0xffffffffu;
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
            }
            // RTCRayHit starts with its RTCRay, so one stride serves both calls.
            if (any_hit)
                rtcOccluded1M(scene_, &context, &batch[0].ray, unsigned(n), sizeof(RTCRayHit));
            else
                rtcIntersect1M(scene_, &context, batch, unsigned(n), sizeof(RTCRayHit));
            for (size_t k = 0; k < n; ++k) {
                const RTCRayHit& rh = batch[k];
                shader::GpuHit h{rays[begin + k].direction_tmax.w, shader::INVALID_ID, 0.0f, 0.0f};
                if (any_hit) {
                    if (rh.ray.tfar < 0.0f) h.prim = 0;
                } else if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
                    h.t = rh.ray.tfar;
                    h.u = rh.hit.u;
                    h.v = rh.hit.v;
                    h.prim = global_id(flat_, rh.hit.geomID, rh.hit.primID, rh.hit.instID[0]);
                }
                hits[begin + k] = h;
            }
        }
    };
    tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 4 * kChunk), run);
    return hits;
}

} // namespace lantern::cpu
