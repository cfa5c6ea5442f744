#include "scene/loader.h"

#include "scene_test_util.h"

#include <filesystem>

using namespace lantern;
using lantern::test::check_near;
using lantern::test::scene_fixture;

namespace {

Scene load(const std::string& text, const std::string& base_dir = "") {
    return load_scene_json(text, "test.json", base_dir);
}

// A one-triangle scene with the given transform, for checking where vertices end up.
TriangleMesh transformed_triangle(const std::string& transform) {
    Scene s = load(R"({"materials": {"m": {"type": "diffuse"}},
                       "shapes": [{"type": "triangle", "material": "m",
                                   "vertices": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
                                   "transform": )" +
                   transform + "}]}");
    REQUIRE(s.meshes.size() == 1);
    return s.meshes[0];
}

} // namespace

TEST_CASE("loader: an empty scene has the IR defaults", "[loader]") {
    Scene s = load("{}");
    Scene d;
    CHECK(s.source == "test.json");
    CHECK(s.camera.position == d.camera.position);
    CHECK(s.camera.direction == d.camera.direction);
    CHECK(s.camera.plane_distance == d.camera.plane_distance);
    CHECK(s.camera.focus_distance == d.camera.focus_distance);
    CHECK(s.film.width == d.film.width);
    CHECK(s.film.spp == d.film.spp);
    CHECK(s.integrator == "path");
    CHECK(s.max_depth == d.max_depth);
    CHECK(s.materials.empty());
    CHECK(s.meshes.empty());
}

TEST_CASE("loader: look-at and the notes' camera describe the same view", "[loader][camera]") {
    Scene notes = load(R"({"camera": {"position": [278, 273, -800], "direction": [0, 0, 2],
                                      "up": [0, 1, 0], "plane_distance": 2.8}})");
    Scene look = load(R"({"camera": {"position": [278, 273, -800], "look_at": [278, 273, 0],
                                     "up": [0, 1, 0], "fov": 39.30769}})");
    check_near(notes.camera.position, look.camera.position);
    check_near(notes.camera.direction, glm::vec3(0, 0, 1)); // stored normalised
    check_near(notes.camera.direction, look.camera.direction);
    check_near(notes.camera.up, look.camera.up);
    CHECK(look.camera.plane_distance == Approx(notes.camera.plane_distance).epsilon(1e-5));
    CHECK(look.camera.focus_distance == Approx(800.0f)); // focused on what it looks at
    CHECK(notes.camera.focus_distance == 1.0f);

    Scene lens = load(R"({"camera": {"look_at": [0, 0, 4], "fov": 90,
                                     "aperture_radius": 0.1, "focus_distance": 2.5}})");
    CHECK(lens.camera.plane_distance == Approx(1.0f));
    CHECK(lens.camera.aperture_radius == Approx(0.1f));
    CHECK(lens.camera.focus_distance == Approx(2.5f));

    // The two halves combine freely: orientation from direction, width from fov.
    Scene mixed = load(R"({"camera": {"direction": [1, 0, 0], "fov": 90}})");
    check_near(mixed.camera.direction, {1, 0, 0});
    CHECK(mixed.camera.plane_distance == Approx(1.0f));
}

TEST_CASE("loader: film, integrator and background", "[loader]") {
    Scene s = load(R"({"film": {"resolution": [640, 360], "spp": 1000000, "seed": 4294967295},
                       "integrator": {"type": "ao", "max_depth": 1024},
                       "background": [0.5, 0, 2]})");
    CHECK(s.film.width == 640);
    CHECK(s.film.height == 360);
    CHECK(s.film.spp == 1000000);
    CHECK(s.film.seed == 4294967295u);
    CHECK(s.integrator == "ao"); // names are the renderer's business
    CHECK(s.max_depth == 1024);
    CHECK(s.background == glm::vec3(0.5f, 0.0f, 2.0f));
    CHECK(s.has_emitters());

    Scene t = load(R"({"film": {"width": 16384, "height": 1}, "integrator": "direct"})");
    CHECK(t.film.width == 16384);
    CHECK(t.film.height == 1);
    CHECK(t.film.spp == Film{}.spp);
    CHECK(t.integrator == "direct");
    CHECK(t.max_depth == 8);
}

