// bvh8q: the canonical binary BVH collapsed into 8-wide nodes with quantised child boxes
// (shared/data/bvh_node.h GpuWideNode).
//
// Collapse: by the dynamic programme of Ylitie et al. (section 3.1), which picks for every
// canonical subtree the SAH-cheapest way to become at most i slots (i = 1..8) of its parent:
// one leaf slot (at most three primitives), one wide node, or a split of the budget between
// its two children. A canonical leaf of more primitives becomes slots of three. Slots are then
// assigned by direction: slot s prefers the child whose centre lies farthest along (±1, ±1, ±1)
// with the signs of s's bits (1: +), so that a ray of octant o meets slot o first.
#include "bvh/gpu_layout.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace lantern {

using shader::GpuPrimitive;
using shader::GpuWideNode;

namespace {

struct Slot {
    bool inner = false;
    uint32_t canonical = 0;  // inner: the canonical node that becomes the wide child
    uint32_t prim_begin = 0; // leaf: range in prim_order
    uint32_t prim_count = 0;
    Aabb box;
};

struct Collapser {
    const Bvh& bvh;
    const std::vector<GpuPrimitive>& prims;
    std::vector<Aabb> prim_boxes;
    std::vector<uint32_t> sub_begin; // per canonical node: its primitives in prim_order
    std::vector<uint32_t> sub_count;
    GpuBvh out;

    Collapser(const Bvh& b, const std::vector<GpuPrimitive>& p) : bvh(b), prims(p) {
        prim_boxes = primitive_bounds(prims);
        subtree_ranges();
        plan();
    }

    void subtree_ranges() {
        const size_t n = bvh.nodes.size();
        sub_begin.assign(n, 0);
        sub_count.assign(n, 0);
        // Children have larger indices than their parents, so a reverse sweep sees both
        // children of a node before the node itself.
        for (size_t k = n; k-- > 0;) {
            const BvhNode& node = bvh.nodes[k];
            if (node.is_leaf()) {
                sub_begin[k] = node.first;
                sub_count[k] = node.count;
            } else if (node.first + 1 < n) {
                sub_begin[k] = std::min(sub_begin[node.first], sub_begin[node.first + 1]);
                sub_count[k] = sub_count[node.first] + sub_count[node.first + 1];
            }
        }
    }

    // SAH costs of the collapse (relative; a node visit and a primitive test). A visit costs
    // lavapipe about as much as three triangle tests, as on GPUs (Ylitie et al. use 1, 0.3).
    static constexpr float kNodeCost = 1.0f;
    static constexpr float kPrimCost = 0.3f;
    static constexpr uint32_t kArity = shader::WIDE_ARITY;

    // Per canonical node and slot budget i (1..8): the least SAH cost of its subtree as a
    // forest of at most i slots, and how it is reached.
    struct Choice {
        float cost[kArity];
        uint8_t split[kArity]; // i >= 2: 0 = use i - 1 slots, else the left child's budget
        bool leaf;             // i == 1: one leaf slot (else a wide node)
    };
    std::vector<Choice> choice;

    uint32_t leaf_slots(uint32_t k) const {
        return (sub_count[k] + shader::WIDE_MAX_LEAF_PRIMS - 1) / shader::WIDE_MAX_LEAF_PRIMS;
    }

