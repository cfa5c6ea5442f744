// The multi-threaded binned SAH builder: the same tree on any number of threads, and trees as
// good as Embree's own high-quality builder on the SAH metric.
#include "random_scene.h"
#include "support.h"

#include "bvh/bvh.h"
#include "bvh/gpu_layout.h"
#include "experiments/embree_bvh.h"
#include "scene/loader.h"

#include <catch2/catch.hpp>

using namespace lantern;

TEST_CASE("the parallel build equals the single-threaded build") {
    FlatScene flat = flatten_scene(test::random_soup(100000, 500, 17));
    auto bounds = primitive_bounds(flat.primitives);
    BvhBuildOptions serial;
    serial.parallel = false;
    Bvh a = build_bvh(bounds);
    Bvh b = build_bvh(bounds, serial);
    REQUIRE(a.nodes.size() == b.nodes.size());
    CHECK(a.prim_order == b.prim_order);
    CHECK(a.depth == b.depth);
    bool same = true;
    for (size_t i = 0; i < a.nodes.size(); ++i)
        same = same && a.nodes[i].first == b.nodes[i].first &&
               a.nodes[i].count == b.nodes[i].count &&
               a.nodes[i].bounds.min == b.nodes[i].bounds.min &&
               a.nodes[i].bounds.max == b.nodes[i].bounds.max;
    CHECK(same);
}

TEST_CASE("every subtree's primitives are one range of prim_order") {
    FlatScene flat = flatten_scene(test::random_soup(3000, 100, 5));
    Bvh bvh = build_bvh(primitive_bounds(flat.primitives));
    // Leaves in depth-first order must tile prim_order from 0 without gaps.
    std::vector<uint32_t> stack{0};
    uint32_t next = 0;
    while (!stack.empty()) {
        const BvhNode& n = bvh.nodes[stack.back()];
        stack.pop_back();
        if (n.is_leaf()) {
            REQUIRE(n.first == next);
            next += n.count;
        } else {
            stack.push_back(n.first + 1);
            stack.push_back(n.first);
        }
    }
    CHECK(next == flat.primitives.size());
}

TEST_CASE("our SAH cost is within 5 % of Embree's high-quality binary builder") {
    FlatScene soup = flatten_scene(test::random_soup(20000, 200, 9));
    double ours = bvh_sah_cost(build_bvh(primitive_bounds(soup.primitives)));
    double theirs = bvh_sah_cost(cpu::build_embree_bvh(soup.primitives));
    INFO("random soup: ours " << ours << ", embree " << theirs);
    CHECK(ours < 1.05 * theirs);
    CHECK(ours > 0.5 * theirs); // the same metric on similar trees

    std::string path = test::shared_data_path("meshes/bunny.glb");
    SKIP_WITHOUT(path);
    FlatScene bunny = flatten_scene(load_scene_file(path));
    ours = bvh_sah_cost(build_bvh(primitive_bounds(bunny.primitives)));
    theirs = bvh_sah_cost(cpu::build_embree_bvh(bunny.primitives));
    INFO("bunny: ours " << ours << ", embree " << theirs);
    CHECK(ours < 1.05 * theirs);
}

TEST_CASE("Embree's builder output is a valid canonical BVH") {
    FlatScene flat = flatten_scene(test::random_soup(2000, 50, 3));
    auto bounds = primitive_bounds(flat.primitives);
    Bvh bvh = cpu::build_embree_bvh(flat.primitives);
    std::vector<int> seen(flat.primitives.size(), 0);
    for (const BvhNode& n : bvh.nodes) {
        if (!n.is_leaf()) {
            REQUIRE(n.first + 1 < bvh.nodes.size());
            continue;
        }
        for (uint32_t i = n.first; i < n.first + n.count; ++i)
            seen[bvh.prim_order[i]]++;
    }
    for (int c : seen)
        REQUIRE(c >= 1); // spatial splits may reference a primitive twice
    CHECK(bvh_sah_cost(bvh) > 0.0);
}
