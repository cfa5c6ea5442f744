// Readers for the sections of a JSON scene (docs/scene-format.md). Each one checks its part
// of the schema completely and reports problems through JsonField, so every error names the
// file, the JSON path and the line:column of the value at fault.
#pragma once

#include "scene/json_field.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace lantern::scene_json {

// An image file named by the scene, read once the materials say how it is used: an image
// used as a colour (base colour, emission) is decoded from sRGB unless "srgb" says
// otherwise; one used as data (normal, metallic-roughness map) is kept linear.
struct PendingImage {
    uint32_t texture; // index in Scene::textures
    JsonField file;   // the "file" value, for messages
    std::string path; // resolved against the scene's directory
    std::optional<bool> srgb;
};

Camera read_camera(const JsonField& field);
// A camera's fields without the check for unknown keys (for camera_path keys).
Camera read_camera_fields(const JsonField& field);
CameraAnimation read_camera_path(const JsonField& field);
Film read_film(const JsonField& field);
void read_integrator(const JsonField& field, Scene& scene);
// Appends the named textures in document order; image files are only checked to exist,
// and returned for load_images.
std::vector<PendingImage> read_textures(const JsonField& field, const std::string& base_dir,
                                        Scene& scene);
// Appends the named materials in document order; needs the textures already read.
void read_materials(const JsonField& field, Scene& scene);
// The top-level "environment": appends its image to the textures and to `images`.
void read_environment(const JsonField& field, const std::string& base_dir, Scene& scene,
                      std::vector<PendingImage>& images);
// Decodes the pending images into their textures, once every material is known.
void load_images(const std::vector<PendingImage>& images, Scene& scene);
// Needs the materials already read; appends glTF materials of referenced models.
void read_shapes(const JsonField& field, const std::string& base_dir, Scene& scene);
void read_lights(const JsonField& field, Scene& scene);
// The "sdf" objects (docs/sdf.md); needs the materials already read.
void read_sdf(const JsonField& field, Scene& scene);
// An affine matrix from {"matrix"} or {"translate", "rotate", "scale"}.
glm::mat4 read_transform(const JsonField& field);
// read_transform for shapes whose radii scale with it: a uniform scale, rotation and
// translation, its scale in `scale`; else "<what> accept only a uniform scale, rotation and
// translation<why>" at the field.
glm::mat4 read_similarity(const JsonField& field, const std::string& what, float& scale,
                          const std::string& why = "");

} // namespace lantern::scene_json
