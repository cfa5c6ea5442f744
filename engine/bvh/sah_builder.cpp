// Binned SAH builder (Wald, "On fast construction of SAH-based bounding volume hierarchies",
// 2007) on all cores: subtrees are tbb tasks, and the ranges near the root, where there is
// little task parallelism yet, are binned in parallel chunks. Nodes are allocated from an
// atomic counter while building and renumbered afterwards, so the tree is the same for any
// number of threads.
#include "bvh/bvh.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <stdexcept>

namespace lantern {

namespace {

constexpr uint32_t kMaxBins = 64;
constexpr uint32_t kTaskThreshold = 4096; // smaller ranges build on one thread
constexpr uint32_t kParallelBinThreshold = 1u << 16;

struct Bins {
    std::array<std::array<Aabb, kMaxBins>, 3> box;
    std::array<std::array<uint32_t, kMaxBins>, 3> count{};

    void merge(const Bins& o, uint32_t n) {
        for (int a = 0; a < 3; ++a)
            for (uint32_t b = 0; b < n; ++b) {
                box[a][b].grow(o.box[a][b]);
                count[a][b] += o.count[a][b];
            }
    }
};

struct RangeInfo {
    Aabb box;
    Aabb centroids;
    void merge(const RangeInfo& o) {
        box.grow(o.box);
        centroids.grow(o.centroids);
    }
};

struct Split {
    int axis = -1;
    uint32_t bin = 0; // primitives in bins [0, bin] go left
    float cost = std::numeric_limits<float>::infinity();
};

struct Builder {
    const std::vector<Aabb>& bounds;
    const BvhBuildOptions& options;
    std::vector<glm::vec3> centers;
    std::vector<uint32_t> order;
    std::vector<BvhNode> nodes;
    std::atomic<uint32_t> node_count{1};
    std::atomic<uint32_t> max_depth{0};

    Builder(const std::vector<Aabb>& b, const BvhBuildOptions& o) : bounds(b), options(o) {
        centers.resize(b.size());
        order.resize(b.size());
        for (size_t i = 0; i < b.size(); ++i) {
            centers[i] = b[i].center();
            order[i] = uint32_t(i);
        }
        nodes.resize(b.empty() ? 1 : 2 * b.size() - 1);
    }

    bool parallel(uint32_t count, uint32_t threshold) const {
        return options.parallel && count >= threshold;
    }

    RangeInfo range_info(uint32_t begin, uint32_t end) const {
        auto scan = [&](uint32_t b, uint32_t e) {
            RangeInfo info;
            for (uint32_t i = b; i < e; ++i) {
                info.box.grow(bounds[order[i]]);
                info.centroids.grow(centers[order[i]]);
            }
            return info;
        };
        if (!parallel(end - begin, kParallelBinThreshold)) return scan(begin, end);
        return tbb::parallel_reduce(
            tbb::blocked_range<uint32_t>(begin, end, 8192), RangeInfo{},
            [&](const tbb::blocked_range<uint32_t>& r, RangeInfo acc) {
                acc.merge(scan(r.begin(), r.end()));
                return acc;
            },
            [](RangeInfo a, const RangeInfo& b) {
                a.merge(b);
                return a;
            });
    }

    // The bin of a centroid coordinate; the same expression is used when partitioning.
    uint32_t bin_of(float c, float lo, float scale) const {
        int b = int((c - lo) * scale);
        return uint32_t(std::clamp(b, 0, int(options.bin_count) - 1));
    }

    Bins bin_range(uint32_t begin, uint32_t end, const Aabb& cb) const {
        const uint32_t nb = options.bin_count;
        auto scan = [&](uint32_t b, uint32_t e) {
            Bins bins;
            for (int a = 0; a < 3; ++a) {
                float lo = cb.min[a];
                float extent = cb.max[a] - lo;
                if (!(extent > 0.0f)) continue;
                float scale = float(nb) / extent;
                for (uint32_t i = b; i < e; ++i) {
                    uint32_t p = order[i];
                    uint32_t k = bin_of(centers[p][a], lo, scale);
                    bins.box[a][k].grow(bounds[p]);
                    bins.count[a][k]++;
                }
            }
            return bins;
        };
        if (!parallel(end - begin, kParallelBinThreshold)) return scan(begin, end);
        return tbb::parallel_reduce(
            tbb::blocked_range<uint32_t>(begin, end, 16384), Bins{},
            [&](const tbb::blocked_range<uint32_t>& r, Bins acc) {
                acc.merge(scan(r.begin(), r.end()), nb);
                return acc;
            },
            [nb](Bins a, const Bins& b) {
                a.merge(b, nb);
                return a;
            });
    }

