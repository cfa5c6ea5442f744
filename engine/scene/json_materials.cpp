#include "scene/json_scene.h"

namespace lantern::scene_json {

namespace {

constexpr const char* material_types = "diffuse, phong, metal_rough, mirror, glass, gooch";

// The index of the texture a material key names; the error lists the defined ones.
uint32_t texture_index(const JsonField& field, const Scene& scene) {
    const std::string& name = field.as_string();
    for (size_t i = 0; i < scene.textures.size(); ++i) {
        if (scene.textures[i].name == name) return uint32_t(i);
    }
    std::string defined;
    const size_t shown = 12;
    for (size_t i = 0; i < scene.textures.size() && i < shown; ++i)
        defined += (i ? ", " : "") + scene.textures[i].name;
    if (scene.textures.size() > shown) defined += ", ...";
    field.fail("unknown texture '" + name + "' (" +
               (defined.empty() ? std::string("no textures are defined") : "defined: " + defined) +
               ")");
}

// Keys every type accepts.
void read_common(const JsonField& m, const Scene& scene, Material& material) {
    if (auto f = m.find("albedo")) material.albedo = f->as_vec3_range(0.0f, 1.0f);
    if (auto f = m.find("emission")) material.emission = f->as_color();
    if (auto f = m.find("two_sided")) material.two_sided = f->as_bool();
    if (auto f = m.find("base_color_texture"))
        material.base_color_texture = texture_index(*f, scene);
    if (auto f = m.find("emission_texture")) material.emission_texture = texture_index(*f, scene);
    if (auto f = m.find("normal_texture")) material.normal_texture = texture_index(*f, scene);
    if (auto f = m.find("normal_scale")) material.normal_scale = f->as_float_range(0.0f, 10.0f);
    // glTF's alphaMode, alphaCutoff and baseColorFactor's alpha.
    if (auto f = m.find("alpha_mode")) {
        const std::string& mode = f->as_string();
        if (mode == "opaque")
            material.alpha_mode = AlphaMode::opaque;
        else if (mode == "mask")
            material.alpha_mode = AlphaMode::mask;
        else if (mode == "blend")
            material.alpha_mode = AlphaMode::blend;
        else
            f->fail("unknown alpha_mode '" + mode + "' (expected one of: opaque, mask, blend)");
    }
    if (auto f = m.find("opacity")) material.alpha = f->as_float_range(0.0f, 1.0f);
    if (auto f = m.find("alpha_cutoff")) material.alpha_cutoff = f->as_float_range(0.0f, 1.0f);
}

void read_roughness_and_ior(const JsonField& m, Material& material) {
    if (auto f = m.find("roughness")) material.roughness = f->as_float_range(0.0f, 1.0f);
    if (auto f = m.find("ior")) material.ior = f->as_float_range(1.0f, 4.0f);
}

} // namespace

void read_materials(const JsonField& field, Scene& scene) {
    field.require_object();
    for (const JsonMember& member : field.value().members) {
        if (member.key.empty()) field.fail_at_key("", "material names must not be empty");
        JsonField m = *field.find(member.key);
        m.require_object();
        // The type decides which keys are valid, so it is checked first.
        JsonField type = m.get("type");
        const std::string& t = type.as_string();
        Material material;
        material.name = member.key;
        if (t == "diffuse") {
            m.expect_keys({"type", "albedo", "emission", "two_sided", "base_color_texture",
                           "emission_texture", "normal_texture", "normal_scale",
                           "alpha_mode", "opacity", "alpha_cutoff"});
            material.type = MaterialType::diffuse;
        } else if (t == "phong") {
            m.expect_keys({"type", "albedo", "emission", "two_sided", "base_color_texture",
                           "emission_texture", "normal_texture", "normal_scale",
                           "alpha_mode", "opacity", "alpha_cutoff", "exponent", "ks",
                           "specular_color"});
            material.type = MaterialType::phong;
            if (auto f = m.find("exponent"))
                material.phong_exponent = f->as_float_range(0.0f, 1e5f);
            if (auto f = m.find("ks")) material.phong_ks = f->as_float_range(0.0f, 1.0f);
            if (auto f = m.find("specular_color"))
                material.specular_color = f->as_vec3_range(0.0f, 1.0f);
        } else if (t == "metal_rough") {
            m.expect_keys({"type", "albedo", "emission", "two_sided", "base_color_texture",
                           "emission_texture", "normal_texture", "normal_scale",
                           "alpha_mode", "opacity", "alpha_cutoff", "roughness",
                           "metallic", "ior", "transmission", "anisotropy", "metal_rough_texture",
                           "specular", "specular_color", "clearcoat", "clearcoat_roughness",
                           "sheen_color", "sheen_roughness"});
            material.type = MaterialType::metal_rough;
            read_roughness_and_ior(m, material);
            // glTF's KHR_materials_specular, _clearcoat and _sheen (shared/math/bsdf.h).
            if (auto f = m.find("specular")) material.specular = f->as_float_range(0.0f, 1.0f);
            if (auto f = m.find("specular_color"))
                material.specular_color = f->as_vec3_range(0.0f, 1e30f);
            if (auto f = m.find("clearcoat")) material.clearcoat = f->as_float_range(0.0f, 1.0f);
            if (auto f = m.find("clearcoat_roughness"))
                material.clearcoat_roughness = f->as_float_range(0.0f, 1.0f);
            if (auto f = m.find("sheen_color"))
                material.sheen_color = f->as_vec3_range(0.0f, 1.0f);
            if (auto f = m.find("sheen_roughness"))
                material.sheen_roughness = f->as_float_range(0.0f, 1.0f);
            if (auto f = m.find("metallic")) material.metallic = f->as_float_range(0.0f, 1.0f);
            if (auto f = m.find("transmission"))
                material.transmission = f->as_float_range(0.0f, 1.0f);
            if (auto f = m.find("anisotropy")) material.anisotropy = f->as_float_range(-1.0f, 1.0f);
            if (auto f = m.find("metal_rough_texture"))
                material.metal_rough_texture = texture_index(*f, scene);
        } else if (t == "mirror") {
            m.expect_keys({"type", "albedo", "emission", "two_sided", "base_color_texture",
                           "emission_texture", "normal_texture", "normal_scale",
                           "alpha_mode", "opacity", "alpha_cutoff"});
            material.type = MaterialType::mirror;
            material.albedo = glm::vec3(1.0f); // a perfect mirror unless tinted
        } else if (t == "glass") {
            m.expect_keys({"type", "albedo", "emission", "two_sided", "base_color_texture",
                           "emission_texture", "normal_texture", "normal_scale",
                           "alpha_mode", "opacity", "alpha_cutoff", "roughness",
                           "ior", "attenuation_color", "attenuation_distance"});
            material.type = MaterialType::glass;
            material.albedo = glm::vec3(1.0f); // clear unless tinted
            material.roughness = 0.0f;         // smooth unless given
            material.transmission = 1.0f;
            if (auto f = m.find("attenuation_color"))
                material.attenuation_color = f->as_vec3_range(0.0f, 1.0f);
            if (auto f = m.find("attenuation_distance"))
                material.attenuation_distance = f->as_float_min(0.0f, false);
            read_roughness_and_ior(m, material);
        } else if (t == "gooch") {
            m.expect_keys({"type", "albedo", "emission", "two_sided", "base_color_texture",
                           "emission_texture", "normal_texture", "normal_scale",
                           "alpha_mode", "opacity", "alpha_cutoff", "cool", "warm",
                           "alpha", "beta"});
            material.type = MaterialType::gooch;
            if (auto f = m.find("cool")) material.gooch_cool = f->as_vec3_range(0.0f, 1.0f);
            if (auto f = m.find("warm")) material.gooch_warm = f->as_vec3_range(0.0f, 1.0f);
            if (auto f = m.find("alpha")) material.gooch_alpha = f->as_float_range(0.0f, 1.0f);
            if (auto f = m.find("beta")) material.gooch_beta = f->as_float_range(0.0f, 1.0f);
        } else {
            type.fail("unknown material type '" + t + "' (expected one of: " + material_types +
                      ")");
        }
        read_common(m, scene, material);
        scene.materials.push_back(material);
    }
}

} // namespace lantern::scene_json
