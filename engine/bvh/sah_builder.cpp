#include "bvh/bvh.h"

#include <algorithm>
#include <stdexcept>

namespace lantern {

namespace {

struct BuildTask {
    uint32_t node;
    uint32_t begin;
    uint32_t end;
    uint32_t depth;
};

struct Split {
    int axis = -1;
    uint32_t bin = 0; // primitives in bins [0, bin] go left
    float cost = 0.0f;
};

struct Builder {
    const std::vector<Aabb>& bounds;
    const BvhBuildOptions& options;
    std::vector<glm::vec3> centers;
    Bvh bvh;

    Builder(const std::vector<Aabb>& b, const BvhBuildOptions& o) : bounds(b), options(o) {
        centers.reserve(b.size());
        for (const Aabb& box : b) centers.push_back(box.center());
    }

    Aabb range_bounds(uint32_t begin, uint32_t end, Aabb& centroid_bounds) const {
        Aabb box;
        for (uint32_t i = begin; i < end; ++i) {
            box.grow(bounds[bvh.prim_order[i]]);
            centroid_bounds.grow(centers[bvh.prim_order[i]]);
        }
        return box;
    }

    uint32_t bin_of(float c, float lo, float scale) const {
        int b = int((c - lo) * scale);
        return uint32_t(std::clamp(b, 0, int(options.bin_count) - 1));
    }

    Split find_split(uint32_t begin, uint32_t end, const Aabb& centroid_bounds) const {
        Split best;
        best.cost = std::numeric_limits<float>::infinity();
        const uint32_t nb = options.bin_count;
        std::vector<Aabb> bin_box(nb);
        std::vector<uint32_t> bin_count(nb);
        std::vector<float> right_area(nb);
        std::vector<uint32_t> right_count(nb);
        for (int axis = 0; axis < 3; ++axis) {
            float lo = centroid_bounds.min[axis];
            float extent = centroid_bounds.max[axis] - lo;
            if (!(extent > 0.0f)) continue;
            float scale = float(nb) / extent;
            std::fill(bin_box.begin(), bin_box.end(), Aabb{});
            std::fill(bin_count.begin(), bin_count.end(), 0u);
            for (uint32_t i = begin; i < end; ++i) {
                uint32_t p = bvh.prim_order[i];
                uint32_t b = bin_of(centers[p][axis], lo, scale);
                bin_box[b].grow(bounds[p]);
                bin_count[b]++;
            }
            Aabb acc;
            uint32_t count = 0;
            for (uint32_t b = nb - 1; b > 0; --b) {
                acc.grow(bin_box[b]);
                count += bin_count[b];
                right_area[b] = acc.half_area();
                right_count[b] = count;
            }
            acc = Aabb{};
            count = 0;
            for (uint32_t b = 0; b + 1 < nb; ++b) {
                acc.grow(bin_box[b]);
                count += bin_count[b];
                if (count == 0 || right_count[b + 1] == 0) continue;
                float cost = acc.half_area() * float(count) +
                             right_area[b + 1] * float(right_count[b + 1]);
                if (cost < best.cost) {
                    best.cost = cost;
                    best.axis = axis;
                    best.bin = b;
                }
            }
        }
        return best;
    }

    void build() {
        const uint32_t n = uint32_t(bounds.size());
        bvh.prim_order.resize(n);
        for (uint32_t i = 0; i < n; ++i) bvh.prim_order[i] = i;
        bvh.nodes.reserve(n > 0 ? 2 * n : 1);
        bvh.nodes.emplace_back();
        std::vector<BuildTask> stack{{0, 0, n, 0}};
        while (!stack.empty()) {
            BuildTask task = stack.back();
            stack.pop_back();
            Aabb centroid_bounds;
            Aabb box = range_bounds(task.begin, task.end, centroid_bounds);
            BvhNode& node = bvh.nodes[task.node];
            node.bounds = box;
            node.first = task.begin;
            node.count = task.end - task.begin;
            bvh.depth = std::max(bvh.depth, task.depth);
            uint32_t count = task.end - task.begin;
            if (count <= 1 || task.depth >= options.max_depth) continue;

            Split split = find_split(task.begin, task.end, centroid_bounds);
            float leaf_cost = box.half_area() * float(count) * options.intersection_cost;
            float split_cost = box.half_area() * options.traversal_cost +
                               split.cost * options.intersection_cost;
            uint32_t mid;
            if (split.axis < 0) {
                // All centroids coincide: split in the middle of the range if too many.
                if (count <= options.max_leaf_size) continue;
                mid = task.begin + count / 2;
            } else {
                if (count <= options.max_leaf_size && leaf_cost <= split_cost) continue;
                float lo = centroid_bounds.min[split.axis];
                float scale = float(options.bin_count) /
                              (centroid_bounds.max[split.axis] - lo);
                auto it = std::partition(
                    bvh.prim_order.begin() + task.begin, bvh.prim_order.begin() + task.end,
                    [&](uint32_t p) {
                        return bin_of(centers[p][split.axis], lo, scale) <= split.bin;
                    });
                mid = uint32_t(it - bvh.prim_order.begin());
                if (mid == task.begin || mid == task.end) mid = task.begin + count / 2;
            }
            uint32_t left = uint32_t(bvh.nodes.size());
            bvh.nodes[task.node].first = left;
            bvh.nodes[task.node].count = 0;
            bvh.nodes.emplace_back();
            bvh.nodes.emplace_back();
            stack.push_back({left + 1, mid, task.end, task.depth + 1});
            stack.push_back({left, task.begin, mid, task.depth + 1});
        }
    }
};

} // namespace

Bvh build_bvh(const std::vector<Aabb>& prim_bounds, const BvhBuildOptions& options) {
    if (options.bin_count < 2) throw std::invalid_argument("BVH needs at least 2 bins");
    Builder builder(prim_bounds, options);
    builder.build();
    return std::move(builder.bvh);
}

double bvh_sah_cost(const Bvh& bvh, const BvhBuildOptions& options) {
    if (bvh.nodes.empty()) return 0.0;
    double root_area = bvh.nodes[0].bounds.half_area();
    if (!(root_area > 0.0)) return 0.0;
    double cost = 0.0;
    for (const BvhNode& node : bvh.nodes) {
        double a = node.bounds.half_area() / root_area;
        cost += node.is_leaf() ? a * node.count * options.intersection_cost
                               : a * options.traversal_cost;
    }
    return cost;
}

} // namespace lantern
