// Conversion of the canonical BVH to GPU node formats (tagged by BvhLayout), with the
// primitives reordered into each layout's leaf order.
#pragma once

#include "render/primitive_bounds.h"

#include "bvh/bvh.h"
#include "shared/data/bvh_node.h"
#include "shared/data/scene_data.h"

#include <string>
#include <vector>

namespace lantern {

// bvh2: binary nodes with both child boxes (shared/data/bvh_node.h GpuBvhNode).
// bvh8q: 8-wide nodes with quantised child boxes (GpuWideNode).
enum class BvhLayout { bvh2 = BVH_LAYOUT_BVH2, bvh8q = BVH_LAYOUT_BVH8Q };

// The layout SceneBuffers uploads unless told otherwise, which every scene kernel
// traverses (shared/data/bvh_node.h BVH_DEFAULT_LAYOUT).
constexpr BvhLayout kDefaultBvhLayout = BvhLayout(BVH_DEFAULT_LAYOUT);

const char* layout_name(BvhLayout layout);
// "bvh2" or "bvh8q"; throws InputError naming `what` otherwise.
BvhLayout parse_layout(const std::string& name, const std::string& what);
const std::vector<BvhLayout>& all_layouts();

struct GpuBvh {
    BvhLayout layout = BvhLayout::bvh2;
    std::vector<shader::GpuBvhNode> nodes;        // bvh2
    std::vector<shader::GpuWideNode> wide_nodes;  // bvh8q
    std::vector<shader::GpuPrimitive> primitives; // in the layout's leaf order
    uint32_t depth = 0; // levels of GPU nodes below the root (the traversal stack's need)

    size_t node_count() const {
        return layout == BvhLayout::bvh2 ? nodes.size() : wide_nodes.size();
    }
    size_t node_bytes() const {
        return layout == BvhLayout::bvh2 ? nodes.size() * sizeof(shader::GpuBvhNode)
                                         : wide_nodes.size() * sizeof(shader::GpuWideNode);
    }
};

GpuBvh make_gpu_bvh(BvhLayout layout, const Bvh& bvh,
                    const std::vector<shader::GpuPrimitive>& prims);
GpuBvh make_gpu_bvh2(const Bvh& bvh, const std::vector<shader::GpuPrimitive>& prims);
GpuBvh make_gpu_bvh8q(const Bvh& bvh, const std::vector<shader::GpuPrimitive>& prims);

// What the bvh8q kernels bind at BINDING_BVH_NODES, as RGBA32UI texels: a header (x: first
// node texel, y: first primitive texel), the nodes (five texels each) and a copy of the
// primitives in leaf order (three each), which the traversal reads through texel fetches.
std::vector<glm::uvec4> bvh8q_texels(const GpuBvh& bvh);

} // namespace lantern
