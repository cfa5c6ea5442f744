// Camera animation (scene/camera_animation.h): the glTF samplers' interpolants and the
// notes' Overhauser cubics against closed forms, a JSON camera_path and its errors, and a
// glTF model written here whose camera and its parent are animated.
#include "image_fixtures.h"
#include "scene/camera_animation.h"
#include "scene/loader.h"
#include "scene_test_util.h"

#include <cmath>

using namespace lantern;
using lantern::test::check_near;
using lantern::test::base64;
using lantern::test::check_scene_error_at;
using lantern::test::expect_input_error;
using lantern::test::put;
using lantern::test::temp_dir;
using lantern::test::write_file;

namespace {

KeyTrack track(KeyInterpolation interpolation, std::vector<float> times,
               std::vector<glm::vec4> values, bool rotation = false) {
    KeyTrack t;
    t.interpolation = interpolation;
    t.times = std::move(times);
    t.values = std::move(values);
    t.rotation = rotation;
    return t;
}

glm::vec4 y_rotation(float degrees) { // a quaternion, x y z w
    const float h = glm::radians(degrees) * 0.5f;
    return {0.0f, std::sin(h), 0.0f, std::cos(h)};
}

} // namespace

TEST_CASE("camera animation: glTF's step, linear and cubic-spline samplers", "[animation]") {
    const KeyTrack step = track(KeyInterpolation::step, {1, 3}, {{1, 2, 3, 0}, {5, 6, 7, 0}});
    CHECK(sample_track(step, 0.0f) == glm::vec4(1, 2, 3, 0)); // before the first key: held
    CHECK(sample_track(step, 2.9f) == glm::vec4(1, 2, 3, 0));
    CHECK(sample_track(step, 3.0f) == glm::vec4(5, 6, 7, 0));
    CHECK(sample_track(step, 9.0f) == glm::vec4(5, 6, 7, 0)); // after the last: held

    const KeyTrack linear = track(KeyInterpolation::linear, {1, 3}, {{1, 2, 3, 0}, {5, 6, 7, 0}});
    CHECK(sample_track(linear, 1.5f) == glm::vec4(2, 3, 4, 0));

    // Cubic Hermite over [0, 2]: p(u) = h00 p0 + h10 dt b0 + h01 p1 + h11 dt a1, with the
    // tangents per second scaled by the 2 s interval. At u = 1/4: h00 = 27/32, h10 = 9/64,
    // h01 = 5/32, h11 = -3/64.
    const KeyTrack cubic = track(KeyInterpolation::cubic_spline, {0, 2},
                                 {{0, 0, 0, 0}, {1, 0, 0, 0}, {3, 0, 0, 0},  // a0, p0, b0
                                  {5, 0, 0, 0}, {4, 0, 0, 0}, {0, 0, 0, 0}}); // a1, p1, b1
    const float expected = 27.0f / 32 * 1 + 9.0f / 64 * 2 * 3 + 5.0f / 32 * 4 - 3.0f / 64 * 2 * 5;
    CHECK(sample_track(cubic, 0.5f).x == Approx(expected).epsilon(1e-6));
    CHECK(sample_track(cubic, 2.0f).x == 4.0f);

    // Rotations: slerp halfway from 0 to 90 degrees about y is 45 degrees, the short way
    // round even when the second key is the same rotation negated.
    const KeyTrack turn = track(KeyInterpolation::linear, {0, 1}, {y_rotation(0), -y_rotation(90)},
                                true);
    const glm::vec4 half = sample_track(turn, 0.5f);
    const glm::vec4 want = y_rotation(45);
    CHECK(std::abs(glm::dot(half, want)) == Approx(1.0f).epsilon(1e-6));
    CHECK(glm::length(sample_track(track(KeyInterpolation::cubic_spline, {0, 1},
                                         {{0, 0, 0, 0}, y_rotation(0), {0, 0, 0, 0},
                                          {0, 0, 0, 0}, y_rotation(90), {0, 0, 0, 0}},
                                         true),
                                   0.3f)) == Approx(1.0f).epsilon(1e-6));
}

