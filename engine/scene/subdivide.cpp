#include "scene/subdivide.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <unordered_map>

namespace lantern {

namespace {

struct Topology {
    std::vector<glm::dvec3> positions; // welded
    std::vector<uint32_t> indices;     // three per triangle, into positions
};

// Welds vertices with identical coordinates; returns the welded index of every input vertex.
std::vector<uint32_t> weld(const std::vector<glm::vec3>& positions, Topology& topo) {
    struct Key {
        uint32_t x, y, z;
        bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
    };
    struct Hash {
        size_t operator()(const Key& k) const {
            uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
            h ^= (h >> 29) ^ (k.y * 0xBF58476D1CE4E5B9ull);
            h ^= (h >> 31) ^ (k.z * 0x94D049BB133111EBull);
            return size_t(h ^ (h >> 32));
        }
    };
    auto bits = [](float f) {
        if (f == 0.0f) f = 0.0f; // -0 and +0 weld
        uint32_t u;
        std::memcpy(&u, &f, 4);
        return u;
    };
    std::unordered_map<Key, uint32_t, Hash> map;
    map.reserve(positions.size());
    std::vector<uint32_t> remap(positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
        const glm::vec3& p = positions[i];
        auto [it, inserted] =
            map.emplace(Key{bits(p.x), bits(p.y), bits(p.z)}, uint32_t(topo.positions.size()));
        if (inserted) topo.positions.push_back(glm::dvec3(p));
        remap[i] = it->second;
    }
    return remap;
}

double loop_beta(uint32_t n) {
    const double pi = 3.14159265358979323846;
    double c = 0.375 + 0.25 * std::cos(2.0 * pi / double(n));
    return (0.625 - c * c) / double(n);
}

// One level on welded topology. Output triangle 4t + k (k: corner a, b, c, centre) of
// triangle t = (a, b, c) is (a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca).
Topology subdivide_once(const Topology& in) {
    const size_t nv = in.positions.size();
    const size_t nf = in.indices.size() / 3;

    // Edges by sorting (min, max) keys of every triangle side.
    struct Side {
        uint64_t key;
        uint32_t face;
        uint32_t corner; // side from corner k to corner k+1
    };
    std::vector<Side> sides(3 * nf);
    for (size_t f = 0; f < nf; ++f)
        for (uint32_t k = 0; k < 3; ++k) {
            uint32_t a = in.indices[3 * f + k], b = in.indices[3 * f + (k + 1) % 3];
            uint64_t key = (uint64_t(std::min(a, b)) << 32) | std::max(a, b);
            sides[3 * f + k] = {key, uint32_t(f), k};
        }
    std::vector<Side> sorted = sides;
    std::sort(sorted.begin(), sorted.end(), [](const Side& x, const Side& y) {
        return x.key < y.key || (x.key == y.key && x.face < y.face);
    });

    Topology out;
    out.positions.resize(nv);
    std::vector<uint32_t> side_vertex(3 * nf); // odd vertex of each triangle side
    std::vector<glm::dvec3> neighbour_sum(nv, glm::dvec3(0.0));
    std::vector<uint32_t> valence(nv, 0);
    std::vector<glm::dvec3> boundary_sum(nv, glm::dvec3(0.0));
    std::vector<uint32_t> boundary_edges(nv, 0);

    for (size_t i = 0; i < sorted.size();) {
        size_t j = i;
        while (j < sorted.size() && sorted[j].key == sorted[i].key)
            ++j;
        uint32_t a = uint32_t(sorted[i].key >> 32), b = uint32_t(sorted[i].key & 0xffffffffu);
        const glm::dvec3& pa = in.positions[a];
        const glm::dvec3& pb = in.positions[b];
        glm::dvec3 odd;
        if (j - i == 2) {
            auto opposite = [&](const Side& s) {
                return in.indices[3 * s.face + (s.corner + 2) % 3];
            };
            const glm::dvec3& pc = in.positions[opposite(sorted[i])];
            const glm::dvec3& pd = in.positions[opposite(sorted[i + 1])];
            odd = 0.375 * (pa + pb) + 0.125 * (pc + pd);
        } else {
            odd = 0.5 * (pa + pb);
            boundary_sum[a] += pb;
            boundary_sum[b] += pa;
            boundary_edges[a]++;
            boundary_edges[b]++;
        }
        neighbour_sum[a] += pb;
        neighbour_sum[b] += pa;
        valence[a]++;
        valence[b]++;
        uint32_t index = uint32_t(out.positions.size());
        out.positions.push_back(odd);
        for (size_t k = i; k < j; ++k)
            side_vertex[3 * sorted[k].face + sorted[k].corner] = index;
        i = j;
    }

    for (size_t v = 0; v < nv; ++v) {
        const glm::dvec3& p = in.positions[v];
        if (boundary_edges[v] == 0 && valence[v] >= 3) {
            double beta = loop_beta(valence[v]);
            out.positions[v] = (1.0 - double(valence[v]) * beta) * p + beta * neighbour_sum[v];
        } else if (boundary_edges[v] == 2) {
            out.positions[v] = 0.75 * p + 0.125 * boundary_sum[v];
        } else {
            out.positions[v] = p; // corner, non-manifold, isolated or degenerate
        }
    }

    out.indices.resize(12 * nf);
    for (size_t f = 0; f < nf; ++f) {
        uint32_t a = in.indices[3 * f], b = in.indices[3 * f + 1], c = in.indices[3 * f + 2];
        uint32_t ab = side_vertex[3 * f], bc = side_vertex[3 * f + 1], ca = side_vertex[3 * f + 2];
        const uint32_t tris[12] = {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca};
        std::copy(tris, tris + 12, out.indices.begin() + 12 * f);
    }
    return out;
}

// Barycentric weights (of the parent's corners a, b, c) of the corners of child k of one
// split, as in subdivide_once.
const glm::dvec3 kChildCorners[4][3] = {
    {{1, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}},
    {{0.5, 0.5, 0}, {0, 1, 0}, {0, 0.5, 0.5}},
    {{0.5, 0, 0.5}, {0, 0.5, 0.5}, {0, 0, 1}},
    {{0.5, 0.5, 0}, {0, 0.5, 0.5}, {0.5, 0, 0.5}},
};

} // namespace

TriangleMesh loop_subdivide(const TriangleMesh& mesh, uint32_t levels) {
    if (mesh.indices.size() % 3 != 0)
        throw std::invalid_argument("loop_subdivide: index count is not a multiple of 3");
    Topology topo;
    std::vector<uint32_t> remap = weld(mesh.positions, topo);
    topo.indices.resize(mesh.indices.size());
    for (size_t i = 0; i < mesh.indices.size(); ++i)
        topo.indices[i] = remap.at(mesh.indices[i]);
    for (uint32_t l = 0; l < levels; ++l)
        topo = subdivide_once(topo);

    const size_t nf_in = mesh.triangle_count();
    const size_t per = size_t(1) << (2 * levels); // output triangles per input triangle
    TriangleMesh out;
    out.name = mesh.name;
    out.material = mesh.material;
    if (!mesh.triangle_materials.empty()) {
        out.triangle_materials.resize(nf_in * per);
        for (size_t t = 0; t < nf_in; ++t)
            std::fill_n(out.triangle_materials.begin() + t * per, per, mesh.triangle_materials[t]);
    }
    const bool uvs = mesh.uvs.size() == mesh.positions.size();
    const bool uvs1 = mesh.uvs1.size() == mesh.positions.size();
    const bool colors = mesh.colors.size() == mesh.positions.size();
    if (!uvs && !uvs1 && !colors) {
        out.positions.reserve(topo.positions.size());
        for (const glm::dvec3& p : topo.positions)
            out.positions.push_back(glm::vec3(p));
        out.indices = std::move(topo.indices);
        return out;
    }
    // Texture coordinates (and vertex colours): follow each output triangle's corners back
    // through the splits as barycentric weights within its input triangle.
    out.positions.reserve(3 * nf_in * per);
    out.uvs.reserve(uvs ? 3 * nf_in * per : 0);
    out.indices.reserve(3 * nf_in * per);
    for (size_t t = 0; t < nf_in * per; ++t) {
        glm::dvec3 w[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        for (uint32_t l = levels; l-- > 0;) {
            uint32_t child = uint32_t((t >> (2 * l)) & 3u);
            glm::dvec3 nw[3];
            for (int k = 0; k < 3; ++k) {
                const glm::dvec3& c = kChildCorners[child][k];
                nw[k] = c.x * w[0] + c.y * w[1] + c.z * w[2];
            }
            std::copy(nw, nw + 3, w);
        }
        const uint32_t* corner = &mesh.indices[3 * (t / per)];
        auto blend = [&](const auto& values, int k) {
            using T = std::decay_t<decltype(values[0])>;
            return T(float(w[k].x) * values[corner[0]] + float(w[k].y) * values[corner[1]] +
                     float(w[k].z) * values[corner[2]]);
        };
        for (int k = 0; k < 3; ++k) {
            out.indices.push_back(uint32_t(out.positions.size()));
            out.positions.push_back(glm::vec3(topo.positions[topo.indices[3 * t + k]]));
            if (uvs) out.uvs.push_back(blend(mesh.uvs, k));
            if (uvs1) out.uvs1.push_back(blend(mesh.uvs1, k));
            if (colors) out.colors.push_back(blend(mesh.colors, k));
        }
    }
    return out;
}

void loop_subdivide_scene(Scene& scene, uint32_t levels) {
    for (TriangleMesh& mesh : scene.meshes)
        mesh = loop_subdivide(mesh, levels);
}

} // namespace lantern