    // Ylitie et al., section 3.1, with canonical leaves of more than three primitives
    // allowed as several leaf slots.
    void plan() {
        const size_t n = bvh.nodes.size();
        choice.assign(n, Choice{});
        const float inf = std::numeric_limits<float>::infinity();
        for (size_t k = n; k-- > 0;) {
            const BvhNode& node = bvh.nodes[k];
            Choice& c = choice[k];
            float area = node.bounds.half_area();
            float prim_cost = kPrimCost * area * float(sub_count[k]);
            if (node.is_leaf()) {
                uint32_t slots = leaf_slots(uint32_t(k));
                for (uint32_t i = 0; i < kArity; ++i) {
                    c.cost[i] = i + 1 >= slots ? prim_cost : kNodeCost * area + prim_cost;
                    c.split[i] = 0;
                }
                c.leaf = slots == 1;
                continue;
            }
            const Choice& l = choice[node.first];
            const Choice& r = choice[node.first + 1];
            float distribute[kArity];
            uint8_t best_split[kArity];
            for (uint32_t i = 1; i < kArity; ++i) { // budget i + 1
                distribute[i] = inf;
                best_split[i] = 0;
                for (uint32_t a = 0; a < i; ++a) { // left gets a + 1, right i - a
                    float v = l.cost[a] + r.cost[i - a - 1];
                    if (v < distribute[i]) {
                        distribute[i] = v;
                        best_split[i] = uint8_t(a + 1);
                    }
                }
            }
            float internal = kNodeCost * area + distribute[kArity - 1];
            float leaf = sub_count[k] <= shader::WIDE_MAX_LEAF_PRIMS ? prim_cost : inf;
            c.leaf = leaf <= internal;
            c.cost[0] = std::min(leaf, internal);
            c.split[0] = 0;
            for (uint32_t i = 1; i < kArity; ++i) {
                if (c.cost[i - 1] <= distribute[i]) {
                    c.cost[i] = c.cost[i - 1];
                    c.split[i] = 0;
                } else {
                    c.cost[i] = distribute[i];
                    c.split[i] = best_split[i];
                }
            }
        }
    }

    // The slots subtree `k` becomes with a budget of `budget` slots.
    void collect(uint32_t k, uint32_t budget, std::vector<Slot>& slots) const {
        const BvhNode& node = bvh.nodes[k];
        const Choice& c = choice[k];
        if (node.is_leaf()) {
            if (budget >= leaf_slots(k)) {
                add_leaf_slots(k, slots);
            } else {
                add_inner_slot(k, slots);
            }
            return;
        }
        if (budget == 1) {
            if (c.leaf)
                add_leaf_slots(k, slots);
            else
                add_inner_slot(k, slots);
            return;
        }
        uint8_t split = c.split[budget - 1];
        if (split == 0) {
            collect(k, budget - 1, slots);
            return;
        }
        collect(node.first, split, slots);
        collect(node.first + 1, budget - split, slots);
    }

    void add_leaf_slots(uint32_t k, std::vector<Slot>& slots) const {
        for (uint32_t b = 0; b < sub_count[k]; b += shader::WIDE_MAX_LEAF_PRIMS) {
            Slot s;
            s.prim_begin = sub_begin[k] + b;
            s.prim_count = std::min(shader::WIDE_MAX_LEAF_PRIMS, sub_count[k] - b);
            s.box = range_box(s.prim_begin, s.prim_count);
            slots.push_back(s);
        }
    }

    void add_inner_slot(uint32_t k, std::vector<Slot>& slots) const {
        Slot s;
        s.inner = true;
        s.canonical = k;
        s.box = bvh.nodes[k].bounds;
        slots.push_back(s);
    }

    Aabb range_box(uint32_t begin, uint32_t count) const {
        Aabb box;
        for (uint32_t i = begin; i < begin + count; ++i)
            box.grow(prim_boxes[bvh.prim_order[i]]);
        return box;
    }

    // The slots of the wide node made from canonical node `k`.
    std::vector<Slot> make_slots(uint32_t k) const {
        std::vector<Slot> slots;
        const BvhNode& node = bvh.nodes[k];
        if (node.is_leaf()) {
            add_leaf_slots(k, slots); // the root is a leaf
        } else {
            uint8_t split = 0;
            // The best distribution of all eight slots between the two children.
            float best = std::numeric_limits<float>::infinity();
            for (uint32_t a = 1; a < kArity; ++a) {
                float v =
                    choice[node.first].cost[a - 1] + choice[node.first + 1].cost[kArity - a - 1];
                if (v < best) {
                    best = v;
                    split = uint8_t(a);
                }
            }
            collect(node.first, split, slots);
            collect(node.first + 1, kArity - split, slots);
        }
        if (slots.size() > kArity) throw std::logic_error("bvh8q: too many slots");
        return slots;
    }