TEST_CASE("camera animation: the notes' Overhauser cubic through the keys", "[animation]") {
    auto key = [](uint32_t frame, glm::vec3 p) {
        CameraKey k;
        k.frame = frame;
        k.camera.position = p;
        k.camera.direction = {0, 0, 1};
        return k;
    };
    const glm::vec3 a{0, 0, 0}, b{10, 4, 0}, c{20, 0, 6}, d{24, 8, 2};
    const CameraAnimation anim =
        sample_camera_path({key(0, a), key(10, b), key(20, c), key(30, d)},
                           PathInterpolation::overhauser);
    REQUIRE(anim.cameras.size() == 31);
    CHECK(anim.first_frame == 0);
    // It interpolates its keys ...
    CHECK(anim.at(10).position == b);
    CHECK(anim.at(20).position == c);
    // ... and between B and C it is the Bezier cubic on B, B + (C - A)/6, C - (D - B)/6, C
    // (the notes), here at t = 1/2: (P0 + 3 P1 + 3 P2 + P3) / 8.
    const glm::vec3 p1 = b + (c - a) / 6.0f, p2 = c - (d - b) / 6.0f;
    check_near(anim.at(15).position, (b + 3.0f * p1 + 3.0f * p2 + c) / 8.0f, 1e-4f);
    // Evenly spaced keys on a line give motion at constant speed (the end keys doubled).
    const CameraAnimation line = sample_camera_path(
        {key(0, {0, 0, 0}), key(4, {4, 0, 0}), key(8, {8, 0, 0})}, PathInterpolation::overhauser);
    for (uint32_t f = 0; f <= 8; ++f) check_near(line.at(f).position, {float(f), 0, 0}, 1e-5f);
    // Straight lines when asked.
    const CameraAnimation lin =
        sample_camera_path({key(0, a), key(10, b), key(20, c)}, PathInterpolation::linear);
    check_near(lin.at(15).position, (b + c) * 0.5f);
}

TEST_CASE("camera animation: a JSON camera_path, and what it refuses", "[animation][errors]") {
    const std::string text = R"({"camera_path": {"keys": [
        {"frame": 2, "position": [0, 0, -5], "look_at": [0, 0, 0], "fov": 40},
        {"frame": 6, "position": [4, 0, -5], "look_at": [0, 1, 0], "fov": 60}]}})";
    const Scene s = load_scene_json(text, "path.json", "");
    const CameraAnimation& anim = s.camera_animation;
    REQUIRE(anim.cameras.size() == 5);
    CHECK(anim.first_frame == 2);
    CHECK(anim.last_frame() == 6);
    CHECK(anim.has_frame(4));
    CHECK_FALSE(anim.has_frame(1));
    // The still camera is the first key's; keys with look_at follow their targets.
    check_near(s.camera.position, {0, 0, -5});
    check_near(anim.at(6).direction, glm::normalize(glm::vec3(-4, 1, 5)));
    CHECK(camera_vfov_degrees(anim.at(6)) == Approx(60.0f));
    Scene framed = s;
    select_frame(framed, 6);
    CHECK(framed.camera.position == anim.at(6).position);
    CHECK_THROWS_AS(select_frame(framed, 7), InputError);

    check_scene_error_at(R"({"camera_path": {"keys": [{"frame": 3}, {"frame": 3}]}})",
                         "camera_path.keys[1].frame", "3}]",
                         "must come after the previous key's frame 3");
    check_scene_error_at(R"({"camera": {}, "camera_path": {"keys": [{"frame": 0}]}})",
                         "camera_path",
                         "\"camera_path\"", "'camera_path' cannot be combined with 'camera'");
    check_scene_error_at(R"({"camera_path": {"interpolation": "spline", "keys": [{"frame": 0}]}})",
                         "camera_path.interpolation", "\"spline\"", "unknown interpolation");
    check_scene_error_at(R"({"camera_path": {"keys": []}})", "camera_path.keys", "[]",
                         "at least one key");
    check_scene_error_at(R"({"camera_path": {"keys": [{"frame": 0, "fov": 0}]}})",
                         "camera_path.keys[0].fov", "0}", "field of view");
    check_scene_error_at(R"({"camera_path": {"keys": [{"frame": 0}, {"frame": 200000}]}})",
                         "camera_path.keys[1].frame", "200000", "");
    // Keys whose directions cancel halfway leave the path without a viewing direction.
    check_scene_error_at(R"({"camera_path": {"interpolation": "linear", "keys": [
        {"frame": 0, "direction": [0, 0, 1]}, {"frame": 2, "direction": [0, 0, -1]}]}})",
                         "camera_path.keys", "[\n", "at frame 1");
}

