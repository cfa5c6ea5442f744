#include "render/flat_scene.h"
#include "shared/math/camera.h"

#include <catch2/catch.hpp>

using namespace lantern;

namespace {

shader::FrameParams frame_for(const Camera& c, uint32_t w, uint32_t h) {
    Scene s;
    s.camera = c;
    s.film.width = w;
    s.film.height = h;
    return make_frame_params(s, FlatScene{});
}

} // namespace

TEST_CASE("the centre ray looks along the camera direction") {
    Camera c;
    c.position = glm::vec3(1, 2, 3);
    c.direction = glm::vec3(0, 0, 1);
    auto f = frame_for(c, 64, 64);
    glm::vec3 o, d;
    shader::camera_ray(f, glm::vec2(32, 32), glm::vec2(0.5f), o, d);
    CHECK(o.x == 1.0f);
    CHECK(d.z == Approx(1.0f));
    CHECK(d.x == Approx(0.0f).margin(1e-6));
}

TEST_CASE("the notes' camera: plane distance gives the vertical field of view") {
    Camera c; // plane distance 2 → half-angle atan(1/2)
    c.plane_distance = 2.8f;
    auto f = frame_for(c, 100, 50);
    glm::vec3 o, top, right;
    shader::camera_ray(f, glm::vec2(50, 0), glm::vec2(0.5f), o, top);
    CHECK(std::atan2(top.y, top.z) == Approx(std::atan(1.0 / 2.8)));
    // x is scaled by the aspect ratio: the right edge is at x = 2 on the plane
    shader::camera_ray(f, glm::vec2(100, 25), glm::vec2(0.5f), o, right);
    CHECK(right.x / right.z == Approx(-2.0 / 2.8)); // side = cross(dir, up) = -x
}

TEST_CASE("a thin lens keeps the focal plane sharp") {
    Camera c;
    c.aperture_radius = 0.5f;
    c.focus_distance = 10.0f;
    auto f = frame_for(c, 32, 32);
    glm::vec3 o1, d1, o2, d2;
    shader::camera_ray(f, glm::vec2(7.3f, 20.1f), glm::vec2(0.1f, 0.9f), o1, d1);
    shader::camera_ray(f, glm::vec2(7.3f, 20.1f), glm::vec2(0.8f, 0.3f), o2, d2);
    CHECK(o1 != o2);
    glm::vec3 p1 = o1 + d1 * ((10.0f - o1.z) / d1.z);
    glm::vec3 p2 = o2 + d2 * ((10.0f - o2.z) / d2.z);
    CHECK(glm::length(p1 - p2) == Approx(0.0f).margin(1e-4));
}
