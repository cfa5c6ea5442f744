// Readers for the sections of a JSON scene (docs/scene-format.md). Each one checks its part
// of the schema completely and reports problems through JsonField, so every error names the
// file, the JSON path and the line:column of the value at fault.
#pragma once

#include "scene/json_field.h"
#include "scene/scene.h"

#include <glm/glm.hpp>

#include <string>

namespace lantern::scene_json {

Camera read_camera(const JsonField& field);
Film read_film(const JsonField& field);
void read_integrator(const JsonField& field, Scene& scene);
// Appends the named materials in document order.
void read_materials(const JsonField& field, Scene& scene);
// Needs the materials already read; appends glTF materials of referenced models.
void read_shapes(const JsonField& field, const std::string& base_dir, Scene& scene);
void read_lights(const JsonField& field, Scene& scene);
// An affine matrix from {"matrix"} or {"translate", "rotate", "scale"}.
glm::mat4 read_transform(const JsonField& field);

} // namespace lantern::scene_json
