#include "scene/loader.h"

#include "scene_test_util.h"

#include <filesystem>

using namespace lantern;
using lantern::test::source_path;

namespace {

void check_same_scene(const Scene& a, const Scene& b) {
    CHECK(a.camera.position == b.camera.position);
    CHECK(a.camera.direction == b.camera.direction);
    CHECK(a.camera.up == b.camera.up);
    CHECK(a.camera.plane_distance == b.camera.plane_distance);
    CHECK(a.camera.aperture_radius == b.camera.aperture_radius);
    CHECK(a.camera.focus_distance == b.camera.focus_distance);
    CHECK(a.film.width == b.film.width);
    CHECK(a.film.height == b.film.height);
    CHECK(a.film.spp == b.film.spp);
    CHECK(a.film.seed == b.film.seed);
    CHECK(a.integrator == b.integrator);
    CHECK(a.max_depth == b.max_depth);
    CHECK(a.background == b.background);
    REQUIRE(a.materials.size() == b.materials.size());
    for (size_t i = 0; i < a.materials.size(); ++i) {
        CHECK(a.materials[i].name == b.materials[i].name);
        CHECK(a.materials[i].albedo == b.materials[i].albedo);
        CHECK(a.materials[i].emission == b.materials[i].emission);
        CHECK(a.materials[i].two_sided == b.materials[i].two_sided);
    }
    REQUIRE(a.meshes.size() == b.meshes.size());
    for (size_t i = 0; i < a.meshes.size(); ++i) {
        CHECK(a.meshes[i].name == b.meshes[i].name);
        CHECK(a.meshes[i].positions == b.meshes[i].positions);
        CHECK(a.meshes[i].indices == b.meshes[i].indices);
        CHECK(a.meshes[i].material == b.meshes[i].material);
    }
    CHECK(a.spheres.size() == b.spheres.size());
    CHECK(a.point_lights.size() == b.point_lights.size());
}

const TriangleMesh& mesh_named(const Scene& scene, const std::string& name) {
    for (const TriangleMesh& mesh : scene.meshes) {
        if (mesh.name == name) return mesh;
    }
    FAIL("no mesh named " << name);
    return scene.meshes.front();
}

} // namespace

TEST_CASE("cornell box: the scene file loads as published", "[cornell]") {
    Scene s = load_scene_file(source_path("scenes/cornell-box.json"));
    CHECK(s.source == source_path("scenes/cornell-box.json"));
    CHECK(s.meshes.size() == 16);
    CHECK(s.triangle_count() == 32);
    CHECK(s.spheres.empty());
    CHECK(s.point_lights.empty());
    REQUIRE(s.materials.size() == 4);
    CHECK(s.materials[0].name == "white");
    CHECK(s.materials[3].name == "light");
    CHECK(s.materials[3].emission == glm::vec3(18.387f, 13.9873f, 6.75357f));
    CHECK(s.has_emitters());
    CHECK(s.background == glm::vec3(0.0f));

    CHECK(s.camera.position == glm::vec3(278, 273, -800));
    CHECK(s.camera.direction == glm::vec3(0, 0, 1));
    CHECK(s.camera.up == glm::vec3(0, 1, 0));
    CHECK(s.camera.plane_distance == Approx(2.8f));
    CHECK(camera_vfov_degrees(s.camera) == Approx(39.3077).epsilon(1e-5));
    CHECK(s.film.width == 256);
    CHECK(s.film.height == 256);
    CHECK(s.film.spp == 64);
    CHECK(s.film.seed == 0);
    CHECK(s.integrator == "path");
    CHECK(s.max_depth == 8);

    // The quad winding (0,1,2),(0,2,3) gives the front normal cross(c1-c0, c2-c0): the
    // light must face down into the box, the floor up.
    const TriangleMesh& light = mesh_named(s, "light");
    CHECK(light.material == 3);
    CHECK(light.indices == std::vector<uint32_t>{0, 1, 2, 0, 2, 3});
    for (size_t t = 0; t < 2; ++t) {
        glm::vec3 p0 = light.positions[light.indices[3 * t]];
        glm::vec3 p1 = light.positions[light.indices[3 * t + 1]];
        glm::vec3 p2 = light.positions[light.indices[3 * t + 2]];
        glm::vec3 n = glm::normalize(glm::cross(p1 - p0, p2 - p0));
        CHECK(n.y == Approx(-1.0f));
    }
    const TriangleMesh& floor = mesh_named(s, "floor");
    glm::vec3 n = glm::cross(floor.positions[1] - floor.positions[0],
                             floor.positions[2] - floor.positions[0]);
    CHECK(glm::normalize(n).y == Approx(1.0f));
}

TEST_CASE("cornell box: the built-in scene equals the file", "[cornell]") {
    Scene file = load_scene_file(source_path("scenes/cornell-box.json"));
    Scene builtin = builtin_cornell_box();
    CHECK(builtin.source == "scenes/cornell-box.json (built in)");
    check_same_scene(builtin, file);
}

TEST_CASE("scenes: every scene shipped under scenes/ loads", "[cornell][scenes]") {
    namespace fs = std::filesystem;
    size_t count = 0;
    for (const auto& entry : fs::recursive_directory_iterator(source_path("scenes"))) {
        std::string ext = entry.path().extension().string();
        if (ext != ".json" && ext != ".gltf" && ext != ".glb") continue;
        INFO(entry.path().string());
        Scene s = load_scene_file(entry.path().string());
        CHECK(s.has_emitters());
        ++count;
    }
    CHECK(count >= 1);
}
