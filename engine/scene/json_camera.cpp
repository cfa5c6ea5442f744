#include "scene/json_scene.h"

#include "scene/camera_animation.h"

#include <cmath>

namespace lantern::scene_json {

namespace {

glm::vec3 read_nonzero_vec3(const JsonField& field) {
    glm::vec3 v = field.as_vec3();
    if (!(glm::length(v) > 0.0f)) field.fail("expected a nonzero vector");
    return v;
}

} // namespace

// Two spellings of the same camera: the notes' (direction + plane_distance) and the
// common look-at form (look_at + fov). Orientation and field of view are chosen
// independently, but each only once, so a file never says two different things.
Camera read_camera(const JsonField& field) {
    field.expect_keys({"position", "direction", "look_at", "up", "plane_distance", "fov",
                       "aperture_radius", "focus_distance"});
    return read_camera_fields(field);
}

Camera read_camera_fields(const JsonField& field) {
    if (field.has("direction") && field.has("look_at"))
        field.fail_at_key("look_at", "'look_at' cannot be combined with 'direction' (give one)");
    if (field.has("plane_distance") && field.has("fov"))
        field.fail_at_key("fov", "'fov' cannot be combined with 'plane_distance' (give one)");

    Camera camera;
    if (auto f = field.find("position")) camera.position = f->as_vec3();

    glm::vec3 direction = camera.direction;
    // The field whose value the orientation comes from, to blame when up is parallel to it.
    JsonField orientation = field;
    float default_focus = camera.focus_distance;
    if (auto f = field.find("direction")) {
        direction = read_nonzero_vec3(*f);
        orientation = *f;
    }
    if (auto f = field.find("look_at")) {
        direction = f->as_vec3() - camera.position;
        if (!(glm::length(direction) > 0.0f)) f->fail("look_at coincides with the position");
        default_focus = glm::length(direction);
        orientation = *f;
    }
    camera.direction = glm::normalize(direction);

    glm::vec3 up = camera.up;
    auto up_field = field.find("up");
    if (up_field) up = read_nonzero_vec3(*up_field);
    if (glm::length(glm::cross(camera.direction, glm::normalize(up))) < 1e-6f) {
        const JsonField& blame = up_field ? *up_field : orientation;
        blame.fail("up must not be parallel to the viewing direction");
    }
    camera.up = glm::normalize(up);

    if (auto f = field.find("plane_distance")) camera.plane_distance = f->as_float_min(0.0f, false);
    if (auto f = field.find("fov")) {
        float fov = f->as_float();
        if (!(fov > 0.0f && fov < 180.0f))
            f->fail("expected a vertical field of view in degrees in (0, 180) but found " +
                    std::to_string(fov));
        camera.plane_distance = 1.0f / std::tan(glm::radians(fov) * 0.5f);
    }

    if (auto f = field.find("aperture_radius"))
        camera.aperture_radius = f->as_float_min(0.0f, true);
    camera.focus_distance = default_focus;
    if (auto f = field.find("focus_distance")) camera.focus_distance = f->as_float_min(0.0f, false);
    return camera;
}

// "camera_path": {"interpolation": "overhauser" | "linear", "keys": [{"frame": N, <camera>},
// ...]}: frames strictly increasing, every frame between the first and the last key sampled
// (scene/camera_animation.h).
CameraAnimation read_camera_path(const JsonField& field) {
    field.expect_keys({"interpolation", "keys"});
    PathInterpolation interpolation = PathInterpolation::overhauser;
    if (auto f = field.find("interpolation")) {
        const std::string& name = f->as_string();
        if (name == "linear")
            interpolation = PathInterpolation::linear;
        else if (name != "overhauser")
            f->fail("unknown interpolation '" + name + "' (expected overhauser or linear)");
    }
    const JsonField list = field.get("keys");
    list.require_array();
    if (list.size() == 0) list.fail("expected at least one key");
    std::vector<CameraKey> keys;
    for (size_t i = 0; i < list.size(); ++i) {
        const JsonField key = list.at(i);
        key.expect_keys({"frame", "position", "direction", "look_at", "up", "plane_distance",
                         "fov", "aperture_radius", "focus_distance"});
        CameraKey k;
        const JsonField frame = key.get("frame");
        k.frame = uint32_t(frame.as_integer(0, kMaxAnimationFrames - 1));
        if (!keys.empty() && k.frame <= keys.back().frame)
            frame.fail("frame " + std::to_string(k.frame) +
                       " must come after the previous key's frame " +
                       std::to_string(keys.back().frame));
        if (!keys.empty() && k.frame - keys.front().frame >= kMaxAnimationFrames)
            frame.fail("the path would span more than " + std::to_string(kMaxAnimationFrames) +
                       " frames");
        k.camera = read_camera_fields(key);
        if (auto t = key.find("look_at")) k.target = t->as_vec3();
        keys.push_back(k);
    }
    CameraAnimation anim = sample_camera_path(keys, interpolation);
    for (size_t i = 0; i < anim.cameras.size(); ++i) {
        const Camera& c = anim.cameras[i];
        if (!(glm::length(c.direction) > 0.5f) ||
            glm::length(glm::cross(c.direction, c.up)) < 1e-6f)
            list.fail("at frame " + std::to_string(anim.first_frame + i) +
                      " the path's viewing direction vanishes or is parallel to up");
    }
    return anim;
}

} // namespace lantern::scene_json
