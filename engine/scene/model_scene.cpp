// A model file (glTF or a mesh format) rendered on its own: whatever the file lacks (a
// camera, any light) is made up so that any model gives a sensible picture without a scene
// file.
#include "scene/gltf.h"
#include "scene/mesh_file.h"
#include "scene/loader.h"
#include "scene/transform.h"
#include "core/error.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lantern {

namespace {

// Looks at the bounding box from above and to the side, far enough that its bounding
// sphere fits the vertical field of view.
Camera frame_bounds(const Scene& scene) {
    glm::vec3 lo(std::numeric_limits<float>::max());
    glm::vec3 hi(-std::numeric_limits<float>::max());
    for (const TriangleMesh& mesh : scene.meshes) {
        if (mesh.instanced) continue;
        for (const glm::vec3& p : mesh.positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
    // An instance by the corners of its mesh's box.
    std::vector<std::pair<glm::vec3, glm::vec3>> boxes(scene.meshes.size());
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        boxes[m] = {glm::vec3(std::numeric_limits<float>::max()),
                    glm::vec3(-std::numeric_limits<float>::max())};
        for (const glm::vec3& p : scene.meshes[m].positions) {
            boxes[m].first = glm::min(boxes[m].first, p);
            boxes[m].second = glm::max(boxes[m].second, p);
        }
    }
    for (const MeshInstance& instance : scene.instances) {
        const auto& [a, b] = boxes[instance.mesh];
        if (a.x > b.x) continue;
        for (int c = 0; c < 8; ++c) {
            glm::vec3 corner((c & 1) ? b.x : a.x, (c & 2) ? b.y : a.y, (c & 4) ? b.z : a.z);
            glm::vec3 p(instance.transform * glm::vec4(corner, 1.0f));
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
    if (lo.x > hi.x) lo = hi = glm::vec3(0.0f);
    glm::vec3 centre = 0.5f * (lo + hi);
    float radius = 0.5f * glm::length(hi - lo);
    if (!(radius > 0.0f)) radius = 1.0f;
    const float vfov = 40.0f;
    float distance = radius / std::sin(glm::radians(vfov * 0.5f));
    glm::vec3 from = glm::normalize(glm::vec3(0.3f, 0.35f, 1.0f));
    return camera_look_at(centre + from * distance, centre, glm::vec3(0.0f, 1.0f, 0.0f), vfov);
}

} // namespace

Scene load_model_scene(const std::string& path, std::vector<std::string>* warnings) {
    GltfContent content = import_model(path, warnings);
    Scene scene;
    scene.source = path;
    // The materials index the model's textures: both move, or every texture is lost.
    scene.textures = std::move(content.textures);
    scene.materials = std::move(content.materials);
    scene.meshes = std::move(content.meshes);
    for (const MeshInstance& instance : content.instances)
        if (!add_instance(scene, instance.mesh, instance.transform))
            throw InputError(path, "", 0, 0, "an instance's transformed positions are not finite");
    scene.point_lights = std::move(content.point_lights);
    if (content.camera) {
        scene.camera = *content.camera;
        scene.camera_animation = std::move(content.camera_animation);
        if (content.camera_aspect_ratio > 0.0f) {
            // Keep the default height and let the file's aspect ratio choose the width.
            float width = std::round(float(scene.film.height) * content.camera_aspect_ratio);
            scene.film.width = uint32_t(std::clamp(width, 1.0f, 16384.0f));
        }
    } else {
        scene.camera = frame_bounds(scene);
    }
    // A model without light would render black; a white sky shows its shape.
    if (!scene.has_emitters()) scene.background = glm::vec3(1.0f);
    return scene;
}

} // namespace lantern
