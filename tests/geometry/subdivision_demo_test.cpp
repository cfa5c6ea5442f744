// The subdivision demo's shapes (scene/subdivision.h: OpenSubdiv, and Doo-Sabin) as the notes
// analyse meshes: each a closed, consistently oriented surface with χ = 2.
#include "support.h"

#include "geometry/mesh_analysis.h"
#include "scene/loader.h"

#include <catch2/catch.hpp>

using namespace lantern;

TEST_CASE("subdivision: the demo's shapes are closed surfaces of genus 0", "[subdivision]") {
    const Scene scene = load_scene_file(test::source_path("scenes/geometry/subdivision.json"));
    size_t subdivided = 0;
    for (const TriangleMesh& mesh : scene.meshes) {
        if (mesh.triangle_count() < 100) continue; // the floor and the light
        ++subdivided;
        const MeshAnalysis a = analyse_mesh(mesh.positions, mesh.indices);
        INFO(mesh.name);
        CHECK(a.boundary_edges == 0);
        CHECK(a.oriented);
        CHECK(a.euler == 2);
        CHECK(a.degenerate_faces == 0);
    }
    CHECK(subdivided == 5);
}
