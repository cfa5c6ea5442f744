// The bvh8q layout: its structure, its conservative quantised boxes, and its traversal
// (common/bvh8q_traverse.glsl compiled as C++) against testing every primitive.
#include "random_scene.h"

#include "bvh/bvh.h"
#include "bvh/gpu_layout.h"
#include "shared/data/bvh_node.h"
#include "shared/math/intersect.h"

#include <catch2/catch.hpp>

using namespace lantern;
using namespace lantern::shader;

namespace {

// The C++ context of the traversal: the node and primitive arrays as members.
struct Bvh8qCpu {
    const GpuWideNode* wide_nodes;
    const GpuPrimitive* primitives;

    uvec2 bvh8q_bases() const { return uvec2(0u); }
    GpuWideNode bvh8q_load_node(uvec2, uint i) const { return wide_nodes[i]; }
    GpuPrimitive bvh8q_load_prim(uvec2, uint i) const { return primitives[i]; }

#include "common/bvh8q_traverse.glsl"
};

uint32_t byte_of(uint32_t lo, uint32_t hi, uint32_t slot) {
    return ((slot < 4 ? lo : hi) >> (8 * (slot & 3))) & 0xffu;
}

struct Decoded {
    bool used = false;
    bool inner = false;
    uint32_t first = 0; // child node or first primitive
    uint32_t count = 0; // primitives of a leaf
    Aabb box;
};

Decoded decode(const GpuWideNode& n, uint32_t s) {
    Decoded d;
    uint32_t meta = byte_of(n.index.z, n.index.w, s);
    if (meta == 0) return d;
    d.used = true;
    uint32_t ew = floatBitsToUint(n.origin_exp.w);
    uint32_t imask = ew >> 24;
    d.inner = (imask >> s) & 1u;
    if (d.inner) {
        d.first = n.index.x + uint32_t(__builtin_popcount(imask & ((1u << s) - 1u)));
    } else {
        d.first = n.index.y + (meta & 31u);
        d.count = uint32_t(__builtin_popcount(meta >> 5));
    }
    glm::vec3 origin(n.origin_exp);
    uint32_t lo[3][2] = {
        {n.q_lo_xy.x, n.q_lo_xy.y}, {n.q_lo_xy.z, n.q_lo_xy.w}, {n.q_lo_z_hi_x.x, n.q_lo_z_hi_x.y}};
    uint32_t hi[3][2] = {
        {n.q_lo_z_hi_x.z, n.q_lo_z_hi_x.w}, {n.q_hi_yz.x, n.q_hi_yz.y}, {n.q_hi_yz.z, n.q_hi_yz.w}};
    for (int a = 0; a < 3; ++a) {
        float scale = uintBitsToFloat(((ew >> (8 * a)) & 0xffu) << 23);
        d.box.min[a] = origin[a] + scale * float(byte_of(lo[a][0], lo[a][1], s));
        d.box.max[a] = origin[a] + scale * float(byte_of(hi[a][0], hi[a][1], s));
    }
    return d;
}

Aabb box_of(const GpuPrimitive& p) {
    return primitive_bounds(p);
}

// The exact bounds of every primitive below wide node `i`.
Aabb subtree_box(const GpuBvh& g, uint32_t i) {
    Aabb box;
    for (uint32_t s = 0; s < 8; ++s) {
        Decoded d = decode(g.wide_nodes[i], s);
        if (!d.used) continue;
        if (d.inner) {
            box.grow(subtree_box(g, d.first));
        } else {
            for (uint32_t k = d.first; k < d.first + d.count; ++k)
                box.grow(box_of(g.primitives[k]));
        }
    }
    return box;
}

} // namespace

TEST_CASE("bvh8q: every primitive once, valid children, boxes that contain what they hold") {
    for (size_t n : {size_t(1), size_t(2), size_t(7), size_t(100), size_t(5000)}) {
        FlatScene flat = flatten_scene(test::random_soup(n, n / 10, uint32_t(n)));
        Bvh bvh = build_bvh(primitive_bounds(flat.primitives));
        GpuBvh g = make_gpu_bvh8q(bvh, flat.primitives);
        REQUIRE(g.primitives.size() == flat.primitives.size());
        std::vector<int> seen(flat.primitives.size(), 0);
        std::vector<int> parents(g.wide_nodes.size(), 0);
        for (const GpuWideNode& node : g.wide_nodes) {
            for (uint32_t s = 0; s < 8; ++s) {
                Decoded d = decode(node, s);
                if (!d.used) continue;
                if (d.inner) {
                    REQUIRE(d.first < g.wide_nodes.size());
                    parents[d.first]++;
                    // The slot's quantised box holds every primitive below the child.
                    REQUIRE(d.box.contains(subtree_box(g, d.first)));
                } else {
                    REQUIRE(d.count >= 1);
                    REQUIRE(d.count <= WIDE_MAX_LEAF_PRIMS);
                    for (uint32_t i = d.first; i < d.first + d.count; ++i) {
                        REQUIRE(i < g.primitives.size());
                        seen[prim_global_id(g.primitives[i])]++;
                        REQUIRE(d.box.contains(box_of(g.primitives[i])));
                    }
                }
            }
        }
        for (int c : seen)
            REQUIRE(c == 1);
        for (size_t i = 1; i < parents.size(); ++i)
            REQUIRE(parents[i] == 1);
        CHECK(parents[0] == 0);
        CHECK(g.depth <= bvh.depth);
    }
}

