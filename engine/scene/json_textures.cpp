// The "textures" section, the image of "environment", and decoding the image files once
// the materials have said what each image is for.
#include "scene/json_scene.h"
#include "shared/math/voronoi.h"

#include "core/error.h"
#include "scene/image_texture.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace lantern::scene_json {

namespace {

constexpr const char* texture_types = "image, brick, checker, perlin, wood, voronoi";

// Checks that an image file exists and is of a type we read; decoding waits for
// load_images.
PendingImage read_image_file(const JsonField& file, const std::string& base_dir, uint32_t texture) {
    const std::string& name = file.as_string();
    if (name.empty()) file.fail("expected a file name but found an empty string");
    if (!is_image_file_name(name))
        file.fail("expected a .png, .jpg, .jpeg or .exr file but found '" + name + "'");
    fs::path resolved = fs::path(name).is_absolute() ? fs::path(name) : fs::path(base_dir) / name;
    std::string resolved_str = resolved.lexically_normal().string();
    std::error_code ec;
    if (!fs::is_regular_file(resolved, ec))
        file.fail("image file '" + name + "' not found (looked for " + resolved_str + ")");
    return PendingImage{texture, file, resolved_str, std::nullopt};
}

void read_pattern_colors(const JsonField& t, Texture& texture) {
    // Patterns multiply albedos, so their colours are reflectances too.
    if (auto f = t.find("color_a")) texture.color_a = f->as_vec3_range(0.0f, 1.0f);
    if (auto f = t.find("color_b")) texture.color_b = f->as_vec3_range(0.0f, 1.0f);
    if (auto f = t.find("scale")) texture.scale = f->as_float_min(0.0f, false);
}

TextureWrap parse_wrap(const JsonField& f) {
    const std::string& name = f.as_string();
    if (name == "repeat") return TextureWrap::repeat;
    if (name == "clamp") return TextureWrap::clamp;
    if (name == "mirror") return TextureWrap::mirror;
    f.fail("unknown wrap mode '" + name + "' (expected one of: repeat, clamp, mirror)");
}

glm::vec2 as_vec2(const JsonField& f) {
    f.require_array();
    if (f.size() != 2) f.fail("expected an array of 2 numbers");
    return glm::vec2(f.at(0).as_float(), f.at(1).as_float());
}

// An image's sampler: "wrap" (one mode, or [u mode, v mode]), "filter", "mipmaps" and "uv_transform"
// ({offset, rotation in degrees, scale}: uv' = T(offset) R(rotation) S(scale) uv, the order
// and sense of glTF's KHR_texture_transform).
void read_sampler(const JsonField& t, Texture& texture) {
    if (auto f = t.find("wrap")) {
        if (f->value().is_array()) {
            if (f->size() != 2) f->fail("expected a wrap mode or an array of 2 (u, v)");
            texture.wrap_u = parse_wrap(f->at(0));
            texture.wrap_v = parse_wrap(f->at(1));
        } else {
            texture.wrap_u = texture.wrap_v = parse_wrap(*f);
        }
    }
    if (auto f = t.find("filter")) {
        const std::string& name = f->as_string();
        if (name != "linear" && name != "nearest")
            f->fail("unknown filter '" + name + "' (expected linear or nearest)");
        texture.nearest = name == "nearest";
    }
    if (auto f = t.find("mipmaps")) texture.mipmaps = f->as_bool();
    if (auto f = t.find("uv_transform")) {
        f->expect_keys({"offset", "rotation", "scale"});
        glm::vec2 offset(0.0f), scale(1.0f);
        float rotation = 0.0f;
        if (auto o = f->find("offset")) offset = as_vec2(*o);
        if (auto r = f->find("rotation")) rotation = glm::radians(r->as_float());
        if (auto sc = f->find("scale")) {
            scale = sc->value().is_array() ? as_vec2(*sc) : glm::vec2(sc->as_float());
            if (scale.x == 0.0f || scale.y == 0.0f) sc->fail("expected a nonzero scale");
        }
        uv_transform_from_trs(offset, rotation, scale, texture);
    }
}

enum class Use { none, color, data, both };

Use combine(Use a, Use b) {
    if (a == Use::none) return b;
    if (b == Use::none || a == b) return a;
    return Use::both;
}

// How the materials use a texture: as a colour (sRGB-encoded when stored in 8 bits) or as
// data (normals, roughness and metalness), which is stored linearly.
Use texture_use(const Scene& scene, uint32_t texture) {
    Use use = Use::none;
    for (const Material& m : scene.materials) {
        if (m.base_color_texture == texture || m.emission_texture == texture)
            use = combine(use, Use::color);
        if (m.normal_texture == texture || m.metal_rough_texture == texture)
            use = combine(use, Use::data);
    }
    return use;
}

} // namespace

