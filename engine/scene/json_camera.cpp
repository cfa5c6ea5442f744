#include "scene/json_scene.h"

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

} // namespace lantern::scene_json