namespace {

// A quad (node 0) seen by a camera (node 2) on a rig (node 1). Animation 0 turns the rig
// about y from 0 to 90 degrees over 1 s (LINEAR), and slides the camera from (0, 0, 5) to
// (4, 0, 5) over 2 s (CUBICSPLINE, with tangents of 2 units a second: a straight line at
// constant speed). `slide_times` replaces the slide's key times.
std::string animated_model(std::pair<float, float> slide_times = {0.0f, 2.0f}) {
    std::string b;
    for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 1.f, 1.f, 0.f, 0.f, 1.f, 0.f}) put(b, v); // 0
    for (uint16_t i : {0, 1, 2, 0, 2, 3}) put(b, i);                                     // 48
    for (float v : {0.f, 1.f}) put(b, v);                                                // 60
    for (glm::vec4 q : {y_rotation(0), y_rotation(90)})                                  // 68
        for (int c = 0; c < 4; ++c) put(b, q[c]);
    put(b, slide_times.first);                                                           // 100
    put(b, slide_times.second);
    for (glm::vec3 v : {glm::vec3(2, 0, 0), glm::vec3(0, 0, 5), glm::vec3(2, 0, 0),      // 108
                        glm::vec3(2, 0, 0), glm::vec3(4, 0, 5), glm::vec3(2, 0, 0)})
        for (int c = 0; c < 3; ++c) put(b, v[c]);
    REQUIRE(b.size() == 180);
    const float lo = std::min(slide_times.first, slide_times.second);
    const float hi = std::max(slide_times.first, slide_times.second);
    return R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0, 1]}],
  "nodes": [{"mesh": 0}, {"name": "rig", "children": [2]},
            {"name": "eye", "camera": 0, "translation": [0, 0, 5]}],
  "cameras": [{"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1}}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "animations": [{"samplers": [{"input": 2, "output": 3, "interpolation": "LINEAR"},
                               {"input": 4, "output": 5, "interpolation": "CUBICSPLINE"}],
                  "channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}},
                               {"sampler": 1, "target": {"node": 2, "path": "translation"}}]}],
  "buffers": [{"byteLength": 180, "uri": "data:application/octet-stream;base64,)" +
           base64(b) + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48, "target": 34962},
                  {"buffer": 0, "byteOffset": 48, "byteLength": 12, "target": 34963},
                  {"buffer": 0, "byteOffset": 60, "byteLength": 120}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
     "min": [0, 0, 0], "max": [1, 1, 0]},
    {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"},
    {"bufferView": 2, "byteOffset": 0, "componentType": 5126, "count": 2, "type": "SCALAR",
     "min": [0], "max": [1]},
    {"bufferView": 2, "byteOffset": 8, "componentType": 5126, "count": 2, "type": "VEC4"},
    {"bufferView": 2, "byteOffset": 40, "componentType": 5126, "count": 2, "type": "SCALAR",
     "min": [)" + std::to_string(lo) + R"(], "max": [)" + std::to_string(hi) + R"(]},
    {"bufferView": 2, "byteOffset": 48, "componentType": 5126, "count": 6, "type": "VEC3"}
  ]
})";
}

} // namespace

TEST_CASE("camera animation: a glTF camera on an animated rig, frame by frame", "[animation][gltf]") {
    const std::string dir = temp_dir("gltf-anim");
    const std::string path = dir + "/animated.gltf";
    write_file(path, animated_model());
    const Scene s = load_scene_file(path);
    const CameraAnimation& anim = s.camera_animation;
    // 2 s at 24 fps: frames 0 to 48.
    REQUIRE(anim.cameras.size() == 49);
    CHECK(anim.first_frame == 0);
    // The still camera is the file's rest pose.
    check_near(s.camera.position, {0, 0, 5});
    check_near(anim.at(0).position, {0, 0, 5});
    check_near(anim.at(0).direction, {0, 0, -1});
    // Frame 12, t = 0.5 s: the rig has turned 45 degrees, the camera slid to (1, 0, 5).
    const float h = std::sqrt(0.5f);
    check_near(anim.at(12).position, {6 * h, 0, 4 * h});
    check_near(anim.at(12).direction, {-h, 0, -h});
    check_near(anim.at(12).up, {0, 1, 0});
    // Frame 6, t = 0.25 s: the cubic's tangents keep the slide at 2 units a second.
    const float q = std::cos(glm::radians(22.5f)), r = std::sin(glm::radians(22.5f));
    check_near(anim.at(6).position, {0.5f * q + 5 * r, 0, -0.5f * r + 5 * q});
    // Frame 48, t = 2 s: turned 90 degrees (held since 1 s), slid to (4, 0, 5).
    check_near(anim.at(48).position, {5, 0, -4});
    check_near(anim.at(48).direction, {-1, 0, 0});
    CHECK(camera_vfov_degrees(anim.at(48)) == Approx(glm::degrees(0.7f)));

    write_file(path, animated_model({2.0f, 0.0f}));
    const InputError e = expect_input_error([&] { load_scene_file(path); });
    CHECK(e.json_path == "animations[0].samplers[1].input");
    CHECK_THAT(e.what_is_wrong, Catch::Contains("is not after the one before"));
}
