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

// Places scene.meshes[mesh] (marked instanced) by `m`: a MeshInstance, or, where m mirrors or
// flattens (determinant <= 0; a two-level BVH would turn its faces inside out) or is not
// affine, a world-space copy made by transform_mesh. Returns false (adding nothing) when the
// placed positions would not be finite.
bool add_instance(Scene& scene, uint32_t mesh, const glm::mat4& m);

// Replaces every instance by a world-space copy of its mesh and drops the instanced meshes:
// the flattened scene (for integrators that need every triangle in the world, like
// radiosity, and for comparisons). Throws InputError when the copies would exceed the memory
// budget (core/memory_budget.h).
void expand_instances(Scene& scene);

} // namespace lantern
