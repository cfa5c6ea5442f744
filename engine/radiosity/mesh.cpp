#include "radiosity/mesh.h"

#include "core/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_map>

namespace lantern::radiosity {

namespace {

// Smooth surfaces join triangles whose normals differ by less than this (cos 20°): a room's
// corners stay apart, a slightly warped quad does not.
constexpr float kCreaseCos = 0.9397f;
// Above this many triangles every side is kept rather than testing all pairs.
constexpr size_t kSideTestLimit = 4096;

glm::vec3 midpoint(glm::vec3 a, glm::vec3 b) {
    return (a + b) * 0.5f;
} // symmetric: exact

// A position on a grid of `quantum`, tagged (surface, side), as a hash key.
struct PosKey {
    int64_t x, y, z;
    uint32_t tag;
    bool operator==(const PosKey& o) const {
        return x == o.x && y == o.y && z == o.z && tag == o.tag;
    }
};

struct PosKeyHash {
    size_t operator()(const PosKey& k) const {
        uint64_t h = uint64_t(k.x) * 0x9E3779B97F4A7C15ull;
        h ^= uint64_t(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
        h ^= uint64_t(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
        h ^= uint64_t(k.tag) * 0x27D4EB2F165667C5ull + (h << 6) + (h >> 2);
        return size_t(h);
    }
};

PosKey key_of(glm::vec3 p, float quantum, uint32_t tag) {
    return {int64_t(std::llround(double(p.x) / quantum)),
            int64_t(std::llround(double(p.y) / quantum)),
            int64_t(std::llround(double(p.z) / quantum)), tag};
}

struct UnionFind {
    std::vector<uint32_t> parent;
    explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
    uint32_t find(uint32_t a) {
        while (parent[a] != a)
            a = parent[a] = parent[parent[a]];
        return a;
    }
    void unite(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
};

float longest_edge(const glm::vec3 v[3]) {
    return std::max({glm::length(v[1] - v[0]), glm::length(v[2] - v[1]), glm::length(v[0] - v[2])});
}

// Children in the order shared/integrators/patch_lookup.h descends: corner 0, corner 1, corner 2, centre.
void split_node(PatchMesh& mesh, uint32_t index) {
    PatchNode parent = mesh.nodes[index];
    glm::vec3 m01 = midpoint(parent.v[0], parent.v[1]);
    glm::vec3 m12 = midpoint(parent.v[1], parent.v[2]);
    glm::vec3 m20 = midpoint(parent.v[2], parent.v[0]);
    const glm::vec3 corners[4][3] = {
        {parent.v[0], m01, m20}, {m01, parent.v[1], m12}, {m20, m12, parent.v[2]}, {m12, m20, m01}};
    uint32_t first = uint32_t(mesh.nodes.size());
    for (int c = 0; c < 4; ++c) {
        PatchNode child;
        for (int k = 0; k < 3; ++k)
            child.v[k] = corners[c][k];
        child.root = parent.root;
        child.level = parent.level + 1;
        child.parent = index;
        mesh.nodes.push_back(child);
    }
    mesh.nodes[index].child = first;
}

bool is_leaf(const PatchNode& n) {
    return n.child == kInvalid;
}

// Splits leaves while a neighbour on the same surface is two or more levels finer: such a
// neighbour has a vertex at a quarter point of the leaf's edge.
void balance(PatchMesh& mesh) {
    for (;;) {
        std::unordered_map<PosKey, uint32_t, PosKeyHash> corners;
        for (const PatchNode& n : mesh.nodes) {
            if (!is_leaf(n)) continue;
            uint32_t surface = mesh.roots[n.root].surface;
            for (const glm::vec3& v : n.v)
                corners.emplace(key_of(v, mesh.quantum, surface), 0u);
        }
        std::vector<uint32_t> split;
        for (uint32_t i = 0; i < mesh.nodes.size(); ++i) {
            const PatchNode& n = mesh.nodes[i];
            if (!is_leaf(n) || n.level >= kMaxLevel) continue;
            uint32_t surface = mesh.roots[n.root].surface;
            bool finer = false;
            for (int k = 0; k < 3 && !finer; ++k) {
                glm::vec3 a = n.v[k], b = n.v[(k + 1) % 3];
                // An edge shorter than the quantum has its quarter points on its corners:
                // it would ask for splits down to kMaxLevel (4^16 nodes from one sliver).
                if (key_of(a, mesh.quantum, surface) == key_of(b, mesh.quantum, surface)) continue;
                glm::vec3 m = midpoint(a, b);
                finer = corners.count(key_of(midpoint(a, m), mesh.quantum, surface)) ||
                        corners.count(key_of(midpoint(m, b), mesh.quantum, surface));
            }
            if (finer) split.push_back(i);
        }
        if (split.empty()) return;
        for (uint32_t i : split)
            split_node(mesh, i);
    }
}

// Numbers the elements of every leaf side its surface keeps, in node order.
void assign_elements(PatchMesh& mesh, const Scene& scene) {
    mesh.elements.clear();
    for (uint32_t i = 0; i < mesh.nodes.size(); ++i) {
        PatchNode& n = mesh.nodes[i];
        n.element[0] = n.element[1] = kInvalid;
        if (!is_leaf(n)) continue;
        const PatchRoot& root = mesh.roots[n.root];
        const Surface& surface = mesh.surfaces[root.surface];
        const Material& material = scene.materials[surface.material];
        float area = 0.5f * glm::length(glm::cross(n.v[1] - n.v[0], n.v[2] - n.v[0]));
        for (uint32_t side = 0; side < 2; ++side) {
            if (!surface.side[side]) continue;
            Element e;
            e.node = i;
            e.side = side;
            e.area = area;
            e.normal = side == 0 ? root.normal : -root.normal;
            e.reflectance = material.albedo;
            e.emission = (side == 0 || material.two_sided) ? material.emission : glm::vec3(0.0f);
            n.element[side] = uint32_t(mesh.elements.size());
            mesh.elements.push_back(e);
        }
    }
}

void check_budget(const PatchMesh& mesh, const RadiositySettings& settings) {
    if (mesh.elements.size() <= settings.max_patches) return;
    throw InputError("radiosity: patch_size " + std::to_string(mesh.patch_size) + " gives " +
                     std::to_string(mesh.elements.size()) + " patches, more than max_patches (" +
                     std::to_string(settings.max_patches) +
                     "): raise patch_size or max_patches in the integrator object");
}

// Smooth surfaces: triangles joined across shared edges (welded positions) when their
// materials match and their normals agree within the crease angle.
void find_surfaces(PatchMesh& mesh, const FlatScene& flat) {
    std::unordered_map<PosKey, uint32_t, PosKeyHash> welded;
    std::vector<uint32_t> ids(mesh.roots.size() * 3);
    for (size_t r = 0; r < mesh.roots.size(); ++r) {
        const shader::GpuPrimitive& p = flat.primitives[mesh.roots[r].prim];
        const glm::vec4* v[3] = {&p.p0, &p.p1, &p.p2};
        for (int k = 0; k < 3; ++k) {
            auto it =
                welded.emplace(key_of(glm::vec3(*v[k]), mesh.quantum, 0u), uint32_t(welded.size()));
            ids[3 * r + k] = it.first->second;
        }
    }
    std::unordered_map<uint64_t, std::vector<uint32_t>> edges;
    for (size_t r = 0; r < mesh.roots.size(); ++r)
        for (int k = 0; k < 3; ++k) {
            uint64_t a = ids[3 * r + k], b = ids[3 * r + (k + 1) % 3];
            edges[std::min(a, b) << 32 | std::max(a, b)].push_back(uint32_t(r));
        }
    UnionFind uf(mesh.roots.size());
    for (const auto& [edge, tris] : edges)
        for (size_t i = 0; i < tris.size(); ++i)
            for (size_t j = i + 1; j < tris.size(); ++j) {
                const PatchRoot& a = mesh.roots[tris[i]];
                const PatchRoot& b = mesh.roots[tris[j]];
                uint32_t ma = shader::prim_material(flat.primitives[a.prim]);
                uint32_t mb = shader::prim_material(flat.primitives[b.prim]);
                if (ma == mb && glm::dot(a.normal, b.normal) >= kCreaseCos)
                    uf.unite(tris[i], tris[j]);
            }
    std::unordered_map<uint32_t, uint32_t> surface_of_set;
    for (size_t r = 0; r < mesh.roots.size(); ++r) {
        auto it = surface_of_set.emplace(uf.find(uint32_t(r)), uint32_t(mesh.surfaces.size()));
        if (it.second) {
            Surface s;
            s.material = shader::prim_material(flat.primitives[mesh.roots[r].prim]);
            mesh.surfaces.push_back(s);
        }
        mesh.roots[r].surface = it.first->second;
    }
}

// A side carries elements if some scene triangle has a corner in front of it: the outsides
// of a closed room see nothing and are dropped.
void choose_sides(PatchMesh& mesh, const Scene& scene, const FlatScene& flat) {
    bool keep_all = scene.background != glm::vec3(0.0f) || mesh.roots.size() > kSideTestLimit;
    for (Surface& s : mesh.surfaces)
        s.side[0] = s.side[1] = keep_all;
    if (keep_all) return;
    float eps = mesh.quantum * 10.0f;
    for (size_t r = 0; r < mesh.roots.size(); ++r) {
        const PatchRoot& root = mesh.roots[r];
        glm::vec3 origin(flat.primitives[root.prim].p0);
        Surface& surface = mesh.surfaces[root.surface];
        for (size_t q = 0; q < mesh.roots.size() && !(surface.side[0] && surface.side[1]); ++q) {
            if (q == r) continue;
            const shader::GpuPrimitive& p = flat.primitives[mesh.roots[q].prim];
            for (const glm::vec4* v : {&p.p0, &p.p1, &p.p2}) {
                float d = glm::dot(root.normal, glm::vec3(*v) - origin);
                if (d > eps) surface.side[0] = true;
                if (d < -eps) surface.side[1] = true;
            }
        }
    }
}

} // namespace

uint32_t PatchMesh::leaf_count() const {
    uint32_t n = 0;
    for (const PatchNode& node : nodes)
        n += is_leaf(node);
    return n;
}

PatchMesh build_patch_mesh(const Scene& scene, const FlatScene& flat,
                           const RadiositySettings& settings) {
    PatchMesh mesh;
    mesh.root_node_of_prim.assign(flat.primitives.size(), kInvalid);
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    float magnitude = 1.0f;
    for (uint32_t t = 0; t < flat.triangle_count; ++t) {
        const shader::GpuPrimitive& p = flat.primitives[t];
        glm::vec3 v[3] = {glm::vec3(p.p0), glm::vec3(p.p1), glm::vec3(p.p2)};
        for (const glm::vec3& x : v) {
            lo = glm::min(lo, x);
            hi = glm::max(hi, x);
            magnitude = std::max({magnitude, std::abs(x.x), std::abs(x.y), std::abs(x.z)});
        }
        glm::vec3 n = glm::cross(v[1] - v[0], v[2] - v[0]);
        float len = glm::length(n);
        if (!(len > 0.0f) || !std::isfinite(len)) continue; // degenerate: nothing to light
        PatchRoot root;
        root.prim = t;
        root.normal = n / len;
        mesh.roots.push_back(root);
    }
    if (mesh.roots.empty())
        throw InputError(scene.source, "integrator", 0, 0,
                         "radiosity needs triangles (quads, triangles or meshes) to put patches "
                         "on; this scene has none");
    mesh.quantum = magnitude * 1e-6f;
    mesh.patch_size =
        settings.patch_size > 0.0f ? settings.patch_size : glm::length(hi - lo) / 8.0f;
    if (!(mesh.patch_size > 0.0f)) mesh.patch_size = 1.0f;

    find_surfaces(mesh, flat);
    choose_sides(mesh, scene, flat);

    // Leaves of level L have edges 2^-L as long as the root's. The count is checked before
    // anything is allocated.
    std::vector<uint32_t> levels(mesh.roots.size());
    double expected = 0.0;
    for (uint32_t r = 0; r < mesh.roots.size(); ++r) {
        const shader::GpuPrimitive& p = flat.primitives[mesh.roots[r].prim];
        glm::vec3 v[3] = {glm::vec3(p.p0), glm::vec3(p.p1), glm::vec3(p.p2)};
        float edge = longest_edge(v);
        uint32_t level = 0;
        while (level < kMaxLevel && edge / float(1u << level) > mesh.patch_size)
            ++level;
        levels[r] = level;
        const Surface& s = mesh.surfaces[mesh.roots[r].surface];
        expected += std::pow(4.0, double(level)) * (int(s.side[0]) + int(s.side[1]));
    }
    if (expected > double(settings.max_patches))
        throw InputError("radiosity: patch_size " + std::to_string(mesh.patch_size) + " gives " +
                         std::to_string(uint64_t(expected)) + " patches, more than max_patches (" +
                         std::to_string(settings.max_patches) +
                         "): raise patch_size or max_patches in the integrator object");
    for (uint32_t r = 0; r < mesh.roots.size(); ++r) {
        const shader::GpuPrimitive& p = flat.primitives[mesh.roots[r].prim];
        PatchNode node;
        node.v[0] = glm::vec3(p.p0);
        node.v[1] = glm::vec3(p.p1);
        node.v[2] = glm::vec3(p.p2);
        node.root = r;
        mesh.roots[r].node = uint32_t(mesh.nodes.size());
        mesh.root_node_of_prim[mesh.roots[r].prim] = uint32_t(mesh.nodes.size());
        mesh.nodes.push_back(node);
        std::vector<uint32_t> frontier{mesh.roots[r].node};
        for (uint32_t l = 0; l < levels[r]; ++l) {
            std::vector<uint32_t> next;
            for (uint32_t i : frontier) {
                split_node(mesh, i);
                for (uint32_t c = 0; c < 4; ++c)
                    next.push_back(mesh.nodes[i].child + c);
            }
            frontier.swap(next);
        }
    }
    balance(mesh);
    assign_elements(mesh, scene);
    check_budget(mesh, settings);
    return mesh;
}

std::vector<uint32_t> split_leaves(PatchMesh& mesh, const Scene& scene,
                                   const std::vector<uint32_t>& leaves) {
    // Old element ids stay on the old leaves' nodes until the new numbering is made.
    std::vector<std::array<uint32_t, 2>> old(mesh.nodes.size());
    for (size_t i = 0; i < mesh.nodes.size(); ++i)
        old[i] = {mesh.nodes[i].element[0], mesh.nodes[i].element[1]};
    for (uint32_t i : leaves)
        if (is_leaf(mesh.nodes[i]) && mesh.nodes[i].level < kMaxLevel) split_node(mesh, i);
    balance(mesh);
    assign_elements(mesh, scene);
    std::vector<uint32_t> origin(mesh.elements.size(), kInvalid);
    for (size_t e = 0; e < mesh.elements.size(); ++e) {
        uint32_t node = mesh.elements[e].node;
        while (node >= old.size() || (old[node][mesh.elements[e].side] == kInvalid &&
                                      mesh.nodes[node].parent != kInvalid))
            node = mesh.nodes[node].parent;
        if (node < old.size()) origin[e] = old[node][mesh.elements[e].side];
    }
    return origin;
}

std::vector<shader::GpuElement> gpu_elements(const PatchMesh& mesh) {
    std::vector<shader::GpuElement> out;
    out.reserve(mesh.elements.size());
    for (const Element& e : mesh.elements) {
        const PatchNode& n = mesh.nodes[e.node];
        shader::GpuElement g;
        g.p0 = glm::vec4(n.v[0], e.area);
        g.p1 = glm::vec4(n.v[1], 0.0f);
        g.p2 = glm::vec4(n.v[2], 0.0f);
        g.normal = glm::vec4(e.normal, float(e.side));
        out.push_back(g);
    }
    return out;
}

std::vector<shader::GpuPatchNode> gpu_patch_nodes(const PatchMesh& mesh) {
    std::vector<shader::GpuPatchNode> out;
    out.reserve(mesh.nodes.size());
    for (const PatchNode& n : mesh.nodes) {
        shader::GpuPatchNode g;
        g.child = n.child;
        g.element_front = n.element[0];
        g.element_back = n.element[1];
        g.pad0 = 0;
        out.push_back(g);
    }
    return out;
}

Shading make_shading(const PatchMesh& mesh, const std::vector<glm::vec3>& element_radiance) {
    std::unordered_map<PosKey, uint32_t, PosKeyHash> vertices;
    std::vector<glm::dvec4> sums; // rgb · area, area
    Shading shading;
    shading.elements.resize(mesh.elements.size());
    auto tag = [&](const Element& e) { return mesh.surface_of(e) * 2 + e.side; };
    for (size_t i = 0; i < mesh.elements.size(); ++i) {
        const Element& e = mesh.elements[i];
        const PatchNode& n = mesh.nodes[e.node];
        uint32_t corner[3];
        for (int k = 0; k < 3; ++k) {
            auto it = vertices.emplace(key_of(n.v[k], mesh.quantum, tag(e)), uint32_t(sums.size()));
            if (it.second) sums.emplace_back(0.0);
            corner[k] = it.first->second;
            sums[corner[k]] += glm::dvec4(glm::dvec3(element_radiance[i]) * double(e.area), e.area);
        }
        shader::GpuElementShading& s = shading.elements[i];
        s.corner0 = corner[0];
        s.corner1 = corner[1];
        s.corner2 = corner[2];
        s.pad0 = s.pad1 = 0;
    }
    for (size_t i = 0; i < mesh.elements.size(); ++i) {
        const Element& e = mesh.elements[i];
        const PatchNode& n = mesh.nodes[e.node];
        uint32_t mid[3];
        for (int k = 0; k < 3; ++k) {
            auto it =
                vertices.find(key_of(midpoint(n.v[k], n.v[(k + 1) % 3]), mesh.quantum, tag(e)));
            mid[k] = it == vertices.end() ? kInvalid : it->second;
        }
        shading.elements[i].mid01 = mid[0];
        shading.elements[i].mid12 = mid[1];
        shading.elements[i].mid20 = mid[2];
    }
    shading.vertex_radiance.reserve(sums.size());
    for (const glm::dvec4& s : sums)
        shading.vertex_radiance.push_back(s.w > 0.0 ? glm::vec4(glm::dvec3(s) / s.w, 1.0f)
                                                    : glm::vec4(0.0f));
    return shading;
}

} // namespace lantern::radiosity
