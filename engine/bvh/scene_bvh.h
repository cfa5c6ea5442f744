// The BVHs a flattened scene is traced through: one over its world primitives (each instance
// a box among them) and, with instances, one per instanced mesh over its triangles in its own
// space (a two-level BVH; docs/architecture.md, "Instances"), and their GPU layouts in one
// node array and one primitive array.
#pragma once

#include "bvh/bvh.h"
#include "bvh/gpu_layout.h"
#include "render/flat_scene.h"

#include <vector>

namespace lantern {

struct SceneBvh {
    Bvh top;                 // over flat.primitives[0, world_primitive_count())
    std::vector<Bvh> meshes; // meshes[k] over prototype k's primitives (indices from 0)

    size_t node_count() const;
    uint32_t depth() const; // the deepest level's
    double sah_cost(const BvhBuildOptions& options = {}) const; // the top level's
};

SceneBvh build_scene_bvh(const FlatScene& flat, const BvhBuildOptions& options = {});
// The meshes' BVHs beside a top level built elsewhere (the benchmark builds one per layout).
SceneBvh scene_bvh_with_top(const FlatScene& flat, Bvh top);

// The GPU layout of every level: the top level's nodes and primitives first (its root is node
// 0), then each mesh's; an instance's p0.x names the root node of its mesh.
GpuBvh make_gpu_scene_bvh(BvhLayout layout, const SceneBvh& bvh, const FlatScene& flat);

} // namespace lantern