TEST_CASE("bvh8q: the collapse fills its nodes (at least 5 of 8 slots on average)") {
    FlatScene flat = flatten_scene(test::random_soup(20000, 0, 21));
    GpuBvh g = make_gpu_bvh8q(build_bvh(primitive_bounds(flat.primitives)), flat.primitives);
    size_t used = 0;
    for (const GpuWideNode& node : g.wide_nodes)
        for (uint32_t s = 0; s < 8; ++s)
            used += decode(node, s).used;
    double mean = double(used) / double(g.wide_nodes.size());
    INFO("mean slots used " << mean << " over " << g.wide_nodes.size() << " nodes");
    CHECK(mean >= 5.0);
}

TEST_CASE("bvh8q texels: a header, five texels a node, three a primitive") {
    FlatScene flat = flatten_scene(test::random_soup(300, 10, 4));
    GpuBvh g = make_gpu_bvh8q(build_bvh(primitive_bounds(flat.primitives)), flat.primitives);
    std::vector<glm::uvec4> t = bvh8q_texels(g);
    REQUIRE(t.size() == 1 + 5 * g.wide_nodes.size() + 3 * g.primitives.size());
    CHECK(t[0].x == 1u);
    CHECK(t[0].y == 1u + 5u * g.wide_nodes.size());
    CHECK(t[1 + 5 * 2 + 1] == g.wide_nodes[2].index);
    CHECK(uintBitsToFloat(t[t[0].y + 3 * 7 + 2].w) == g.primitives[7].p2.w);
}

TEST_CASE("bvh8q traversal (as C++) finds what testing every primitive finds") {
    for (uint32_t seed : {1u, 2u}) {
        FlatScene flat = flatten_scene(test::random_soup(2000, seed == 1 ? 0 : 150, seed));
        Bvh bvh = build_bvh(primitive_bounds(flat.primitives));
        GpuBvh g = make_gpu_bvh8q(bvh, flat.primitives);
        Bvh8qCpu cpu{g.wide_nodes.data(), g.primitives.data()};
        auto rays = test::random_rays(8000, seed + 10);
        size_t same = 0, occluded_same = 0, hits = 0;
        double max_rel_t = 0.0;
        for (const GpuRay& r : rays) {
            vec3 o(r.origin_tmin), d(r.direction_tmax);
            float t, u, v;
            uint prim;
            bool hit = cpu.trace_closest(o, d, r.direction_tmax.w, t, prim, u, v);
            GpuHit ref = test::brute_force_hit(flat, r, false);
            uint32_t id = hit ? prim_global_id(g.primitives[prim]) : INVALID_ID;
            if (id == ref.prim) {
                same++;
                if (hit) {
                    hits++;
                    max_rel_t = std::max(max_rel_t, double(std::abs(t - ref.t) / ref.t));
                }
            } else if (hit && ref.prim != INVALID_ID && t == ref.t) {
                same++; // two primitives at exactly the same distance
            }
            bool occluded = cpu.trace_occluded(o, d, r.direction_tmax.w);
            occluded_same += occluded == (test::brute_force_hit(flat, r, true).prim != INVALID_ID);
        }
        INFO("seed " << seed << ": same " << same << " / " << rays.size() << ", hits " << hits);
        CHECK(same == rays.size());
        CHECK(occluded_same == rays.size());
        CHECK(hits > rays.size() / 5);
        CHECK(max_rel_t == 0.0); // the same arithmetic as shared/math/intersect.h
    }
}

TEST_CASE("bvh8q traversal of an empty scene and of a single triangle") {
    FlatScene empty;
    GpuBvh g = make_gpu_bvh8q(build_bvh({}), empty.primitives);
    REQUIRE(g.wide_nodes.size() == 1);
    Bvh8qCpu cpu{g.wide_nodes.data(), g.primitives.data()};
    float t, u, v;
    uint prim;
    CHECK_FALSE(cpu.trace_closest(vec3(0.0f), vec3(0.0f, 0.0f, 1.0f), FLOAT_MAX, t, prim, u, v));

    Scene one;
    one.materials.push_back(Material{});
    TriangleMesh m;
    m.positions = {glm::vec3(-1, -1, 5), glm::vec3(1, -1, 5), glm::vec3(0, 1, 5)};
    m.indices = {0, 1, 2};
    one.meshes.push_back(m);
    FlatScene flat = flatten_scene(one);
    g = make_gpu_bvh8q(build_bvh(primitive_bounds(flat.primitives)), flat.primitives);
    Bvh8qCpu cpu1{g.wide_nodes.data(), g.primitives.data()};
    REQUIRE(cpu1.trace_closest(vec3(0.0f), vec3(0.0f, 0.0f, 1.0f), FLOAT_MAX, t, prim, u, v));
    CHECK(t == Approx(5.0f));
    CHECK_FALSE(cpu1.trace_closest(vec3(0.0f), vec3(0.0f, 0.0f, 1.0f), 4.0f, t, prim, u, v));
    CHECK(cpu1.trace_occluded(vec3(0.0f), vec3(0.0f, 0.0f, 1.0f), 6.0f));
    CHECK_FALSE(cpu1.trace_occluded(vec3(0.0f), vec3(0.0f, 0.0f, -1.0f), FLOAT_MAX));
}