std::vector<PendingImage> read_textures(const JsonField& field, const std::string& base_dir,
                                        Scene& scene) {
    field.require_object();
    std::vector<PendingImage> images;
    for (const JsonMember& member : field.value().members) {
        if (member.key.empty()) field.fail_at_key("", "texture names must not be empty");
        JsonField t = *field.find(member.key);
        t.require_object();
        JsonField type = t.get("type");
        const std::string& kind = type.as_string();
        Texture texture;
        texture.name = member.key;
        uint32_t index = uint32_t(scene.textures.size());
        if (kind == "image") {
            t.expect_keys({"type", "file", "srgb", "wrap", "filter", "uv_transform", "mipmaps"});
            texture.kind = TextureKind::image;
            read_sampler(t, texture);
            PendingImage image = read_image_file(t.get("file"), base_dir, index);
            if (auto f = t.find("srgb")) {
                image.srgb = f->as_bool();
                if (*image.srgb && is_linear_image_file_name(image.path))
                    f->fail("OpenEXR images are linear: \"srgb\" must be false");
            }
            images.push_back(image);
        } else if (kind == "brick") {
            t.expect_keys({"type", "color_a", "color_b", "scale", "mortar"});
            texture.kind = TextureKind::brick;
            // The notes' bricks: red with white mortar, ten courses per unit of v.
            texture.color_a = glm::vec3(0.56f, 0.12f, 0.08f);
            texture.color_b = glm::vec3(0.8f);
            texture.scale = 10.0f;
            texture.param = 0.1f;
            read_pattern_colors(t, texture);
            if (auto f = t.find("mortar")) {
                texture.param = f->as_float_range(0.0f, 1.0f);
                if (texture.param >= 1.0f)
                    f->fail("expected a mortar width below 1 (a whole brick of mortar)");
            }
        } else if (kind == "checker") {
            t.expect_keys({"type", "color_a", "color_b", "scale"});
            texture.kind = TextureKind::checker;
            texture.color_a = glm::vec3(0.8f);
            texture.color_b = glm::vec3(0.2f);
            texture.scale = 10.0f;
            read_pattern_colors(t, texture);
        } else if (kind == "perlin" || kind == "wood") {
            t.expect_keys({"type", "color_a", "color_b", "scale", "octaves"});
            bool wood = kind == "wood";
            texture.kind = wood ? TextureKind::wood : TextureKind::perlin;
            // Early wood is dark, late wood light (the notes' growth rings).
            texture.color_a = wood ? glm::vec3(0.35f, 0.18f, 0.07f) : glm::vec3(0.0f);
            texture.color_b = wood ? glm::vec3(0.72f, 0.5f, 0.28f) : glm::vec3(1.0f);
            texture.scale = 1.0f;
            texture.param = wood ? 1.0f : 4.0f;
            read_pattern_colors(t, texture);
            if (auto f = t.find("octaves")) texture.param = float(f->as_integer(1, 8));
        } else if (kind == "voronoi") {
            t.expect_keys({"type", "color_a", "color_b", "scale", "pattern"});
            texture.kind = TextureKind::voronoi;
            texture.color_a = glm::vec3(0.05f);
            texture.color_b = glm::vec3(0.95f);
            texture.scale = 4.0f;
            texture.param = float(shader::VORONOI_F1);
            if (auto f = t.find("pattern")) {
                const std::string& pattern = f->as_string();
                if (pattern == "f1")
                    texture.param = float(shader::VORONOI_F1);
                else if (pattern == "borders")
                    texture.param = float(shader::VORONOI_BORDERS);
                else if (pattern == "cells")
                    texture.param = float(shader::VORONOI_CELLS);
                else
                    f->fail("unknown Voronoi pattern '" + pattern + "' (expected f1, borders or cells)");
            }
            read_pattern_colors(t, texture);
        } else {
            type.fail("unknown texture type '" + kind + "' (expected one of: " + texture_types +
                      ")");
        }
        scene.textures.push_back(texture);
    }
    return images;
}

void read_environment(const JsonField& field, const std::string& base_dir, Scene& scene,
                      std::vector<PendingImage>& images) {
    field.expect_keys({"file", "intensity"});
    uint32_t index = uint32_t(scene.textures.size());
    PendingImage image = read_image_file(field.get("file"), base_dir, index);
    // An environment is radiance: a PNG or JPEG holds it sRGB-encoded, an EXR linearly.
    image.srgb = !is_linear_image_file_name(image.path);
    images.push_back(image);
    Texture texture;
    texture.name = "environment";
    texture.kind = TextureKind::image;
    scene.textures.push_back(texture);
    scene.environment.texture = index;
    if (auto f = field.find("intensity")) scene.environment.intensity = f->as_float_min(0.0f, true);
}

void load_images(const std::vector<PendingImage>& images, Scene& scene) {
    for (const PendingImage& image : images) {
        bool srgb;
        if (image.srgb) {
            srgb = *image.srgb;
        } else if (is_linear_image_file_name(image.path)) {
            srgb = false;
        } else {
            Use use = texture_use(scene, image.texture);
            if (use == Use::both)
                image.file.fail("this image is used both as a colour (sRGB) and as data (a "
                                "normal or metallic-roughness map, linear); say which with "
                                "\"srgb\", or give each use its own texture");
            srgb = use != Use::data;
        }
        Texture& texture = scene.textures[image.texture];
        try {
            Texture decoded = load_image_texture(image.path, srgb);
            texture.width = decoded.width;
            texture.height = decoded.height;
            texture.texels = std::move(decoded.texels);
            texture.srgb_decoded = srgb;
        } catch (const InputError& e) {
            // Both places matter: where the scene names the file, and what is wrong in it.
            image.file.fail(std::string("cannot read image: ") + e.what());
        }
    }
}

} // namespace lantern::scene_json
