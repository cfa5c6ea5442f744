// Patch meshing: sizes, sides, smooth surfaces, and the consistency of adaptive
// subdivision (balanced trees, T-vertices followed, continuous Gouraud shading).
#include "radiosity_support.h"

#include "core/error.h"
#include "radiosity/mesh.h"
#include "scene/loader.h"
#include "shared/math/camera.h"
#include "shared/data/radiosity_data.h"
#include "shared/math/rng.h"
#include "shared/math/pixel_sample.h"
#include "shared/math/sobol.h"
#include "shared/math/surface.h"

#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <set>
#include <tuple>

using namespace lantern;
using radiosity::kInvalid;

namespace shading_test {

using namespace lantern::shader;

// The display's shared code (patch lookup, Gouraud interpolation) compiled against the
// mesh's arrays, as the backends' contexts do; it traces nothing here.
struct ShadingContext {
    FrameParams frame;
    const GpuPrimitive* primitives;
    const GpuMaterial* materials;
    const uint32_t* patch_roots;
    const GpuPatchNode* patch_nodes;
    const GpuElementShading* element_shading;
    const vec4* vertex_radiance;

    bool trace_closest(vec3, vec3, float, float&, uint&, float&, float&) const { return false; }
    GpuPrimitive traced_primitive(uint i) const { return primitives[i]; }

#include "shared/integrators/patch_lookup.h"
#include "shared/integrators/radiosity_display.h"
};

} // namespace shading_test

namespace {

glm::vec3 barycentrics(const radiosity::PatchNode& n, glm::vec3 p) {
    glm::vec3 e1 = n.v[1] - n.v[0], e2 = n.v[2] - n.v[0], d = p - n.v[0];
    float d11 = glm::dot(e1, e1), d12 = glm::dot(e1, e2), d22 = glm::dot(e2, e2);
    float d1 = glm::dot(d, e1), d2 = glm::dot(d, e2);
    float det = d11 * d22 - d12 * d12;
    float v = (d22 * d1 - d12 * d2) / det, w = (d11 * d2 - d12 * d1) / det;
    return {1.0f - v - w, v, w};
}

Scene cornell(float patch_size) {
    Scene s = builtin_cornell_box();
    s.radiosity.patch_size = patch_size;
    return s;
}

} // namespace

TEST_CASE("meshing: patches are at most the patch size and cover the surfaces") {
    Scene scene = cornell(100.0f);
    FlatScene flat = flatten_scene(scene);
    radiosity::PatchMesh mesh = radiosity::build_patch_mesh(scene, flat, scene.radiosity);
    double area = 0.0;
    for (uint32_t t = 0; t < flat.triangle_count; ++t)
        area += shader::primitive_area(flat.primitives[t]);
    double front = 0.0;
    for (const radiosity::Element& e : mesh.elements) {
        const radiosity::PatchNode& n = mesh.nodes[e.node];
        for (int k = 0; k < 3; ++k)
            CHECK(glm::length(n.v[k] - n.v[(k + 1) % 3]) <= 100.0f * 1.0001f);
        if (e.side == 0) front += e.area;
    }
    CHECK(front == Approx(area).epsilon(1e-4));
    // The room's walls keep only their inner sides; the blocks' faces keep both (their
    // insides see one another). The left wall, a slightly warped quad, is one surface.
    std::vector<uint32_t> on = test::element_meshes(scene, mesh);
    std::map<std::string, std::set<uint32_t>> sides, surfaces;
    for (size_t i = 0; i < mesh.elements.size(); ++i) {
        sides[scene.meshes[on[i]].name].insert(mesh.elements[i].side);
        surfaces[scene.meshes[on[i]].name].insert(mesh.surface_of(mesh.elements[i]));
    }
    for (const char* wall : {"floor", "ceiling", "back wall", "left wall", "right wall"})
        CHECK(sides[wall] == std::set<uint32_t>{0});
    CHECK(sides["tall block side 1"] == std::set<uint32_t>{0, 1});
    CHECK(surfaces["left wall"].size() == 1);
    CHECK(surfaces["floor"] != surfaces["left wall"]);
}

TEST_CASE("meshing: too many patches, or nothing to mesh, is an input error") {
    Scene scene = cornell(1.0f);
    FlatScene flat = flatten_scene(scene);
    try {
        radiosity::build_patch_mesh(scene, flat, scene.radiosity);
        FAIL("expected an InputError");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).find("max_patches") != std::string::npos);
    }
    Scene spheres = test::empty_scene();
    spheres.materials.push_back(Material{});
    spheres.spheres.push_back(Sphere{});
    FlatScene sflat = flatten_scene(spheres);
    CHECK_THROWS_AS(radiosity::build_patch_mesh(spheres, sflat, spheres.radiosity), InputError);
}

