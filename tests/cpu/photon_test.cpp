// The photon map's structure on the CPU (engine/cpu/photon_mapper.h's hashed grid) and the
// alternative the bench measures it against (tools/experiments/photon_kdtree.h): radius
// queries against brute force. The photon mapper itself is tested on both backends in
// tests/integrator/photon_test.cpp.
#include "render_support.h"
#include "support.h"

#include "experiments/photon_kdtree.h"
#include "cpu/photon_mapper.h"
#include "io/compare.h"
#include "scene/loader.h"
#include "shared/data/photon_grid.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>
#include <set>

using namespace lantern;

TEST_CASE("photon grid and kd-tree: radius queries find exactly the photons brute force finds") {
    Scene scene = test::load_photon_scene("scenes/cornell-box.json", 20000, 16);
    cpu::PreparedScene mapper_scene(scene);
    cpu::PhotonMapper mapper(mapper_scene);
    PhotonMaps maps = mapper.trace(0);
    const auto& photons = maps.global;
    REQUIRE(photons.size() > 1000);
    const float r = mapper.initial_radius();
    cpu::PhotonGrid grid = cpu::build_photon_grid(photons, 2.0f * r);
    CHECK(grid.cells.back() == photons.size());
    cpu::PhotonKdTree tree(photons); // the alternative the bench measures
    std::mt19937 rng(7);
    std::uniform_int_distribution<size_t> pick(0, photons.size() - 1);
    std::uniform_real_distribution<float> jitter(-r, r);
    size_t found_total = 0;
    for (int q = 0; q < 300; ++q) {
        glm::vec3 p = glm::vec3(photons[pick(rng)].position) +
                      glm::vec3(jitter(rng), jitter(rng), jitter(rng));
        std::set<uint32_t> brute, grid_found;
        for (uint32_t i = 0; i < photons.size(); ++i) {
            glm::vec3 d = glm::vec3(photons[i].position) - p;
            if (glm::dot(d, d) < r * r) brute.insert(i);
        }
        shader::PhotonBuckets b = shader::photon_lookup_buckets(p, grid.cell_size, grid.table_size);
        for (uint32_t k = 0; k < b.count; ++k)
            for (uint32_t j = grid.cells[b.entry[k]]; j < grid.cells[b.entry[k] + 1]; ++j) {
                glm::vec3 d = glm::vec3(photons[grid.index[j]].position) - p;
                if (glm::dot(d, d) < r * r) CHECK(grid_found.insert(grid.index[j]).second);
            }
        CHECK(brute == grid_found);
        std::set<uint32_t> tree_found;
        tree.within(p, r, [&](uint32_t i) { CHECK(tree_found.insert(i).second); });
        CHECK(brute == tree_found);
        found_total += brute.size();
    }
    CHECK(found_total > 300);
}
