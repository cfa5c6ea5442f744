#include "scene/json_scene.h"

namespace lantern::scene_json {

void read_materials(const JsonField& field, Scene& scene) {
    field.require_object();
    for (const JsonMember& member : field.value().members) {
        if (member.key.empty()) field.fail_at_key("", "material names must not be empty");
        JsonField m = *field.find(member.key);
        m.require_object();
        // The type decides which keys are valid, so it is checked first.
        JsonField type = m.get("type");
        if (type.as_string() != "diffuse")
            type.fail("unknown material type '" + type.as_string() +
                      "' (expected one of: diffuse)");
        m.expect_keys({"type", "albedo", "emission", "two_sided"});

        Material material;
        material.name = member.key;
        material.type = MaterialType::diffuse;
        if (auto f = m.find("albedo")) material.albedo = f->as_vec3_range(0.0f, 1.0f);
        if (auto f = m.find("emission")) material.emission = f->as_color();
        if (auto f = m.find("two_sided")) material.two_sided = f->as_bool();
        scene.materials.push_back(material);
    }
}

} // namespace lantern::scene_json
