#include "scene/json_scene.h"

#include <cmath>
#include <cstdio>

namespace lantern::scene_json {

namespace {

constexpr const char* light_types = "point, spot, directional";

// A single number is a white light, the common case.
glm::vec3 read_power(const JsonField& f) {
    return f.value().is_number() ? glm::vec3(f.as_float_min(0.0f, true)) : f.as_color();
}

glm::vec3 read_direction(const JsonField& f) {
    glm::vec3 d = f.as_vec3();
    float length = glm::length(d);
    if (!(length > 0.0f) || !std::isfinite(length)) f.fail("expected a nonzero direction");
    return d / length;
}

} // namespace

void read_lights(const JsonField& field, Scene& scene) {
    for (size_t i = 0; i < field.size(); ++i) {
        JsonField l = field.at(i);
        l.require_object();
        JsonField type = l.get("type");
        const std::string& t = type.as_string();
        PointLight light;
        if (t == "point") {
            l.expect_keys({"type", "position", "intensity"});
            light.type = LightType::point;
            light.position = l.get("position").as_vec3();
            if (auto f = l.find("intensity")) light.intensity = read_power(*f);
        } else if (t == "spot") {
            l.expect_keys({"type", "position", "direction", "intensity", "exponent", "cone_angle"});
            light.type = LightType::spot;
            light.position = l.get("position").as_vec3();
            light.direction = read_direction(l.get("direction"));
            if (auto f = l.find("intensity")) light.intensity = read_power(*f);
            if (auto f = l.find("exponent")) light.spot_exponent = f->as_float_range(0.0f, 1e4f);
            if (auto f = l.find("cone_angle")) {
                float degrees = f->as_float_min(0.0f, false);
                if (degrees > 180.0f) {
                    char found[32];
                    std::snprintf(found, sizeof found, "%g", double(degrees));
                    f->fail(std::string("expected a half-angle in (0, 180] degrees but found ") +
                            found);
                }
                light.cone_cos = std::cos(glm::radians(degrees));
            }
        } else if (t == "directional") {
            l.expect_keys({"type", "direction", "irradiance", "intensity"});
            if (l.has("irradiance") && l.has("intensity"))
                l.fail_at_key("intensity",
                              "'intensity' cannot be combined with 'irradiance' (give one)");
            light.type = LightType::directional;
            light.direction = read_direction(l.get("direction"));
            if (auto f = l.find("irradiance")) light.intensity = read_power(*f);
            if (auto f = l.find("intensity")) light.intensity = read_power(*f);
        } else {
            type.fail("unsupported light type '" + t + "' (expected one of: " + light_types +
                      "; area lights are shapes with an emissive material)");
        }
        scene.point_lights.push_back(light);
    }
}

} // namespace lantern::scene_json
