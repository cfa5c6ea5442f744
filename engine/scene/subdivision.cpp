#include "scene/subdivision.h"

#include "scene/doo_sabin.h"

#include "core/error.h"
#include "core/memory_budget.h"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <glm/geometric.hpp>

#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <unordered_map>

namespace lantern {

namespace {

namespace Far = OpenSubdiv::Far;
namespace Sdc = OpenSubdiv::Sdc;

// A vertex as OpenSubdiv's primvar refiner wants it.
struct Point {
    glm::vec3 p{0.0f};
    void Clear(void* = nullptr) { p = glm::vec3(0.0f); }
    void AddWithWeight(const Point& src, float weight) { p += weight * src.p; }
};

// A face corner's attributes (a face-varying value): both texture coordinate sets and the
// vertex colour.
struct Corner {
    glm::vec2 uv{0.0f}, uv1{0.0f};
    glm::vec4 color{0.0f};
    void Clear(void* = nullptr) { *this = Corner{}; }
    void AddWithWeight(const Corner& src, float weight) {
        uv += weight * src.uv;
        uv1 += weight * src.uv1;
        color += weight * src.color;
    }
};

struct Key {
    uint32_t x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct KeyHash {
    size_t operator()(const Key& k) const {
        return size_t(k.x) * 73856093u ^ size_t(k.y) * 19349663u ^ size_t(k.z) * 83492791u;
    }
};
Key key_of(glm::vec3 p) {
    if (p.x == 0.0f) p.x = 0.0f; // -0 and +0 are one position
    if (p.y == 0.0f) p.y = 0.0f;
    if (p.z == 0.0f) p.z = 0.0f;
    Key k;
    std::memcpy(&k.x, &p.x, 4);
    std::memcpy(&k.y, &p.y, 4);
    std::memcpy(&k.z, &p.z, 4);
    return k;
}

std::string format_point(glm::vec3 p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "(%g, %g, %g)", double(p.x), double(p.y), double(p.z));
    return buf;
}

[[noreturn]] void fail(const std::string& file, const SourcePlace& place, const std::string& message) {
    throw InputError(file, place.json_path, place.line, place.column, message);
}

// Where the limit surface has a crease (an edge still sharp at the last level, between two
// faces) or a corner (a sharp vertex), one normal per vertex cannot shade both sides: each
// such vertex gets a copy per sector of its faces (faces joined across its smooth edges),
// with the sector's own normal, the area-weighted sum of its faces' normals. Elsewhere the
// limit normal stays; a zero one (a degenerate tangent) becomes its faces' normal.
void split_at_creases(const Far::TopologyLevel& last, SubdivisionResult& r) {
    const size_t count = r.positions.size();
    std::vector<size_t> first_corner(r.face_sizes.size());
    std::vector<glm::vec3> face_normal(r.face_sizes.size());
    size_t at = 0;
    for (size_t f = 0; f < r.face_sizes.size(); ++f) {
        first_corner[f] = at;
        glm::vec3 n(0.0f);
        const uint32_t size = r.face_sizes[f];
        for (uint32_t k = 0; k < size; ++k) // Newell's normal: area-weighted for any polygon
            n += glm::cross(r.positions[r.face_corners[at + k]], r.positions[r.face_corners[at + (k + 1) % size]]);
        face_normal[f] = n;
        at += size;
    }
    auto unit = [](glm::vec3 n) {
        const float l = glm::length(n);
        return l > 0.0f ? n / l : glm::vec3(0.0f, 0.0f, 1.0f);
    };
    for (Far::Index v = 0; v < Far::Index(count); ++v) {
        const Far::ConstIndexArray faces = last.GetVertexFaces(v);
        const Far::ConstIndexArray edges = last.GetVertexEdges(v);
        bool sharp = last.GetVertexSharpness(v) > 0.0f;
        for (int k = 0; k < edges.size() && !sharp; ++k)
            sharp = last.GetEdgeFaces(edges[k]).size() == 2 && last.GetEdgeSharpness(edges[k]) > 0.0f;
        if (!sharp) {
            glm::vec3 sum(0.0f);
            for (int k = 0; k < faces.size(); ++k) sum += face_normal[size_t(faces[k])];
            if (r.normals[size_t(v)] == glm::vec3(0.0f) || glm::dot(r.normals[size_t(v)], sum) < 0.0f)
                r.normals[size_t(v)] = unit(sum);
            continue;
        }
        // Sectors: faces around v joined across v's smooth two-face edges (a corner: none).
        std::vector<int> sector(size_t(faces.size()));
        for (int k = 0; k < faces.size(); ++k) sector[size_t(k)] = k;
        std::function<int(int)> root = [&](int k) { return sector[size_t(k)] == k ? k : sector[size_t(k)] = root(sector[size_t(k)]); };
        auto local = [&](Far::Index f) {
            for (int k = 0; k < faces.size(); ++k)
                if (faces[k] == f) return k;
            return -1;
        };
        if (last.GetVertexSharpness(v) <= 0.0f)
            for (int k = 0; k < edges.size(); ++k) {
                const Far::ConstIndexArray ef = last.GetEdgeFaces(edges[k]);
                if (ef.size() != 2 || last.GetEdgeSharpness(edges[k]) > 0.0f) continue;
                const int a = local(ef[0]), b = local(ef[1]);
                if (a >= 0 && b >= 0) sector[size_t(root(a))] = root(b);
            }
        std::map<int, uint32_t> copy_of_sector;
        std::map<int, glm::vec3> normal_of_sector;
        for (int k = 0; k < faces.size(); ++k) normal_of_sector[root(k)] += face_normal[size_t(faces[k])];
        bool first = true;
        for (const auto& [s, n] : normal_of_sector) {
            if (first) { // the vertex itself serves its first sector
                copy_of_sector[s] = uint32_t(v);
                r.normals[size_t(v)] = unit(n);
                first = false;
            } else {
                copy_of_sector[s] = uint32_t(r.positions.size());
                r.positions.push_back(r.positions[size_t(v)]);
                r.normals.push_back(unit(n));
            }
        }
        for (int k = 0; k < faces.size(); ++k) {
            const size_t f = size_t(faces[k]);
            for (uint32_t c = 0; c < r.face_sizes[f]; ++c)
                if (r.face_corners[first_corner[f] + c] == uint32_t(v))
                    r.face_corners[first_corner[f] + c] = copy_of_sector[root(k)];
        }
    }
}

} // namespace

// Doo–Sabin (scene/doo_sabin.h) over the welded, checked faces: closed meshes only, no
// creases or corners, `levels` levels, the refined cage's vertices (no limit positions).
SubdivisionResult doo_sabin_polygons(const TriangleMesh& mesh, const SubdivisionSettings& settings,
                                     const std::string& file, const std::string& name,
                                     const std::vector<glm::vec3>& base,
                                     const std::vector<uint32_t>& sizes,
                                     const std::vector<int>& welded_corners,
                                     const std::vector<uint32_t>& corners,
                                     const std::map<std::pair<int, int>, int>& undirected,
                                     std::vector<uint32_t> welded) {
    if (!settings.creases.empty() || !settings.corners.empty())
        fail(file, settings.place, "Doo-Sabin subdivision takes no creases or corners (use \"catmull-clark\")");
    if (settings.tolerance > 0.0f)
        fail(file, settings.place, "Doo-Sabin subdivision takes \"levels\", not \"tolerance\" "
                                   "(its limit surface is not evaluated here)");
    for (const auto& [edge, count] : undirected)
        if (count < 2)
            fail(file, settings.place, name + " is open: the edge " + format_point(base[size_t(edge.first)]) +
                                           " - " + format_point(base[size_t(edge.second)]) +
                                           " has one face; Doo-Sabin subdivision takes closed meshes");
    DooSabinMesh m;
    m.positions = base;
    m.uvs = mesh.uvs;
    m.uvs1 = mesh.uvs1;
    m.colors = mesh.colors;
    m.face_sizes = sizes;
    m.face_corners.assign(welded_corners.begin(), welded_corners.end());
    m.value_corners = corners;
    // Each level turns every corner into about four (F, E and V faces each use it once, and
    // the E-face twice over two corners).
    const uint64_t corners_after = uint64_t(corners.size()) << (2 * settings.levels);
    check_memory_budget(corners_after * 64, name + " subdivided " + std::to_string(settings.levels) +
                                                " times (about " + std::to_string(corners_after) +
                                                " face corners)",
                        file, settings.place.json_path, settings.place.line, settings.place.column);
    for (uint32_t level = 0; level < settings.levels; ++level) m = doo_sabin_level(m);
    SubdivisionResult r;
    r.positions = std::move(m.positions);
    r.face_sizes = std::move(m.face_sizes);
    r.face_corners = std::move(m.face_corners);
    if (!m.uvs.empty() || !m.uvs1.empty() || !m.colors.empty())
        r.face_values = r.face_corners; // one value per vertex
    r.uvs = std::move(m.uvs);
    r.uvs1 = std::move(m.uvs1);
    r.colors = std::move(m.colors);
    r.welded = std::move(welded);
    r.levels = settings.levels;
    r.cage_to_limit = -1.0f; // not evaluated
    return r;
}

SubdivisionResult subdivide_polygons(const TriangleMesh& mesh, const SubdivisionSettings& settings,
                                     const std::string& file) {
    // The faces and their corners, welded by position.
    std::vector<uint32_t> sizes = mesh.face_sizes, corners = mesh.face_corners;
    if (sizes.empty()) {
        sizes.assign(mesh.triangle_count(), 3u);
        corners = mesh.indices;
    }
    std::unordered_map<Key, uint32_t, KeyHash> welded_of;
    std::vector<glm::vec3> base;
    std::vector<int> welded_corners;
    welded_corners.reserve(corners.size());
    std::vector<uint32_t> welded(mesh.positions.size(), UINT32_MAX);
    for (uint32_t c : corners) {
        auto [it, added] = welded_of.emplace(key_of(mesh.positions[c]), uint32_t(base.size()));
        if (added) base.push_back(mesh.positions[c]);
        welded_corners.push_back(int(it->second));
        welded[c] = it->second;
    }
    const std::string name = "mesh '" + mesh.name + "'";
    if (settings.scheme == SubdivisionScheme::loop)
        for (uint32_t n : sizes)
            if (n != 3)
                fail(file, settings.place, name + " has a face of " + std::to_string(n) +
                                               " vertices; Loop subdivision takes triangles only "
                                               "(use \"catmull-clark\")");
    // Every edge in at most two faces, once each way.
    std::map<std::pair<int, int>, int> directed;
    size_t first = 0;
    for (uint32_t n : sizes) {
        for (uint32_t k = 0; k < n; ++k) {
            const int a = welded_corners[first + k], b = welded_corners[first + (k + 1) % n];
            if (a == b)
                fail(file, settings.place,
                     name + " has a face with two corners at " + format_point(base[size_t(a)]));
            ++directed[{a, b}];
        }
        first += n;
    }
    std::map<std::pair<int, int>, int> undirected;
    for (const auto& [edge, count] : directed) {
        const auto e = std::minmax(edge.first, edge.second);
        if ((undirected[e] += count) > 2)
            fail(file, settings.place, name + " is not manifold: the edge " +
                                           format_point(base[size_t(e.first)]) + " - " +
                                           format_point(base[size_t(e.second)]) +
                                           " has three or more faces");
    }
    for (const auto& [edge, count] : directed)
        if (count > 1)
            fail(file, settings.place,
                 name + " is not consistently oriented: two faces run the same way along the edge " +
                     format_point(base[size_t(edge.first)]) + " - " + format_point(base[size_t(edge.second)]));
    if (settings.scheme == SubdivisionScheme::doo_sabin)
        return doo_sabin_polygons(mesh, settings, file, name, base, sizes, welded_corners, corners,
                                  undirected, std::move(welded));
    // Creases and corners, by position.
    auto vertex_at = [&](glm::vec3 p, const SourcePlace& place) {
        auto it = welded_of.find(key_of(p));
        if (it == welded_of.end())
            fail(file, place, "no vertex of " + name + " is at " + format_point(p));
        return int(it->second);
    };
    std::vector<int> crease_pairs, corner_vertices;
    std::vector<float> crease_weights, corner_weights;
    for (const SubdivisionCrease& c : settings.creases) {
        const int a = vertex_at(c.a, c.place), b = vertex_at(c.b, c.place);
        if (!undirected.count(std::minmax(a, b)))
            fail(file, c.place, "no edge of " + name + " joins " + format_point(c.a) + " and " +
                                    format_point(c.b));
        crease_pairs.insert(crease_pairs.end(), {a, b});
        crease_weights.push_back(c.sharpness);
    }
    for (const SubdivisionCorner& c : settings.corners) {
        corner_vertices.push_back(vertex_at(c.vertex, c.place));
        corner_weights.push_back(c.sharpness);
    }
    // Texture coordinates and colours refine as a face-varying channel whose values are the
    // input's vertices (which a mesh file already splits where its uvs have seams): a
    // welded vertex keeps one value per side of a seam.
    const bool corner_values = !mesh.uvs.empty() || !mesh.uvs1.empty() || !mesh.colors.empty();
    std::vector<int> corner_indices(corners.begin(), corners.end());
    Far::TopologyDescriptor::FVarChannel channel;
    channel.numValues = int(mesh.positions.size());
    channel.valueIndices = corner_indices.data();
    std::vector<int> sizes_int(sizes.begin(), sizes.end());
    Far::TopologyDescriptor desc;
    desc.numVertices = int(base.size());
    desc.numFaces = int(sizes.size());
    desc.numVertsPerFace = sizes_int.data();
    desc.vertIndicesPerFace = welded_corners.data();
    desc.numCreases = int(crease_weights.size());
    desc.creaseVertexIndexPairs = crease_pairs.data();
    desc.creaseWeights = crease_weights.data();
    desc.numCorners = int(corner_weights.size());
    desc.cornerVertexIndices = corner_vertices.data();
    desc.cornerWeights = corner_weights.data();
    if (corner_values) {
        desc.numFVarChannels = 1;
        desc.fvarChannels = &channel;
    }
    Sdc::Options options;
    options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
    // Smooth texture coordinates, their charts' corners kept (Blender's default too).
    options.SetFVarLinearInterpolation(Sdc::Options::FVAR_LINEAR_CORNERS_ONLY);
    const Sdc::SchemeType type =
        settings.scheme == SubdivisionScheme::loop ? Sdc::SCHEME_LOOP : Sdc::SCHEME_CATMARK;

    // Refines to `levels`: the refiner, every level's points, and the last level's first point.
    std::unique_ptr<Far::TopologyRefiner> refiner;
    std::vector<Point> points;
    Point* src = nullptr;
    std::vector<Corner> corner_points;
    Corner* corner_src = nullptr;
    auto refine = [&](uint32_t levels) {
        // What the result will hold, before OpenSubdiv allocates it: each level multiplies
        // the faces by 4 (Catmull–Clark quads an n-gon into n quads first).
        uint64_t faces = 0;
        for (uint32_t n : sizes) faces += settings.scheme == SubdivisionScheme::loop ? 1 : n;
        faces <<= 2 * (levels - (settings.scheme == SubdivisionScheme::loop ? 0 : 1));
        check_memory_budget(faces * 160, name + " subdivided " + std::to_string(levels) +
                                             " times (" + std::to_string(faces) + " faces)",
                            file, settings.place.json_path, settings.place.line, settings.place.column);
        refiner.reset(Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Create(
            desc, Far::TopologyRefinerFactory<Far::TopologyDescriptor>::Options(type, options)));
        if (!refiner) fail(file, settings.place, "OpenSubdiv refused the topology of " + name);
        Far::TopologyRefiner::UniformOptions uniform{int(levels)};
        uniform.fullTopologyInLastLevel = true;
        refiner->RefineUniform(uniform);
        points.assign(size_t(refiner->GetNumVerticesTotal()), Point{});
        for (size_t v = 0; v < base.size(); ++v) points[v].p = base[v];
        Far::PrimvarRefiner primvar(*refiner);
        src = points.data();
        for (int level = 1; level <= int(levels); ++level) {
            Point* dst = src + refiner->GetLevel(level - 1).GetNumVertices();
            primvar.Interpolate(level, src, dst);
            src = dst;
        }
        if (!corner_values) return;
        corner_points.assign(size_t(refiner->GetNumFVarValuesTotal(0)), Corner{});
        for (size_t v = 0; v < mesh.positions.size(); ++v) {
            Corner& c = corner_points[v];
            if (!mesh.uvs.empty()) c.uv = mesh.uvs[v];
            if (!mesh.uvs1.empty()) c.uv1 = mesh.uvs1[v];
            if (!mesh.colors.empty()) c.color = mesh.colors[v];
        }
        corner_src = corner_points.data();
        for (int level = 1; level <= int(levels); ++level) {
            Corner* dst = corner_src + refiner->GetLevel(level - 1).GetNumFVarValues(0);
            primvar.InterpolateFaceVarying(level, corner_src, dst, 0);
            corner_src = dst;
        }
    };
    // The farthest the last level's cage vertices are from their limit positions.
    auto cage_to_limit = [&]() {
        const size_t n = size_t(refiner->GetLevel(refiner->GetMaxLevel()).GetNumVertices());
        std::vector<Point> limit(n);
        Far::PrimvarRefiner(*refiner).Limit(src, limit);
        float far = 0.0f;
        for (size_t v = 0; v < n; ++v) far = std::max(far, glm::length(limit[v].p - src[v].p));
        return far;
    };
    uint32_t levels = settings.levels;
    float distance = 0.0f;
    if (settings.tolerance > 0.0f) {
        for (levels = 1;; ++levels) {
            refine(levels);
            distance = cage_to_limit();
            if (distance <= settings.tolerance) break;
            if (levels == kMaxSubdivisionLevels) {
                std::fprintf(stderr,
                             "warning: %s: %s: %s is still %.3g from its limit surface at level "
                             "%u, the most (tolerance %.3g): rendered at level %u\n",
                             file.c_str(), settings.place.json_path.c_str(), name.c_str(),
                             double(distance), levels, double(settings.tolerance), levels);
                break;
            }
        }
    } else {
        refine(levels);
        distance = cage_to_limit();
    }
    Far::PrimvarRefiner primvar(*refiner);
    const Far::TopologyLevel& last = refiner->GetLevel(int(levels));
    const size_t count = size_t(last.GetNumVertices());
    SubdivisionResult result;
    result.levels = levels;
    result.cage_to_limit = distance;
    result.base_vertices = uint32_t(base.size());
    result.welded = std::move(welded);
    if (settings.limit) {
        std::vector<Point> limit(count), du(count), dv(count);
        primvar.Limit(src, limit, du, dv);
        result.positions.resize(count);
        result.normals.resize(count);
        for (size_t v = 0; v < count; ++v) {
            result.positions[v] = limit[v].p;
            const glm::vec3 n = glm::cross(du[v].p, dv[v].p);
            const float length = glm::length(n);
            result.normals[v] = length > 0.0f ? n / length : glm::vec3(0.0f);
        }
    } else {
        for (size_t v = 0; v < count; ++v) result.positions.push_back(src[v].p);
    }
    for (int f = 0; f < last.GetNumFaces(); ++f) {
        const Far::ConstIndexArray fv = last.GetFaceVertices(f);
        result.face_sizes.push_back(uint32_t(fv.size()));
        for (int k = 0; k < fv.size(); ++k) result.face_corners.push_back(uint32_t(fv[k]));
        if (corner_values) {
            const Far::ConstIndexArray values = last.GetFaceFVarValues(f, 0);
            for (int k = 0; k < values.size(); ++k) result.face_values.push_back(uint32_t(values[k]));
        }
    }
    if (corner_values) {
        const size_t n = size_t(last.GetNumFVarValues(0));
        std::vector<Corner> values(corner_src, corner_src + n);
        if (settings.limit) primvar.LimitFaceVarying(corner_src, values, 0);
        for (const Corner& c : values) {
            if (!mesh.uvs.empty()) result.uvs.push_back(c.uv);
            if (!mesh.uvs1.empty()) result.uvs1.push_back(c.uv1);
            if (!mesh.colors.empty()) result.colors.push_back(c.color);
        }
    }
    if (settings.limit) split_at_creases(last, result);
    return result;
}

TriangleMesh subdivide_surface(const TriangleMesh& mesh, const SubdivisionSettings& settings,
                               const std::string& file) {
    if (!mesh.triangle_materials.empty())
        fail(file, settings.place,
             "mesh '" + mesh.name + "' has a material per triangle; subdivision takes meshes of one material");
    SubdivisionResult r = subdivide_polygons(mesh, settings, file);
    if (!r.face_values.empty()) {
        // A vertex per (vertex, face-varying value) its corners use: a vertex on a uv seam
        // becomes one per side.
        std::map<std::pair<uint32_t, uint32_t>, uint32_t> vertex_of;
        SubdivisionResult split;
        for (size_t c = 0; c < r.face_corners.size(); ++c) {
            const uint32_t v = r.face_corners[c], value = r.face_values[c];
            auto [it, added] = vertex_of.emplace(std::make_pair(v, value), uint32_t(split.positions.size()));
            if (added) {
                split.positions.push_back(r.positions[v]);
                if (!r.normals.empty()) split.normals.push_back(r.normals[v]);
                if (!r.uvs.empty()) split.uvs.push_back(r.uvs[value]);
                if (!r.uvs1.empty()) split.uvs1.push_back(r.uvs1[value]);
                if (!r.colors.empty()) split.colors.push_back(r.colors[value]);
            }
            r.face_corners[c] = it->second;
        }
        r.positions = std::move(split.positions);
        r.normals = std::move(split.normals);
        r.uvs = std::move(split.uvs);
        r.uvs1 = std::move(split.uvs1);
        r.colors = std::move(split.colors);
    }
    TriangleMesh out;
    out.name = mesh.name;
    out.instanced = mesh.instanced;
    out.material = mesh.material;
    out.positions = std::move(r.positions);
    out.normals = std::move(r.normals);
    out.uvs = std::move(r.uvs);
    out.uvs1 = std::move(r.uvs1);
    out.colors = std::move(r.colors);
    size_t at = 0;
    for (uint32_t n : r.face_sizes) {
        for (uint32_t k = 1; k + 1 < n; ++k)
            out.indices.insert(out.indices.end(),
                               {r.face_corners[at], r.face_corners[at + k], r.face_corners[at + k + 1]});
        at += n;
    }
    out.face_sizes = std::move(r.face_sizes);
    out.face_corners = std::move(r.face_corners);
    return out;
}

} // namespace lantern
