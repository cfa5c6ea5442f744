#include "bvh/gpu_layout.h"

#include "core/error.h"

#include <stdexcept>

namespace lantern {

using shader::GpuBvhNode;
using shader::GpuPrimitive;

const char* layout_name(BvhLayout layout) {
    switch (layout) {
    case BvhLayout::bvh2: return "bvh2";
    case BvhLayout::bvh8q: return "bvh8q";
    }
    return "?";
}

const std::vector<BvhLayout>& all_layouts() {
    static const std::vector<BvhLayout> layouts = {BvhLayout::bvh2, BvhLayout::bvh8q};
    return layouts;
}

BvhLayout parse_layout(const std::string& name, const std::string& what) {
    for (BvhLayout l : all_layouts())
        if (name == layout_name(l)) return l;
    throw InputError(what + " '" + name + "': expected bvh2 or bvh8q");
}

GpuBvh make_gpu_bvh(BvhLayout layout, const Bvh& bvh, const std::vector<GpuPrimitive>& prims) {
    switch (layout) {
    case BvhLayout::bvh2: return make_gpu_bvh2(bvh, prims);
    case BvhLayout::bvh8q: return make_gpu_bvh8q(bvh, prims);
    }
    throw std::logic_error("unknown BVH layout");
}

namespace {

float bits(uint32_t v) { return glm::uintBitsToFloat(v); }

// Writes one child slot: box, index (GPU node or first primitive) and count.
void set_child(glm::vec4& min_slot, glm::vec4& max_slot, const Aabb& box, uint32_t index,
               uint32_t count) {
    min_slot = glm::vec4(box.min, bits(index));
    max_slot = glm::vec4(box.max, bits(count));
}

} // namespace

GpuBvh make_gpu_bvh2(const Bvh& bvh, const std::vector<GpuPrimitive>& prims) {
    GpuBvh out;
    out.layout = BvhLayout::bvh2;
    out.depth = bvh.depth;
    out.primitives.reserve(prims.size());
    for (uint32_t p : bvh.prim_order) out.primitives.push_back(prims[p]);

    const Aabb empty_box; // never entered: its index is INVALID_ID
    if (prims.empty() || bvh.nodes.empty()) {
        GpuBvhNode n;
        set_child(n.left_min, n.left_max, empty_box, shader::INVALID_ID, 0);
        set_child(n.right_min, n.right_max, empty_box, shader::INVALID_ID, 0);
        out.nodes.push_back(n);
        return out;
    }
    const BvhNode& root = bvh.nodes[0];
    if (root.is_leaf()) {
        GpuBvhNode n;
        set_child(n.left_min, n.left_max, root.bounds, root.first, root.count);
        set_child(n.right_min, n.right_max, empty_box, shader::INVALID_ID, 0);
        out.nodes.push_back(n);
        return out;
    }
    // Every canonical inner node becomes one GPU node; number them depth-first so that a
    // node's nearer child tends to follow it in memory.
    std::vector<uint32_t> gpu_index(bvh.nodes.size(), UINT32_MAX);
    std::vector<uint32_t> stack{0};
    std::vector<uint32_t> order;
    while (!stack.empty()) {
        uint32_t i = stack.back();
        stack.pop_back();
        gpu_index[i] = uint32_t(order.size());
        order.push_back(i);
        const BvhNode& n = bvh.nodes[i];
        for (uint32_t c : {n.first + 1, n.first})
            if (!bvh.nodes[c].is_leaf()) stack.push_back(c);
    }
    out.nodes.resize(order.size());
    for (size_t k = 0; k < order.size(); ++k) {
        const BvhNode& n = bvh.nodes[order[k]];
        const BvhNode& l = bvh.nodes[n.first];
        const BvhNode& r = bvh.nodes[n.first + 1];
        GpuBvhNode& g = out.nodes[k];
        set_child(g.left_min, g.left_max, l.bounds, l.is_leaf() ? l.first : gpu_index[n.first],
                  l.count);
        set_child(g.right_min, g.right_max, r.bounds,
                  r.is_leaf() ? r.first : gpu_index[n.first + 1], r.count);
    }
    return out;
}

} // namespace lantern
