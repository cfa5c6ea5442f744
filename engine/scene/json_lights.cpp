#include "scene/json_scene.h"

namespace lantern::scene_json {

void read_lights(const JsonField& field, Scene& scene) {
    for (size_t i = 0; i < field.size(); ++i) {
        JsonField l = field.at(i);
        l.require_object();
        JsonField type = l.get("type");
        if (type.as_string() != "point")
            type.fail("unsupported light type '" + type.as_string() +
                      "' (expected one of: point; area lights are shapes with an emissive "
                      "material)");
        l.expect_keys({"type", "position", "intensity"});
        PointLight light;
        light.position = l.get("position").as_vec3();
        if (auto f = l.find("intensity")) {
            // A single number is a white light, the common case.
            light.intensity =
                f->value().is_number() ? glm::vec3(f->as_float_min(0.0f, true)) : f->as_color();
        }
        scene.point_lights.push_back(light);
    }
}

} // namespace lantern::scene_json