    Split find_split(const Bins& bins, const Aabb& cb) const {
        const uint32_t nb = options.bin_count;
        Split best;
        std::array<float, kMaxBins> right_area{};
        std::array<uint32_t, kMaxBins> right_count{};
        for (int axis = 0; axis < 3; ++axis) {
            if (!(cb.max[axis] - cb.min[axis] > 0.0f)) continue;
            Aabb acc;
            uint32_t count = 0;
            for (uint32_t b = nb - 1; b > 0; --b) {
                acc.grow(bins.box[axis][b]);
                count += bins.count[axis][b];
                right_area[b] = acc.half_area();
                right_count[b] = count;
            }
            acc = Aabb{};
            count = 0;
            for (uint32_t b = 0; b + 1 < nb; ++b) {
                acc.grow(bins.box[axis][b]);
                count += bins.count[axis][b];
                if (count == 0 || right_count[b + 1] == 0) continue;
                float cost =
                    acc.half_area() * float(count) + right_area[b + 1] * float(right_count[b + 1]);
                if (cost < best.cost) {
                    best.cost = cost;
                    best.axis = axis;
                    best.bin = b;
                }
            }
        }
        return best;
    }

    void build(uint32_t node_index, uint32_t begin, uint32_t end, uint32_t depth) {
        RangeInfo info = range_info(begin, end);
        uint32_t count = end - begin;
        BvhNode& node = nodes[node_index];
        node.bounds = info.box;
        node.first = begin;
        node.count = count;
        uint32_t seen = max_depth.load(std::memory_order_relaxed);
        while (depth > seen && !max_depth.compare_exchange_weak(seen, depth)) {
        }
        if (count <= 1 || depth >= options.max_depth) return;

        const Aabb& cb = info.centroids;
        Split split = find_split(bin_range(begin, end, cb), cb);
        float leaf_cost = info.box.half_area() * float(count) * options.intersection_cost;
        float split_cost =
            info.box.half_area() * options.traversal_cost + split.cost * options.intersection_cost;
        uint32_t mid;
        if (split.axis < 0) {
            // All centroids coincide: split in the middle of the range if too many.
            if (count <= options.max_leaf_size) return;
            mid = begin + count / 2;
        } else {
            if (count <= options.max_leaf_size && leaf_cost <= split_cost) return;
            float lo = cb.min[split.axis];
            float scale = float(options.bin_count) / (cb.max[split.axis] - lo);
            auto it = std::partition(order.begin() + begin, order.begin() + end, [&](uint32_t p) {
                return bin_of(centers[p][split.axis], lo, scale) <= split.bin;
            });
            mid = uint32_t(it - order.begin());
            if (mid == begin || mid == end) mid = begin + count / 2;
        }
        uint32_t left = node_count.fetch_add(2);
        node.first = left;
        node.count = 0;
        if (parallel(count, kTaskThreshold)) {
            tbb::parallel_invoke([&] { build(left, begin, mid, depth + 1); },
                                 [&] { build(left + 1, mid, end, depth + 1); });
        } else {
            build(left, begin, mid, depth + 1);
            build(left + 1, mid, end, depth + 1);
        }
    }

    // Renumbers the nodes in the order a sequential depth-first build allocates them, which
    // does not depend on how the tasks were scheduled.
    std::vector<BvhNode> renumbered() const {
        std::vector<BvhNode> out;
        out.reserve(node_count.load());
        out.push_back(nodes[0]);
        std::vector<std::pair<uint32_t, uint32_t>> stack{{0u, 0u}}; // (old index, new index)
        while (!stack.empty()) {
            auto [old_index, new_index] = stack.back();
            stack.pop_back();
            const BvhNode& n = nodes[old_index];
            if (n.is_leaf()) continue;
            uint32_t left = uint32_t(out.size());
            out[new_index].first = left;
            out.push_back(nodes[n.first]);
            out.push_back(nodes[n.first + 1]);
            stack.push_back({n.first + 1, left + 1});
            stack.push_back({n.first, left});
        }
        return out;
    }
};

} // namespace

Bvh build_bvh(const std::vector<Aabb>& prim_bounds, const BvhBuildOptions& options) {
    if (options.bin_count < 2 || options.bin_count > kMaxBins)
        throw std::invalid_argument("BVH bin count must be in [2, 64]");
    Builder builder(prim_bounds, options);
    Bvh bvh;
    if (prim_bounds.empty()) {
        bvh.nodes.emplace_back();
        return bvh;
    }
    builder.build(0, 0, uint32_t(prim_bounds.size()), 0);
    bvh.nodes = builder.renumbered();
    bvh.prim_order = std::move(builder.order);
    bvh.depth = builder.max_depth.load();
    return bvh;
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

size_t bvh_leaf_count(const Bvh& bvh) {
    size_t n = 0;
    for (const BvhNode& node : bvh.nodes)
        n += node.is_leaf() && !node.bounds.empty();
    return n;
}

} // namespace lantern
