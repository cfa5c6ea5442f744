#include "bvh/bvh.h"
#include "bvh/gpu_layout.h"
#include "render/flat_scene.h"

#include <catch2/catch.hpp>

#include <random>

using namespace lantern;

namespace {

std::vector<shader::GpuPrimitive> random_primitives(size_t triangles, size_t spheres, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> pos(-10.0f, 10.0f), small(-0.5f, 0.5f), rad(0.05f, 0.5f);
    Scene s;
    s.materials.push_back(Material{});
    TriangleMesh mesh;
    for (size_t i = 0; i < triangles; ++i) {
        glm::vec3 c(pos(rng), pos(rng), pos(rng));
        for (int k = 0; k < 3; ++k) {
            mesh.indices.push_back(uint32_t(mesh.positions.size()));
            mesh.positions.push_back(c + glm::vec3(small(rng), small(rng), small(rng)));
        }
    }
    s.meshes.push_back(mesh);
    for (size_t i = 0; i < spheres; ++i)
        s.spheres.push_back(Sphere{glm::vec3(pos(rng), pos(rng), pos(rng)), rad(rng), 0});
    return flatten_scene(s).primitives;
}

} // namespace

TEST_CASE("BVH invariants: every primitive in exactly one leaf, boxes contain their children") {
    for (size_t n : {size_t(1), size_t(3), size_t(100), size_t(5000)}) {
        auto prims = random_primitives(n, n / 10, uint32_t(n));
        auto bounds = primitive_bounds(prims);
        Bvh bvh = build_bvh(bounds);
        std::vector<int> seen(prims.size(), 0);
        size_t leaves = 0;
        for (const BvhNode& node : bvh.nodes) {
            if (node.is_leaf()) {
                leaves++;
                for (uint32_t i = node.first; i < node.first + node.count; ++i) {
                    seen[bvh.prim_order[i]]++;
                    REQUIRE(node.bounds.contains(bounds[bvh.prim_order[i]]));
                }
            } else {
                REQUIRE(node.first + 1 < bvh.nodes.size());
                REQUIRE(node.bounds.contains(bvh.nodes[node.first].bounds));
                REQUIRE(node.bounds.contains(bvh.nodes[node.first + 1].bounds));
            }
        }
        for (int c : seen) REQUIRE(c == 1);
        CHECK(bvh.depth <= BvhBuildOptions{}.max_depth);
        CHECK(bvh.nodes.size() == 2 * leaves - 1);
        CHECK(bvh_sah_cost(bvh) > 0.0);
    }
}

TEST_CASE("SAH beats a tree that never splits") {
    auto prims = random_primitives(2000, 0, 5);
    auto bounds = primitive_bounds(prims);
    Bvh bvh = build_bvh(bounds);
    CHECK(bvh_sah_cost(bvh) < 0.05 * double(prims.size()));
}

TEST_CASE("GPU BVH2 layout references every primitive once and only valid nodes") {
    auto prims = random_primitives(777, 33, 11);
    Bvh bvh = build_bvh(primitive_bounds(prims));
    GpuBvh g = make_gpu_bvh2(bvh, prims);
    REQUIRE(g.primitives.size() == prims.size());
    std::vector<int> seen(prims.size(), 0);
    for (const auto& n : g.nodes) {
        for (int side = 0; side < 2; ++side) {
            uint32_t index = glm::floatBitsToUint(side ? n.right_min.w : n.left_min.w);
            uint32_t count = glm::floatBitsToUint(side ? n.right_max.w : n.left_max.w);
            if (count == 0) {
                REQUIRE(index < g.nodes.size());
            } else {
                for (uint32_t i = index; i < index + count; ++i)
                    seen[shader::prim_global_id(g.primitives[i])]++;
            }
        }
    }
    for (int c : seen) REQUIRE(c == 1);
}

TEST_CASE("GPU BVH2 of a single primitive has a leaf root and an empty slot") {
    auto prims = random_primitives(1, 0, 3);
    GpuBvh g = make_gpu_bvh2(build_bvh(primitive_bounds(prims)), prims);
    REQUIRE(g.nodes.size() == 1);
    CHECK(glm::floatBitsToUint(g.nodes[0].left_max.w) == 1u);
    CHECK(glm::floatBitsToUint(g.nodes[0].right_min.w) == shader::INVALID_ID);
}
