// Loop subdivision of triangle meshes (Loop 1987; the notes' scheme for triangular meshes).
// Each level splits every triangle into four: a new "odd" vertex on every edge,
//   interior edge (a, b) with opposite vertices c, d: 3/8 (a + b) + 1/8 (c + d);
//   boundary edge: (a + b) / 2;
// and every old "even" vertex moves to
//   interior, valence n: (1 - n beta) v + beta * (sum of its neighbours),
//     beta = (5/8 - (3/8 + 1/4 cos(2 pi / n))^2) / n   (Loop's weights; 1/16 when n = 6);
//   on a boundary: 3/4 v + 1/8 (the two boundary neighbours);
//   where the boundary is not a simple curve (a corner or a non-manifold edge): unmoved.
// Edges shared by more than two triangles are treated as boundary (crease) edges.
// Topology comes from vertices welded by exact position, so meshes split at texture or
// normal seams are subdivided as one surface. The weights are positive and sum to one, so
// the result stays within the convex hull of the input (the notes' bounding property).
#pragma once

#include "scene/scene.h"

namespace lantern {

// `levels` rounds of Loop subdivision. Triangle t of the input becomes triangles
// 4^levels * t ... 4^levels * (t + 1) - 1 of the output, with its material. Vertex normals
// are dropped (shading uses the new geometric normals); texture coordinates are
// interpolated linearly within each input triangle, which makes every output triangle
// own its three vertices.
TriangleMesh loop_subdivide(const TriangleMesh& mesh, uint32_t levels);

// Every mesh of the scene subdivided `levels` times.
void loop_subdivide_scene(Scene& scene, uint32_t levels);

} // namespace lantern
