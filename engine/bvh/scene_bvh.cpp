#include "bvh/scene_bvh.h"

#include "render/primitive_bounds.h"

#include <algorithm>

namespace lantern {

namespace {

std::vector<shader::GpuPrimitive> range(const FlatScene& flat, uint32_t first, uint32_t count) {
    return std::vector<shader::GpuPrimitive>(flat.primitives.begin() + first,
                                             flat.primitives.begin() + first + count);
}

void build_meshes(const FlatScene& flat, const BvhBuildOptions& options, SceneBvh& out) {
    for (const FlatPrototype& proto : flat.prototypes)
        out.meshes.push_back(build_bvh(primitive_bounds(range(flat, proto.first, proto.count)),
                                       options));
}

// Appends `level` to `all`, its node and primitive indices moved past what `all` holds.
void append_level(GpuBvh& all, const GpuBvh& level) {
    const uint32_t node_offset = uint32_t(all.node_count());
    const uint32_t prim_offset = uint32_t(all.primitives.size());
    for (shader::GpuBvhNode n : level.nodes) {
        for (glm::vec4* slot : {&n.left_min, &n.right_min}) {
            const uint32_t count = glm::floatBitsToUint((slot + 1)->w);
            const uint32_t index = glm::floatBitsToUint(slot->w);
            if (count > 0)
                slot->w = glm::uintBitsToFloat(index + prim_offset);
            else if (index != shader::INVALID_ID)
                slot->w = glm::uintBitsToFloat(index + node_offset);
        }
        all.nodes.push_back(n);
    }
    for (shader::GpuWideNode n : level.wide_nodes) {
        n.index.x += node_offset;
        n.index.y += prim_offset;
        all.wide_nodes.push_back(n);
    }
    all.primitives.insert(all.primitives.end(), level.primitives.begin(), level.primitives.end());
    all.depth = std::max(all.depth, level.depth);
}

} // namespace

size_t SceneBvh::node_count() const {
    size_t n = top.nodes.size();
    for (const Bvh& b : meshes)
        n += b.nodes.size();
    return n;
}

uint32_t SceneBvh::depth() const {
    uint32_t d = top.depth;
    for (const Bvh& b : meshes)
        d = std::max(d, b.depth);
    return d;
}

double SceneBvh::sah_cost(const BvhBuildOptions& options) const {
    return bvh_sah_cost(top, options);
}

SceneBvh build_scene_bvh(const FlatScene& flat, const BvhBuildOptions& options) {
    SceneBvh out;
    out.top = build_bvh(primitive_bounds(range(flat, 0, flat.world_primitive_count())), options);
    build_meshes(flat, options, out);
    return out;
}

SceneBvh scene_bvh_with_top(const FlatScene& flat, Bvh top) {
    SceneBvh out;
    out.top = std::move(top);
    build_meshes(flat, {}, out);
    return out;
}

GpuBvh make_gpu_scene_bvh(BvhLayout layout, const SceneBvh& bvh, const FlatScene& flat) {
    GpuBvh all = make_gpu_bvh(layout, bvh.top, range(flat, 0, flat.world_primitive_count()));
    if (flat.prototypes.empty()) return all;
    std::vector<uint32_t> roots;
    for (size_t k = 0; k < flat.prototypes.size(); ++k) {
        roots.push_back(uint32_t(all.node_count()));
        const FlatPrototype& proto = flat.prototypes[k];
        append_level(all, make_gpu_bvh(layout, bvh.meshes[k], range(flat, proto.first, proto.count)));
    }
    const uint32_t top_count = flat.world_primitive_count();
    for (uint32_t i = 0; i < top_count; ++i) {
        shader::GpuPrimitive& p = all.primitives[i];
        if (shader::prim_kind(p) == shader::PRIM_INSTANCE)
            p.p0.x = glm::uintBitsToFloat(roots[glm::floatBitsToUint(p.p0.y)]);
    }
    return all;
}

} // namespace lantern
