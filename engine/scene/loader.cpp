#include "scene/loader.h"

#include "core/error.h"
#include "scene/file.h"
#include "scene/json.h"
#include "scene/json_field.h"
#include "scene/json_scene.h"
#include "scene/mesh_file.h"

#include <filesystem>

namespace fs = std::filesystem;

namespace lantern {

// Generated at build time from scenes/cornell-box.json.
extern const char* const cornell_box_json;

Scene load_scene_file(const std::string& path) {
    std::string ext = lowercase_extension(path);
    if (is_model_file_name(path)) return load_model_scene(path);
    if (ext != ".json")
        throw InputError(path, "", 0, 0,
                         "unknown scene file type '" + ext + "' (expected .json, " +
                             model_file_types() + ")");
    std::string text = read_whole_file(path);
    return load_scene_json(text, path, fs::path(path).parent_path().string());
}

Scene load_scene_json(const std::string& text, const std::string& source,
                      const std::string& base_dir) {
    JsonValue document = parse_json(text, source);
    JsonField root = JsonField::root(document, source);
    root.expect_keys({"description", "camera", "camera_path", "film", "integrator", "background",
                      "environment", "textures", "materials", "shapes", "lights", "sdf"});
    if (root.has("background") && root.has("environment"))
        root.fail_at_key("environment",
                         "'environment' cannot be combined with 'background' (give one)");

    Scene scene;
    scene.source = source;
    if (auto f = root.find("description")) f->as_string();
    if (root.has("camera") && root.has("camera_path"))
        root.fail_at_key("camera_path",
                         "'camera_path' cannot be combined with 'camera' (give one)");
    if (auto f = root.find("camera")) scene.camera = scene_json::read_camera(*f);
    if (auto f = root.find("camera_path")) {
        scene.camera_animation = scene_json::read_camera_path(*f);
        scene.camera = scene.camera_animation.cameras.front();
    }
    if (auto f = root.find("film")) scene.film = scene_json::read_film(*f);
    if (auto f = root.find("integrator")) scene_json::read_integrator(*f, scene);
    if (auto f = root.find("background")) scene.background = f->as_color();
    // Textures, then materials, whatever the order in the file: materials refer to
    // textures by name, shapes to materials.
    std::vector<scene_json::PendingImage> images;
    if (auto f = root.find("textures")) images = scene_json::read_textures(*f, base_dir, scene);
    if (auto f = root.find("materials")) scene_json::read_materials(*f, scene);
    if (auto f = root.find("sdf")) scene_json::read_sdf(*f, scene);
    if (auto f = root.find("shapes")) scene_json::read_shapes(*f, base_dir, scene);
    if (auto f = root.find("lights")) scene_json::read_lights(*f, scene);
    if (auto f = root.find("environment"))
        scene_json::read_environment(*f, base_dir, scene, images);
    // Last, when every file named has been found and every use of every image is known.
    scene_json::load_images(images, scene);
    return scene;
}

Scene builtin_cornell_box() {
    return load_scene_json(cornell_box_json, "scenes/cornell-box.json (built in)", "");
}

} // namespace lantern