TEST_CASE("loader: materials keep their names and document order", "[loader]") {
    Scene s = load(R"({"materials": {
        "zeta": {"type": "diffuse", "albedo": [0, 0.5, 1]},
        "alpha": {"type": "diffuse", "emission": [1, 2, 3], "two_sided": true},
        "odd name": {"type": "diffuse"}}})");
    REQUIRE(s.materials.size() == 3);
    CHECK(s.materials[0].name == "zeta");
    CHECK(s.materials[0].albedo == glm::vec3(0.0f, 0.5f, 1.0f));
    CHECK(s.materials[0].emission == glm::vec3(0.0f));
    CHECK_FALSE(s.materials[0].two_sided);
    CHECK(s.materials[1].name == "alpha");
    CHECK(s.materials[1].emission == glm::vec3(1, 2, 3));
    CHECK(s.materials[1].two_sided);
    CHECK(s.materials[2].albedo == glm::vec3(0.8f)); // the IR default
    CHECK(s.materials[2].type == MaterialType::diffuse);
}

TEST_CASE("loader: spheres, quads, triangles and point lights", "[loader]") {
    Scene s = load(R"({"materials": {"a": {"type": "diffuse"}, "b": {"type": "diffuse"}},
        "shapes": [
          {"type": "sphere", "material": "b", "center": [1, 2, 3], "radius": 0.5},
          {"type": "sphere", "name": "moved", "material": "a", "center": [1, 0, 0], "radius": 2,
           "transform": {"scale": 3, "rotate": [0, 0, 90], "translate": [0, 0, 10]}},
          {"type": "quad", "name": "q", "material": "a",
           "corners": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]},
          {"type": "triangle", "material": "b", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}],
        "lights": [{"type": "point", "position": [0, 5, 0], "intensity": 10},
                   {"type": "point", "position": [1, 1, 1], "intensity": [1, 2, 3]},
                   {"type": "point", "position": [0, 0, 0]}]})");
    REQUIRE(s.spheres.size() == 2);
    CHECK(s.spheres[0].center == glm::vec3(1, 2, 3));
    CHECK(s.spheres[0].radius == 0.5f);
    CHECK(s.spheres[0].material == 1);
    check_near(s.spheres[1].center, {0, 3, 10});
    CHECK(s.spheres[1].radius == Approx(6.0f));

    REQUIRE(s.meshes.size() == 2);
    CHECK(s.meshes[0].name == "q");
    CHECK(s.meshes[0].indices == std::vector<uint32_t>{0, 1, 2, 0, 2, 3});
    CHECK(s.meshes[0].material == 0);
    CHECK(s.meshes[1].name == "shapes[3]"); // unnamed shapes are named by their place
    CHECK(s.meshes[1].indices == std::vector<uint32_t>{0, 1, 2});
    CHECK(s.meshes[1].material == 1);
    CHECK(s.triangle_count() == 3);

    REQUIRE(s.point_lights.size() == 3);
    CHECK(s.point_lights[0].position == glm::vec3(0, 5, 0));
    CHECK(s.point_lights[0].intensity == glm::vec3(10.0f));
    CHECK(s.point_lights[1].intensity == glm::vec3(1, 2, 3));
    CHECK(s.point_lights[2].intensity == PointLight{}.intensity);
}

