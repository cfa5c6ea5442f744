// The closed-form form factors of ../shared/reference/analytic.md as scenes, for the tests
// and `lantern bench`: each case is two surfaces (scene meshes 0 and 1) and the value of
// F(0 -> 1). Also the small builders they use, and F between two scene meshes summed from
// element rows.
#pragma once

#include "radiosity/mesh.h"

#include <string>
#include <vector>

namespace lantern::radiosity {

struct AnalyticCase {
    std::string name;
    Scene scene;      // meshes 0 and 1 are the two surfaces
    double expected;  // F(mesh 0 -> mesh 1)
    float patch_size; // a mesh fine enough for 1 %
};

// Parallel unit squares 1 apart, parallel 1 x 1.5 rectangles 0.5 apart, perpendicular unit
// squares sharing an edge, coaxial unit disks 1 apart (as equal-area 64-gons).
std::vector<AnalyticCase> analytic_cases();

uint32_t add_material(Scene& s, glm::vec3 albedo, glm::vec3 emission = glm::vec3(0.0f));
// The quad a, b, c, d (in order around it) as two triangles whose front faces `towards`.
void add_quad_facing(Scene& s, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d,
                     glm::vec3 towards, uint32_t material);
// A disk as a fan of `segments` triangles with the disk's area, facing `normal`.
void add_disk(Scene& s, glm::vec3 centre, glm::vec3 normal, float radius, uint32_t segments,
              uint32_t material);

// The scene mesh each element lies on.
std::vector<uint32_t> element_meshes(const Scene& scene, const PatchMesh& mesh);

// F(scene mesh `from` -> scene mesh `to`) from the dense rows f (n x n): the area-weighted
// mean over from's elements of their summed form factors to to's elements.
double mesh_form_factor(const Scene& scene, const PatchMesh& mesh, const std::vector<float>& f,
                        uint32_t from, uint32_t to);

} // namespace lantern::radiosity