TEST_CASE("adaptive subdivision: balanced trees, T-vertices followed, shading continuous") {
    Scene scene = cornell(200.0f);
    FlatScene flat = flatten_scene(scene);
    radiosity::PatchMesh mesh = radiosity::build_patch_mesh(scene, flat, scene.radiosity);
    // Refine three times around a point on the floor, as a sharp shadow would.
    const glm::vec3 spot(180.0f, 0.0f, 170.0f);
    std::vector<uint32_t> origin;
    for (int round = 0; round < 3; ++round) {
        std::vector<uint32_t> leaves;
        for (uint32_t i = 0; i < mesh.nodes.size(); ++i) {
            const radiosity::PatchNode& n = mesh.nodes[i];
            glm::vec3 c = (n.v[0] + n.v[1] + n.v[2]) / 3.0f;
            if (n.child == kInvalid && glm::length(c - spot) < 120.0f) leaves.push_back(i);
        }
        size_t before = mesh.elements.size();
        origin = radiosity::split_leaves(mesh, scene, leaves);
        CHECK(mesh.elements.size() > before);
    }
    // Each new element comes from the same side of an ancestor-or-self leaf.
    for (size_t e = 0; e < origin.size(); ++e)
        REQUIRE(origin[e] != kInvalid);

    std::mt19937 rng(5);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    std::vector<glm::vec3> radiance(mesh.elements.size());
    for (glm::vec3& r : radiance)
        r = glm::vec3(value(rng), value(rng), value(rng));
    radiosity::Shading shading = radiosity::make_shading(mesh, radiance);

    // Corners of leaves, per surface.
    const float q = mesh.quantum;
    auto key = [&](uint32_t surface, glm::vec3 p) {
        return std::make_tuple(surface, std::llround(p.x / q), std::llround(p.y / q),
                               std::llround(p.z / q));
    };
    std::set<std::tuple<uint32_t, long long, long long, long long>> corners;
    for (const radiosity::PatchNode& n : mesh.nodes)
        if (n.child == kInvalid)
            for (const glm::vec3& v : n.v)
                corners.insert(key(mesh.roots[n.root].surface, v));
    size_t t_vertices = 0;
    for (size_t i = 0; i < mesh.elements.size(); ++i) {
        const radiosity::Element& e = mesh.elements[i];
        const radiosity::PatchNode& n = mesh.nodes[e.node];
        uint32_t surface = mesh.surface_of(e);
        const uint32_t mids[3] = {shading.elements[i].mid01, shading.elements[i].mid12,
                                  shading.elements[i].mid20};
        for (int k = 0; k < 3; ++k) {
            glm::vec3 a = n.v[k], b = n.v[(k + 1) % 3], m = 0.5f * (a + b);
            // Balanced: no neighbour two levels finer (no vertex at a quarter point) ...
            CHECK_FALSE(corners.count(key(surface, 0.5f * (a + m))));
            CHECK_FALSE(corners.count(key(surface, 0.5f * (m + b))));
            // ... and a vertex at the midpoint is one the element's shading follows.
            bool t_vertex = corners.count(key(surface, m)) > 0;
            CHECK(t_vertex == (mids[k] != kInvalid));
            t_vertices += t_vertex;
        }
    }
    CHECK(t_vertices > 0);

    // Gouraud shading agrees on both sides of every edge shared within a surface.
    std::vector<shader::GpuPatchNode> nodes = radiosity::gpu_patch_nodes(mesh);
    shading_test::ShadingContext ctx{};
    ctx.primitives = flat.primitives.data();
    ctx.materials = flat.materials.data();
    ctx.patch_roots = mesh.root_node_of_prim.data();
    ctx.patch_nodes = nodes.data();
    ctx.element_shading = shading.elements.data();
    ctx.vertex_radiance = shading.vertex_radiance.data();
    double worst = 0.0;
    size_t compared = 0;
    for (size_t i = 0; i < mesh.elements.size(); ++i) {
        const radiosity::Element& e = mesh.elements[i];
        if (e.side != 0) continue;
        const radiosity::PatchNode& n = mesh.nodes[e.node];
        for (int k = 0; k < 3; ++k)
            for (float t : {0.13f, 0.37f, 0.5f, 0.71f}) {
                glm::vec3 p = glm::mix(n.v[k], n.v[(k + 1) % 3], t);
                glm::vec3 here = ctx.gouraud_radiance(uint32_t(i), barycentrics(n, p));
                // The same point seen in every other front element of the surface holding it.
                for (size_t j = 0; j < mesh.elements.size(); ++j) {
                    const radiosity::Element& f = mesh.elements[j];
                    if (j == i || f.side != 0 || mesh.surface_of(f) != mesh.surface_of(e)) continue;
                    glm::vec3 b = barycentrics(mesh.nodes[f.node], p);
                    if (b.x < -1e-4f || b.y < -1e-4f || b.z < -1e-4f) continue;
                    glm::vec3 there = ctx.gouraud_radiance(uint32_t(j), b);
                    worst = std::max(worst, double(glm::length(here - there)));
                    compared++;
                }
            }
    }
    INFO(compared << " shared edge points compared");
    CHECK(compared > 1000);
    CHECK(worst < 1e-4);
    // The lookup the display uses finds, from a primitive's barycentrics, the leaf whose
    // corners enclose the point.
    for (uint32_t prim = 0; prim < flat.triangle_count; prim += 3) {
        glm::vec3 b(0.2f, 0.3f, 0.5f);
        uint32_t leaf = ctx.patch_leaf_at(mesh.root_node_of_prim[prim], b);
        const shader::GpuPrimitive& p = flat.primitives[prim];
        glm::vec3 x = 0.2f * glm::vec3(p.p0) + 0.3f * glm::vec3(p.p1) + 0.5f * glm::vec3(p.p2);
        const radiosity::PatchNode& n = mesh.nodes[leaf];
        glm::vec3 local = b.x * n.v[0] + b.y * n.v[1] + b.z * n.v[2];
        CHECK(glm::length(local - x) < 1e-2f);
        CHECK(n.child == kInvalid);
    }
}