    // Greedy assignment of children to the eight direction slots (see the file comment).
    static std::vector<int> assign_slots(const std::vector<Slot>& slots, const Aabb& box) {
        std::vector<int> slot_of(slots.size(), -1);
        bool taken[8] = {};
        glm::vec3 centre = box.center();
        for (size_t round = 0; round < slots.size(); ++round) {
            float best = -std::numeric_limits<float>::infinity();
            int best_child = -1, best_slot = -1;
            for (size_t c = 0; c < slots.size(); ++c) {
                if (slot_of[c] >= 0) continue;
                glm::vec3 d = slots[c].box.center() - centre;
                for (int s = 0; s < 8; ++s) {
                    if (taken[s]) continue;
                    glm::vec3 u((s & 1) ? 1.0f : -1.0f, (s & 2) ? 1.0f : -1.0f,
                                (s & 4) ? 1.0f : -1.0f);
                    float score = glm::dot(d, u);
                    if (score > best) {
                        best = score;
                        best_child = int(c);
                        best_slot = s;
                    }
                }
            }
            slot_of[best_child] = best_slot;
            taken[best_slot] = true;
        }
        return slot_of;
    }

    static void set_byte(uint32_t& lo_word, uint32_t& hi_word, uint32_t slot, uint32_t value) {
        uint32_t& w = slot < 4 ? lo_word : hi_word;
        w |= (value & 0xffu) << (8u * (slot & 3u));
    }

    // Quantises the slot boxes conservatively on a power-of-two grid per axis.
    static void quantise(GpuWideNode& n, const Aabb& box, const std::vector<Slot>& slots,
                         const std::vector<int>& slot_of, uint32_t imask) {
        glm::vec3 origin = box.min;
        uint32_t exps[3];
        float scale[3];
        for (int a = 0; a < 3; ++a) {
            float extent = box.max[a] - origin[a];
            int e = -126;
            if (extent > 0.0f) {
                // A little slack above extent / 255 so that rounding of origin + 255 * scale
                // can never fall short of the box.
                std::frexp(double(extent) / 255.0 * (1.0 + 1e-5), &e);
                e = std::clamp(e, -126, 127);
            }
            exps[a] = uint32_t(e + 127);
            scale[a] = std::ldexp(1.0f, e);
        }
        n.origin_exp = glm::vec4(origin, glm::uintBitsToFloat(exps[0] | (exps[1] << 8) |
                                                              (exps[2] << 16) | (imask << 24)));
        uint32_t lo[3][2] = {}, hi[3][2] = {};
        for (size_t c = 0; c < slots.size(); ++c) {
            uint32_t s = uint32_t(slot_of[c]);
            for (int a = 0; a < 3; ++a) {
                float ql = std::floor((slots[c].box.min[a] - origin[a]) / scale[a]);
                float qh = std::ceil((slots[c].box.max[a] - origin[a]) / scale[a]);
                int qlo = std::clamp(int(ql), 0, 255);
                int qhi = std::clamp(int(qh), 0, 255);
                // Decoded exactly as the traversal does; widen until it contains the box.
                while (qlo > 0 && origin[a] + scale[a] * float(qlo) > slots[c].box.min[a])
                    --qlo;
                while (qhi < 255 && origin[a] + scale[a] * float(qhi) < slots[c].box.max[a])
                    ++qhi;
                set_byte(lo[a][0], lo[a][1], s, uint32_t(qlo));
                set_byte(hi[a][0], hi[a][1], s, uint32_t(qhi));
            }
        }
        n.q_lo_xy = glm::uvec4(lo[0][0], lo[0][1], lo[1][0], lo[1][1]);
        n.q_lo_z_hi_x = glm::uvec4(lo[2][0], lo[2][1], hi[0][0], hi[0][1]);
        n.q_hi_yz = glm::uvec4(hi[1][0], hi[1][1], hi[2][0], hi[2][1]);
    }