TEST_CASE("loader: transforms", "[loader][transform]") {
    SECTION("translate") {
        TriangleMesh m = transformed_triangle(R"({"translate": [1, 2, 3]})");
        check_near(m.positions[0], {2, 2, 3});
    }
    SECTION("Euler angles apply X, then Y, then Z") {
        // X then Y takes +Y to +X; Y then X would take it to +Z.
        TriangleMesh m = transformed_triangle(R"({"rotate": [90, 90, 0]})");
        check_near(m.positions[1], {1, 0, 0});
        TriangleMesh z = transformed_triangle(R"({"rotate": [0, 0, 90]})");
        check_near(z.positions[0], {0, 1, 0});
    }
    SECTION("scale, then rotate, then translate") {
        TriangleMesh m = transformed_triangle(
            R"({"translate": [0, 0, 5], "rotate": [0, 0, 90], "scale": [2, 1, 1]})");
        check_near(m.positions[0], {0, 2, 5});
        check_near(m.positions[1], {-1, 0, 5});
    }
    SECTION("a column-major matrix, like glTF") {
        TriangleMesh m = transformed_triangle(
            R"({"matrix": [0, 1, 0, 0,  -1, 0, 0, 0,  0, 0, 1, 0,  7, 8, 9, 1]})");
        check_near(m.positions[0], {7, 9, 9}); // (1,0,0) -> first column + translation
        check_near(m.positions[1], {6, 8, 9}); // (0,1,0) -> second column + translation
        CHECK(m.indices == std::vector<uint32_t>{0, 1, 2});
    }
    SECTION("a mirror keeps the front face in front by flipping the winding") {
        TriangleMesh m = transformed_triangle(R"({"scale": [-1, 1, 1]})");
        CHECK(m.indices == std::vector<uint32_t>{0, 2, 1});
        // The flipped triangle's normal is the mirror image of the original's.
        glm::vec3 a = m.positions[m.indices[0]], b = m.positions[m.indices[1]],
                  c = m.positions[m.indices[2]];
        check_near(glm::normalize(glm::cross(b - a, c - a)), glm::normalize(glm::vec3(-1, 1, 1)));
    }
    SECTION("a sphere under a similarity matrix") {
        Scene s = load(R"({"materials": {"m": {"type": "diffuse"}}, "shapes": [
            {"type": "sphere", "material": "m", "center": [0, 0, 0], "radius": 1,
             "transform": {"matrix": [0, 2, 0, 0,  -2, 0, 0, 0,  0, 0, 2, 0,  1, 1, 1, 1]}}]})");
        check_near(s.spheres[0].center, {1, 1, 1});
        CHECK(s.spheres[0].radius == Approx(2.0f));
    }
}

TEST_CASE("loader: glTF models inside a JSON scene", "[loader][gltf]") {
    Scene s = load_scene_file(scene_fixture("mesh-scene.json"));
    // mesh-scene.json: quad.gltf with its own materials, again (shared materials), once
    // with a material override and a transform, and quad.glb.
    REQUIRE(s.materials.size() == 1 + 2 + 2);
    CHECK(s.materials[0].name == "floor");
    CHECK(s.materials[1].name == "quad.gltf/glow");
    CHECK(s.materials[2].name == "quad.gltf/default");
    CHECK(s.materials[3].name == "quad.glb/glow");
    REQUIRE(s.meshes.size() == 4 * 2);
    CHECK(s.triangle_count() == 4 * 3);

    // First reference: as in the file.
    CHECK(s.meshes[0].name == "first/quad.gltf/quad#0");
    CHECK(s.meshes[0].material == 1);
    CHECK(s.meshes[1].material == 2);
    // Second reference to the same file shares its materials.
    CHECK(s.meshes[2].material == 1);
    CHECK(s.meshes[2].name == "quad.gltf/quad#0");
    CHECK(s.meshes[3].name == "quad.gltf/triangle");
    // The override applies to every primitive; the transform comes on top of the nodes'.
    CHECK(s.meshes[4].material == 0);
    CHECK(s.meshes[5].material == 0);
    check_near(s.meshes[4].positions[0], s.meshes[0].positions[0] + glm::vec3(0, 0, -3));
    // The .glb holds the same model.
    CHECK(s.meshes[6].positions == s.meshes[0].positions);
    CHECK(s.meshes[6].material == 3);
    CHECK(s.has_emitters());
}

TEST_CASE("loader: file dispatch ignores the case of the extension", "[loader]") {
    std::string dir = lantern::test::temp_dir("scene-ext");
    std::string upper = dir + "/CORNELL.JSON";
    std::filesystem::copy_file(lantern::test::source_path("scenes/cornell-box.json"), upper);
    CHECK(load_scene_file(upper).triangle_count() == 32);
    std::string gltf = dir + "/Quad.GLTF";
    std::filesystem::copy_file(scene_fixture("quad.gltf"), gltf);
    CHECK(load_scene_file(gltf).triangle_count() == 3);
    std::filesystem::remove_all(dir);
}
