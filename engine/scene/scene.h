// Scene IR: the backend-neutral description of what to render. Both the GPU path and the
// Embree reference read exactly this; nothing here knows about Vulkan or Embree.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace lantern {

// The notes' camera: position, facing direction, up, and the distance from the eye to a
// viewing plane whose half-height is 1 (so the vertical field of view is
// 2·atan(1 / plane_distance)). A thin lens of radius `aperture_radius`, focused at
// `focus_distance` along `direction`, gives depth of field; radius 0 is a pinhole.
struct Camera {
    glm::vec3 position{0.0f, 0.0f, 0.0f};
    glm::vec3 direction{0.0f, 0.0f, 1.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float plane_distance = 2.0f;
    float aperture_radius = 0.0f;
    float focus_distance = 1.0f;
};

// Builds the notes' camera from look-at form; vertical field of view in degrees.
Camera camera_look_at(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float vfov_degrees);
float camera_vfov_degrees(const Camera& camera);

struct Film {
    uint32_t width = 256;
    uint32_t height = 256;
    uint32_t spp = 64;
    uint32_t seed = 0;
};

enum class MaterialType : uint32_t { diffuse = 0 };

struct Material {
    std::string name;
    MaterialType type = MaterialType::diffuse;
    glm::vec3 albedo{0.8f};   // diffuse reflectance, linear RGB, each in [0, 1]
    glm::vec3 emission{0.0f}; // emitted radiance, linear RGB
    bool two_sided = false;   // emit from both sides (surfaces always reflect on both)
};

struct Sphere {
    glm::vec3 center{0.0f};
    float radius = 1.0f;
    uint32_t material = 0;
};

// Triangles in world space (transforms are applied on load). `triangle_materials` is
// either empty (every triangle uses `material`) or holds one index per triangle.
struct TriangleMesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices; // three per triangle
    uint32_t material = 0;
    std::vector<uint32_t> triangle_materials;
    size_t triangle_count() const { return indices.size() / 3; }
};

// Radiant intensity in W/sr (linear RGB).
struct PointLight {
    glm::vec3 position{0.0f};
    glm::vec3 intensity{1.0f};
};

struct Scene {
    std::string source; // file it came from, for messages
    Camera camera;
    Film film;
    std::string integrator = "path";
    uint32_t max_depth = 8;
    glm::vec3 background{0.0f}; // radiance of a uniform environment seen by escaping rays
    std::vector<Material> materials;
    std::vector<Sphere> spheres;
    std::vector<TriangleMesh> meshes;
    std::vector<PointLight> point_lights;

    size_t triangle_count() const;
    bool has_emitters() const; // any emissive material in use, point light or background
};

} // namespace lantern
