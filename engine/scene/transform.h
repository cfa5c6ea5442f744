// Placing geometry in the world: the matrices a scene file or a glTF node describes, and
// applying them to triangles so that the Scene IR holds world-space data only.
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

namespace lantern {

// Rotation by Euler angles in degrees, applied about X first, then Y, then Z.
glm::mat4 euler_rotation_degrees(glm::vec3 degrees);

// scale, then rotate, then translate: T · R · S.
glm::mat4 compose_trs(glm::vec3 translate, const glm::mat4& rotate, glm::vec3 scale);

// Whether `m` is a rotation (or reflection) times a uniform scale plus a translation, the
// only transforms that keep a sphere a sphere; `scale` receives the factor when it is.
bool is_similarity(const glm::mat4& m, float* scale);

// Transforms the positions (and the normals, by the inverse transpose) in place. A
// mirroring transform (negative determinant) would turn front faces into back faces, so
// the winding is flipped to keep them in front. A singular matrix drops the normals, and
// a normal that degenerates becomes zero (shading then uses the geometric normal).
// Returns false when a transformed position is not finite.
bool transform_mesh(TriangleMesh& mesh, const glm::mat4& m);

} // namespace lantern
