#include "scene/scene.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace lantern;

TEST_CASE("camera: look-at builds the notes' camera", "[camera]") {
    Camera c = camera_look_at({1, 2, 3}, {1, 2, 13}, {0, 1, 0}, 90.0f);
    CHECK(c.position == glm::vec3(1, 2, 3));
    CHECK(c.direction.x == Approx(0.0f).margin(1e-7));
    CHECK(c.direction.z == Approx(1.0f));
    CHECK(c.up == glm::vec3(0, 1, 0));
    CHECK(c.plane_distance == Approx(1.0f)); // half-height 1 at distance 1 is 90 degrees
    CHECK(c.focus_distance == Approx(10.0f));
    CHECK(c.aperture_radius == 0.0f);

    Camera d = camera_look_at({0, 0, 0}, {3, 0, 4}, {0, 1, 0}, 40.0f);
    CHECK(glm::length(d.direction) == Approx(1.0f));
    CHECK(d.direction.x == Approx(0.6f));
    CHECK(d.plane_distance == Approx(1.0f / std::tan(glm::radians(20.0f))));
}

TEST_CASE("camera: vertical field of view from the plane distance", "[camera]") {
    Camera c;
    c.plane_distance = 2.8f;
    CHECK(camera_vfov_degrees(c) == Approx(39.3077).epsilon(1e-5));
    c.plane_distance = 1.0f;
    CHECK(camera_vfov_degrees(c) == Approx(90.0f));
    for (float fov : {1.0f, 40.0f, 120.0f, 179.0f}) {
        Camera r = camera_look_at({0, 0, 0}, {0, 0, 1}, {0, 1, 0}, fov);
        CHECK(camera_vfov_degrees(r) == Approx(fov).epsilon(1e-4));
    }
}

TEST_CASE("scene: triangle count and emitters", "[scene]") {
    Scene s;
    CHECK(s.triangle_count() == 0);
    CHECK_FALSE(s.has_emitters());

    Material grey;
    Material glow;
    glow.emission = glm::vec3(0.0f, 0.0f, 1.0f);
    s.materials = {grey, glow};
    TriangleMesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    mesh.indices = {0, 1, 2, 1, 3, 2};
    s.meshes.push_back(mesh);
    CHECK(s.triangle_count() == 2);
    CHECK_FALSE(s.has_emitters()); // an emissive material nobody uses lights nothing

    SECTION("used by a mesh") {
        s.meshes[0].material = 1;
        CHECK(s.has_emitters());
    }
    SECTION("used by one triangle of a mesh") {
        s.meshes[0].triangle_materials = {0, 1};
        CHECK(s.has_emitters());
        s.meshes[0].material = 1; // ignored when per-triangle materials are given
        s.meshes[0].triangle_materials = {0, 0};
        CHECK_FALSE(s.has_emitters());
    }
    SECTION("used by a sphere") {
        s.spheres.push_back(Sphere{{0, 0, 0}, 1.0f, 1});
        CHECK(s.has_emitters());
    }
    SECTION("a point light") {
        s.point_lights.push_back(PointLight{});
        CHECK(s.has_emitters());
    }
    SECTION("a bright background") {
        s.background = glm::vec3(0.0f, 0.1f, 0.0f);
        CHECK(s.has_emitters());
    }
}
