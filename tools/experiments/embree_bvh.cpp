#include "experiments/embree_bvh.h"

#include "bvh/gpu_layout.h"
#include "core/error.h"

#include <embree3/rtcore.h>

#include <algorithm>

namespace lantern::cpu {

namespace {

// Nodes as Embree's callbacks build them (allocated by its thread-local allocator).
struct BuildNode {
    bool leaf = false;
    Aabb bounds[2];
    BuildNode* children[2] = {nullptr, nullptr};
    uint32_t prim_count = 0;
    uint32_t prims[RTC_BUILD_MAX_PRIMITIVES_PER_LEAF];
};

void* create_node(RTCThreadLocalAllocator alloc, unsigned int child_count, void*) {
    void* mem = rtcThreadLocalAlloc(alloc, sizeof(BuildNode), 16);
    return new (mem) BuildNode();
}

void set_children(void* node_ptr, void** children, unsigned int count, void*) {
    auto* node = static_cast<BuildNode*>(node_ptr);
    for (unsigned i = 0; i < count && i < 2; ++i)
        node->children[i] = static_cast<BuildNode*>(children[i]);
}

void set_bounds(void* node_ptr, const RTCBounds** bounds, unsigned int count, void*) {
    auto* node = static_cast<BuildNode*>(node_ptr);
    for (unsigned i = 0; i < count && i < 2; ++i) {
        node->bounds[i].min = glm::vec3(bounds[i]->lower_x, bounds[i]->lower_y, bounds[i]->lower_z);
        node->bounds[i].max = glm::vec3(bounds[i]->upper_x, bounds[i]->upper_y, bounds[i]->upper_z);
    }
}

void* create_leaf(RTCThreadLocalAllocator alloc, const RTCBuildPrimitive* prims, size_t count,
                  void*) {
    void* mem = rtcThreadLocalAlloc(alloc, sizeof(BuildNode), 16);
    auto* node = new (mem) BuildNode();
    node->leaf = true;
    node->prim_count = uint32_t(std::min<size_t>(count, RTC_BUILD_MAX_PRIMITIVES_PER_LEAF));
    for (uint32_t i = 0; i < node->prim_count; ++i) {
        node->prims[i] = prims[i].primID;
        node->bounds[0].grow(glm::vec3(prims[i].lower_x, prims[i].lower_y, prims[i].lower_z));
        node->bounds[0].grow(glm::vec3(prims[i].upper_x, prims[i].upper_y, prims[i].upper_z));
    }
    return node;
}

// Bounds of the part of triangle `p` (clipped to the build primitive's current box) on each
// side of the plane x[dim] = pos: the vertices on each side plus the edge crossings.
void split_primitive(const RTCBuildPrimitive* prim, unsigned int dim, float pos, RTCBounds* left,
                     RTCBounds* right, void* user) {
    const auto& prims = *static_cast<const std::vector<shader::GpuPrimitive>*>(user);
    const shader::GpuPrimitive& p = prims[prim->primID];
    Aabb box;
    box.min = glm::vec3(prim->lower_x, prim->lower_y, prim->lower_z);
    box.max = glm::vec3(prim->upper_x, prim->upper_y, prim->upper_z);
    Aabb l, r;
    if (shader::prim_kind(p) == shader::PRIM_TRIANGLE) {
        glm::vec3 v[3] = {glm::vec3(p.p0), glm::vec3(p.p1), glm::vec3(p.p2)};
        for (int i = 0; i < 3; ++i) {
            const glm::vec3& a = v[i];
            const glm::vec3& b = v[(i + 1) % 3];
            if (a[dim] <= pos) l.grow(a);
            if (a[dim] >= pos) r.grow(a);
            if ((a[dim] < pos && b[dim] > pos) || (a[dim] > pos && b[dim] < pos)) {
                glm::vec3 c = glm::mix(a, b, (pos - a[dim]) / (b[dim] - a[dim]));
                c[dim] = pos;
                l.grow(c);
                r.grow(c);
            }
        }
    } else {
        l = box;
        r = box;
    }
    l.min = glm::max(l.min, box.min);
    l.max = glm::min(l.max, box.max);
    r.min = glm::max(r.min, box.min);
    r.max = glm::min(r.max, box.max);
    l.max[dim] = std::min(l.max[dim], pos);
    r.min[dim] = std::max(r.min[dim], pos);
    *left = RTCBounds{l.min.x, l.min.y, l.min.z, 0.0f, l.max.x, l.max.y, l.max.z, 0.0f};
    *right = RTCBounds{r.min.x, r.min.y, r.min.z, 0.0f, r.max.x, r.max.y, r.max.z, 0.0f};
}

} // namespace

Bvh build_embree_bvh(const std::vector<shader::GpuPrimitive>& prims, const EmbreeBvhOptions& o) {
    Bvh out;
    if (prims.empty()) {
        out.nodes.emplace_back();
        return out;
    }
    std::vector<Aabb> boxes = primitive_bounds(prims);
    std::vector<RTCBuildPrimitive> build(prims.size());
    for (size_t i = 0; i < prims.size(); ++i) {
        build[i] = {boxes[i].min.x, boxes[i].min.y, boxes[i].min.z, 0u,
                    boxes[i].max.x, boxes[i].max.y, boxes[i].max.z, unsigned(i)};
    }
    // Room for the references spatial splits add.
    if (o.high_quality) build.resize(2 * prims.size());

    RTCDevice device = rtcNewDevice(nullptr);
    if (!device) throw DeviceError("Embree: rtcNewDevice failed");
    RTCBVH bvh = rtcNewBVH(device);
    RTCBuildArguments args = rtcDefaultBuildArguments();
    args.buildQuality = o.high_quality ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM;
    args.maxBranchingFactor = 2;
    args.maxDepth = 56;
    args.sahBlockSize = 1;
    args.minLeafSize = 1;
    args.maxLeafSize = o.max_leaf_size;
    args.traversalCost = o.traversal_cost;
    args.intersectionCost = o.intersection_cost;
    args.bvh = bvh;
    args.primitives = build.data();
    args.primitiveCount = prims.size();
    args.primitiveArrayCapacity = build.size();
    args.createNode = create_node;
    args.setNodeChildren = set_children;
    args.setNodeBounds = set_bounds;
    args.createLeaf = create_leaf;
    args.splitPrimitive = o.high_quality ? split_primitive : nullptr;
    args.userPtr = const_cast<std::vector<shader::GpuPrimitive>*>(&prims);
    auto* root = static_cast<BuildNode*>(rtcBuildBVH(&args));
    if (!root) {
        rtcReleaseBVH(bvh);
        rtcReleaseDevice(device);
        throw DeviceError("Embree: rtcBuildBVH failed");
    }

    // To the canonical form: siblings adjacent, leaves as ranges of prim_order.
    struct Item {
        const BuildNode* node;
        uint32_t index;
        uint32_t depth;
    };
    Aabb root_box;
    if (root->leaf) {
        root_box = root->bounds[0];
    } else {
        root_box = root->bounds[0];
        root_box.grow(root->bounds[1]);
    }
    out.nodes.push_back(BvhNode{root_box, 0, 0});
    std::vector<Item> stack{{root, 0, 0}};
    while (!stack.empty()) {
        Item it = stack.back();
        stack.pop_back();
        out.depth = std::max(out.depth, it.depth);
        if (it.node->leaf) {
            BvhNode& n = out.nodes[it.index];
            n.first = uint32_t(out.prim_order.size());
            n.count = it.node->prim_count;
            for (uint32_t i = 0; i < it.node->prim_count; ++i)
                out.prim_order.push_back(it.node->prims[i]);
            continue;
        }
        uint32_t left = uint32_t(out.nodes.size());
        out.nodes[it.index].first = left;
        out.nodes[it.index].count = 0;
        for (int c = 0; c < 2; ++c) {
            BvhNode child;
            child.bounds = it.node->bounds[c];
            out.nodes.push_back(child);
        }
        stack.push_back({it.node->children[1], left + 1, it.depth + 1});
        stack.push_back({it.node->children[0], left, it.depth + 1});
    }
    rtcReleaseBVH(bvh);
    rtcReleaseDevice(device);
    return out;
}

} // namespace lantern::cpu
