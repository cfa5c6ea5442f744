// Convex hulls of point sets, by qhull (libqhull-dev in Debian: Barber, Dobkin and
// Huhdanpaa's Quickhull), the library the notes' computational-geometry chapter would have us
// write and Debian keeps well. `lantern mesh-info` reports a mesh's hull (its area and volume
// beside the mesh's), and flatten_scene bounds every instance by its mesh's hull vertices
// placed in the world: the tightest box the placed mesh has under any rotation, where the
// eight corners of its own box, rotated, are looser.
#pragma once

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace lantern {

struct ConvexHull {
    bool ok = false;
    double area = 0.0, volume = 0.0;
    std::vector<glm::dvec3> vertices; // the hull's vertices (a subset of the points)
    std::string error;                // why there is none: fewer than four points, coplanar, ...
};

ConvexHull convex_hull(const std::vector<glm::dvec3>& points);

} // namespace lantern