    void run() {
        out.layout = BvhLayout::bvh8q;
        out.primitives.reserve(prims.size());
        out.wide_nodes.emplace_back(); // the root
        if (prims.empty() || bvh.nodes.empty() || sub_count[0] == 0) {
            GpuWideNode& n = out.wide_nodes[0];
            n.origin_exp = glm::vec4(0.0f, 0.0f, 0.0f, glm::uintBitsToFloat(127u * 0x010101u));
            n.index = glm::uvec4(0u);
            return;
        }
        struct Item {
            uint32_t canonical;
            uint32_t wide;
            uint32_t depth;
        };
        // Depth first, so that a subtree's nodes and primitives lie close together in memory
        // (a node's children are still consecutive, as the format needs).
        std::vector<Item> stack{{0u, 0u, 0u}};
        std::vector<Item> children;
        while (!stack.empty()) {
            auto [k, wide, depth] = stack.back();
            stack.pop_back();
            out.depth = std::max(out.depth, depth);
            std::vector<Slot> slots = make_slots(k);
            Aabb box;
            for (const Slot& s : slots)
                box.grow(s.box);
            std::vector<int> slot_of = assign_slots(slots, box);
            std::vector<int> child_at(8, -1);
            for (size_t c = 0; c < slots.size(); ++c)
                child_at[slot_of[c]] = int(c);

            GpuWideNode n{};
            children.clear();
            uint32_t imask = 0, meta[2] = {0, 0};
            uint32_t child_base = uint32_t(out.wide_nodes.size());
            uint32_t prim_base = uint32_t(out.primitives.size());
            uint32_t inner_count = 0, prim_offset = 0;
            for (uint32_t s = 0; s < 8; ++s) {
                if (child_at[s] < 0) continue;
                const Slot& slot = slots[child_at[s]];
                uint32_t m;
                if (slot.inner) {
                    imask |= 1u << s;
                    m = 0x20u | (shader::WIDE_INNER_BIT + s);
                    children.push_back({slot.canonical, child_base + inner_count, depth + 1});
                    inner_count++;
                } else {
                    m = (((1u << slot.prim_count) - 1u) << 5) | prim_offset;
                    for (uint32_t i = 0; i < slot.prim_count; ++i)
                        out.primitives.push_back(prims[bvh.prim_order[slot.prim_begin + i]]);
                    prim_offset += slot.prim_count;
                }
                meta[s / 4] |= m << (8u * (s & 3u));
            }
            out.wide_nodes.resize(out.wide_nodes.size() + inner_count);
            stack.insert(stack.end(), children.rbegin(), children.rend());
            n.index = glm::uvec4(child_base, prim_base, meta[0], meta[1]);
            quantise(n, box, slots, slot_of, imask);
            out.wide_nodes[wide] = n;
        }
    }
};

} // namespace

GpuBvh make_gpu_bvh8q(const Bvh& bvh, const std::vector<GpuPrimitive>& prims) {
    Collapser c(bvh, prims);
    c.run();
    return std::move(c.out);
}

std::vector<glm::uvec4> bvh8q_texels(const GpuBvh& g) {
    static_assert(sizeof(GpuWideNode) == 5 * sizeof(glm::uvec4), "five texels a node");
    static_assert(sizeof(GpuPrimitive) == 3 * sizeof(glm::uvec4), "three texels a primitive");
    const size_t node_texels = 5 * g.wide_nodes.size();
    std::vector<glm::uvec4> texels(1 + node_texels + 3 * g.primitives.size());
    texels[0] = glm::uvec4(1u, uint32_t(1 + node_texels), 0u, 0u);
    if (!g.wide_nodes.empty())
        std::memcpy(&texels[1], g.wide_nodes.data(), node_texels * sizeof(glm::uvec4));
    if (!g.primitives.empty())
        std::memcpy(&texels[1 + node_texels], g.primitives.data(),
                    3 * g.primitives.size() * sizeof(glm::uvec4));
    return texels;
}

} // namespace lantern
