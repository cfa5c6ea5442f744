#include "scene/doo_sabin.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <stdexcept>
#include <utility>

namespace lantern {

double doo_sabin_weight(uint32_t n, uint32_t i, uint32_t j) {
    if (i == j) return double(n + 5) / (4.0 * n);
    const double pi = 3.14159265358979323846;
    return (3.0 + 2.0 * std::cos(2.0 * pi * double(int(i) - int(j)) / double(n))) / (4.0 * n);
}

DooSabinMesh doo_sabin_level(const DooSabinMesh& mesh) {
    DooSabinMesh out;
    // The new point of face f's corner k is vertex first[f] + k.
    std::vector<uint32_t> first(mesh.face_sizes.size() + 1, 0);
    for (size_t f = 0; f < mesh.face_sizes.size(); ++f) first[f + 1] = first[f] + mesh.face_sizes[f];
    const size_t count = first.back();
    out.positions.resize(count);
    if (!mesh.uvs.empty()) out.uvs.resize(count);
    if (!mesh.uvs1.empty()) out.uvs1.resize(count);
    if (!mesh.colors.empty()) out.colors.resize(count);
    // Directed edge (a, b) -> the new point of its face's corner at a.
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> at_start;
    for (size_t f = 0; f < mesh.face_sizes.size(); ++f) {
        const uint32_t n = mesh.face_sizes[f];
        const uint32_t* c = &mesh.face_corners[first[f]];
        const uint32_t* vc = mesh.value_corners.empty() ? c : &mesh.value_corners[first[f]];
        for (uint32_t i = 0; i < n; ++i) {
            glm::dvec3 p(0.0);
            glm::dvec2 uv(0.0), uv1(0.0);
            glm::dvec4 color(0.0);
            for (uint32_t j = 0; j < n; ++j) {
                const double w = doo_sabin_weight(n, i, j);
                p += w * glm::dvec3(mesh.positions[c[j]]);
                if (!mesh.uvs.empty()) uv += w * glm::dvec2(mesh.uvs[vc[j]]);
                if (!mesh.uvs1.empty()) uv1 += w * glm::dvec2(mesh.uvs1[vc[j]]);
                if (!mesh.colors.empty()) color += w * glm::dvec4(mesh.colors[vc[j]]);
            }
            const uint32_t v = first[f] + i;
            out.positions[v] = glm::vec3(p);
            if (!mesh.uvs.empty()) out.uvs[v] = glm::vec2(uv);
            if (!mesh.uvs1.empty()) out.uvs1[v] = glm::vec2(uv1);
            if (!mesh.colors.empty()) out.colors[v] = glm::vec4(color);
            at_start[{c[i], c[(i + 1) % n]}] = v;
        }
    }
    auto point = [&](uint32_t a, uint32_t b) {
        auto it = at_start.find({a, b});
        if (it == at_start.end()) throw std::logic_error("doo_sabin_level: an open or inconsistent mesh");
        return it->second;
    };
    // The face a new point belongs to, and the point after it in that face.
    auto face_of = [&](uint32_t p) {
        return uint32_t(std::upper_bound(first.begin(), first.end(), p) - first.begin()) - 1;
    };
    auto next_in_face = [&](uint32_t p) {
        const uint32_t f = face_of(p);
        return first[f] + (p - first[f] + 1) % mesh.face_sizes[f];
    };
    auto add_face = [&](std::initializer_list<uint32_t> corners) {
        out.face_sizes.push_back(uint32_t(corners.size()));
        out.face_corners.insert(out.face_corners.end(), corners);
    };
    // F-faces: each face's new points, in its winding.
    for (size_t f = 0; f < mesh.face_sizes.size(); ++f) {
        out.face_sizes.push_back(mesh.face_sizes[f]);
        for (uint32_t k = 0; k < mesh.face_sizes[f]; ++k) out.face_corners.push_back(first[f] + k);
    }
    // E-faces: across edge a-b, between the face with a -> b and the one with b -> a, wound
    // against both F-faces' sides of it.
    for (const auto& [edge, p_ab] : at_start) {
        const auto [a, b] = edge;
        if (a > b) continue; // each edge once
        const uint32_t p_ba = point(b, a);
        // The face with a -> b has its point at b next after p_ab; the one with b -> a its
        // point at a next after p_ba.
        add_face({next_in_face(p_ab), p_ab, next_in_face(p_ba), p_ba});
    }
    // V-faces: around each vertex, from a face to the one across its edge into the vertex.
    std::vector<uint8_t> done(mesh.positions.size(), 0);
    for (size_t f = 0; f < mesh.face_sizes.size(); ++f) {
        const uint32_t n = mesh.face_sizes[f];
        for (uint32_t i = 0; i < n; ++i) {
            const uint32_t v = mesh.face_corners[first[f] + i];
            if (done[v]) continue;
            done[v] = 1;
            std::vector<uint32_t> ring;
            uint32_t face = uint32_t(f), corner = i;
            do {
                ring.push_back(first[face] + corner);
                const uint32_t fn = mesh.face_sizes[face];
                const uint32_t prev = mesh.face_corners[first[face] + (corner + fn - 1) % fn];
                // The face across prev -> v runs v -> prev: its corner at v.
                const uint32_t across = point(v, prev);
                face = face_of(across);
                corner = across - first[face];
                if (ring.size() > mesh.face_corners.size())
                    throw std::logic_error("doo_sabin_level: a vertex's faces do not close around it");
            } while (face != f || corner != i);
            out.face_sizes.push_back(uint32_t(ring.size()));
            out.face_corners.insert(out.face_corners.end(), ring.begin(), ring.end());
        }
    }
    return out;
}

} // namespace lantern
