#include "scene/polygon.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <cmath>

namespace lantern {

namespace {

double cross2(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Whether p lies inside or on triangle abc (counter-clockwise).
bool in_triangle(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
    return cross2(a, b, p) >= 0.0 && cross2(b, c, p) >= 0.0 && cross2(c, a, p) >= 0.0;
}

} // namespace

PolygonTriangulation triangulate_polygon(const std::vector<glm::vec3>& positions,
                                         const std::vector<uint32_t>& corners) {
    PolygonTriangulation out;
    const size_t n = corners.size();
    if (n < 3) return out;
    out.indices.reserve((n - 2) * 3);
    if (n == 3) {
        out.indices = corners;
        return out;
    }
    // Newell's normal: robust for non-convex and slightly non-planar polygons.
    glm::dvec3 normal(0.0);
    for (size_t i = 0; i < n; ++i) {
        glm::dvec3 a(positions[corners[i]]), b(positions[corners[(i + 1) % n]]);
        normal += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x),
                             (a.x - b.x) * (a.y + b.y));
    }
    // Drop the axis the normal is most aligned with; flip so the polygon turns
    // counter-clockwise in the projection.
    const glm::dvec3 m = glm::abs(normal);
    const int drop = m.x >= m.y && m.x >= m.z ? 0 : (m.y >= m.z ? 1 : 2);
    const int u = (drop + 1) % 3, v = (drop + 2) % 3;
    const bool flip = normal[drop] < 0.0;
    std::vector<glm::dvec2> p(n);
    for (size_t i = 0; i < n; ++i) {
        glm::dvec3 q(positions[corners[i]]);
        p[i] = glm::dvec2(q[u], flip ? -q[v] : q[v]);
    }
    // The remaining corners as a doubly linked ring.
    std::vector<size_t> prev(n), next(n);
    for (size_t i = 0; i < n; ++i) {
        prev[i] = (i + n - 1) % n;
        next[i] = (i + 1) % n;
    }
    auto is_ear = [&](size_t i) {
        const size_t a = prev[i], c = next[i];
        if (cross2(p[a], p[i], p[c]) <= 0.0) return false; // reflex or degenerate corner
        for (size_t j = next[c]; j != a; j = next[j]) {
            // A corner at the same place as one of the ear's does not block it.
            if (p[j] == p[a] || p[j] == p[i] || p[j] == p[c]) continue;
            if (in_triangle(p[j], p[a], p[i], p[c])) return false;
        }
        return true;
    };
    size_t left = n, i = 0, misses = 0;
    while (left > 3) {
        if (is_ear(i)) {
            out.indices.insert(out.indices.end(),
                               {corners[prev[i]], corners[i], corners[next[i]]});
            next[prev[i]] = next[i];
            prev[next[i]] = prev[i];
            --left;
            misses = 0;
            i = next[i];
        } else if (++misses > left) {
            // A full turn without an ear: not a simple polygon. Close it with a fan.
            out.fan_corners = left;
            const size_t first = i;
            for (size_t j = next[first]; next[j] != first; j = next[j])
                out.indices.insert(out.indices.end(), {corners[first], corners[j], corners[next[j]]});
            return out;
        } else {
            i = next[i];
        }
    }
    out.indices.insert(out.indices.end(), {corners[prev[i]], corners[i], corners[next[i]]});
    return out;
}

} // namespace lantern
