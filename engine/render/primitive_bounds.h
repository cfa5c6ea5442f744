// The one place that knows each primitive kind's extent (triangles: three corners; spheres:
// centre ± radius; SDF objects: their box), used by the BVH build, the automatic AO radius
// and the photon mapper's bounding sphere alike.
#pragma once

#include "core/aabb.h"
#include "shared/data/scene_data.h"

#include <vector>

namespace lantern {

Aabb primitive_bounds(const shader::GpuPrimitive& p);
std::vector<Aabb> primitive_bounds(const std::vector<shader::GpuPrimitive>& prims);
// The box around every primitive (empty for no primitives).
Aabb scene_bounds(const std::vector<shader::GpuPrimitive>& prims);

} // namespace lantern
