// Doo–Sabin subdivision (the notes' "Making the jump to 3D: Doo-Sabin"): Chaikin's corner
// cutting on surfaces. Each face's corner i becomes a new point, the mean of the face's
// corners with the weights α_ii = (n + 5) / 4n, α_ij = (3 + 2 cos(2π(i − j)/n)) / 4n (for a
// quad the notes' 9/16, 3/16, 3/16, 1/16); every face becomes the face of its new points
// (an F-face), every edge a quad across it (an E-face), every vertex a face of the new
// points around it (a V-face, of its valence). The limit surface is the biquadratic
// B-spline, C1 everywhere. Written here: the notes teach it, and OpenSubdiv (which refines
// Catmull–Clark and Loop for scene/subdivision.h) has no Doo–Sabin scheme.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

namespace lantern {

// A polygon mesh and the values its corners carry (texture coordinates, colours: each
// empty or indexed by value_corners); faces as sizes and corners, closed, manifold and
// consistently wound (scene/subdivision.cpp checks that first).
struct DooSabinMesh {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec2> uvs, uvs1;
    std::vector<glm::vec4> colors;
    std::vector<uint32_t> face_sizes, face_corners;
    // Per face corner, the index of its values (a mesh file's own vertex, split where its
    // uvs have seams); empty: face_corners (one value per vertex).
    std::vector<uint32_t> value_corners;
};

// The Doo–Sabin weight of corner j in the point of corner i, for a face of n corners.
double doo_sabin_weight(uint32_t n, uint32_t i, uint32_t j);

// One level of refinement: F + E + V faces, one new vertex per face corner, carrying the
// same mean of its face's values as of its positions (so one value per vertex after it).
DooSabinMesh doo_sabin_level(const DooSabinMesh& mesh);

} // namespace lantern
