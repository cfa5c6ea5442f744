#include "geometry/curve_tessellation.h"

#include "core/error.h"
#include "core/memory_budget.h"
#include "geometry/bezier_tessellation.h"
#include "shared/math/bezier.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lantern {

namespace {

constexpr float kTwoPi = 6.28318530717958647692f;

// A unit vector perpendicular to unit t.
glm::vec3 any_perpendicular(glm::vec3 t) {
    const glm::vec3 a = std::abs(t.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(t, a));
}

// The unit tangent of cubic p at s, or the chord's direction where the derivative vanishes
// (a control point on its end).
glm::vec3 unit_tangent(const glm::vec3* p, float s) {
    glm::vec3 d = shader::bezier_tangent(p[0], p[1], p[2], p[3], s);
    float l = glm::length(d);
    if (l > 1e-12f) return d / l;
    // At an end with a doubled control point, the tangent is along the next distinct one.
    d = s < 0.5f ? (p[2] != p[0] ? p[2] - p[0] : p[3] - p[0])
                 : (p[1] != p[3] ? p[3] - p[1] : p[3] - p[0]);
    l = glm::length(d);
    return l > 0.0f ? d / l : glm::vec3(0, 0, 1);
}

} // namespace

std::vector<CurveFrame> curve_frames(const std::vector<glm::vec3>& points,
                                     const std::vector<uint32_t>& segments) {
    std::vector<CurveFrame> frames;
    const size_t cubics = (points.size() - 1) / 3;
    for (size_t c = 0; c < cubics; ++c) {
        const glm::vec3* p = points.data() + 3 * c;
        const uint32_t n = segments[c];
        for (uint32_t i = c == 0 ? 0 : 1; i <= n; ++i) { // a joint once
            const float s = float(i) / float(n);
            CurveFrame f;
            f.point = shader::bezier_point(p[0], p[1], p[2], p[3], s);
            f.tangent = unit_tangent(p, s);
            if (frames.empty()) {
                f.normal = any_perpendicular(f.tangent);
            } else {
                // Double reflection: reflect the last frame in the plane bisecting the chord,
                // then in the one that takes the reflected tangent onto the new one.
                const CurveFrame& last = frames.back();
                const glm::vec3 v1 = f.point - last.point;
                const float c1 = glm::dot(v1, v1);
                glm::vec3 r = last.normal, t = last.tangent;
                if (c1 > 0.0f) {
                    r -= (2.0f / c1) * glm::dot(v1, r) * v1;
                    t -= (2.0f / c1) * glm::dot(v1, t) * v1;
                }
                const glm::vec3 v2 = f.tangent - t;
                const float c2 = glm::dot(v2, v2);
                if (c2 > 0.0f) r -= (2.0f / c2) * glm::dot(v2, r) * v2;
                // Rounding: keep it unit and square to the tangent.
                r -= glm::dot(r, f.tangent) * f.tangent;
                const float l = glm::length(r);
                f.normal = l > 1e-6f ? r / l : any_perpendicular(f.tangent);
            }
            frames.push_back(f);
        }
    }
    return frames;
}

std::vector<std::vector<uint32_t>> plan_curve_segments(const BezierCurveSet& set,
                                                       const Camera& camera, const Film& film) {
    const Tessellation& t = set.tessellation;
    const bool fixed = t.mode == TessellationMode::segments;
    const uint32_t cap = fixed ? std::max(t.segments, 1u) : std::max(t.max_segments, 1u);
    std::vector<std::vector<uint32_t>> plan;
    for (const std::vector<glm::vec3>& points : set.curves) {
        std::vector<uint32_t> segments;
        for (size_t c = 0; 3 * c + 3 < points.size(); ++c) {
            const glm::vec3* p = points.data() + 3 * c;
            if (fixed) {
                segments.push_back(cap);
                continue;
            }
            glm::vec3 lo = p[0], hi = p[0];
            for (int k = 1; k < 4; ++k) {
                lo = glm::min(lo, p[k]);
                hi = glm::max(hi, p[k]);
            }
            const float tolerance = world_tolerance(t, lo - set.radius, hi + set.radius, camera, film);
            segments.push_back(std::max(1u, bezier_curve_segments(p[0], p[1], p[2], p[3], tolerance, cap)));
        }
        plan.push_back(std::move(segments));
    }
    return plan;
}

TriangleMesh tessellate_curves(const BezierCurveSet& set, const Camera& camera, const Film& film,
                               const std::string& source) {
    const std::vector<std::vector<uint32_t>> plan = plan_curve_segments(set, camera, film);
    const uint32_t sides = set.sides;
    uint64_t vertices = 0, triangles = 0;
    for (const std::vector<uint32_t>& segments : plan) {
        uint64_t rings = 1;
        for (uint32_t n : segments) rings += n;
        vertices += (rings + 2) * sides + 2;           // the rings, and each cap's own
        triangles += (rings - 1) * sides * 2 + 2 * sides; // the tube, and the caps' fans
    }
    if (vertices > std::numeric_limits<uint32_t>::max() / 2 ||
        triangles > std::numeric_limits<uint32_t>::max() / 4)
        throw InputError(source + ": the tubes of '" + set.name + "' would have " +
                         std::to_string(triangles) +
                         " triangles, more than 32-bit indices allow; lower their segments");
    check_memory_budget(vertices * 48 + triangles * 24,
                        "the tubes of '" + set.name + "' (" + std::to_string(triangles) + " triangles)",
                        source);
    TriangleMesh mesh;
    mesh.name = set.name;
    mesh.material = set.material;
    mesh.positions.reserve(vertices);
    mesh.normals.reserve(vertices);
    mesh.uvs.reserve(vertices);
    mesh.indices.reserve(triangles * 3);
    for (size_t c = 0; c < set.curves.size(); ++c) {
        const std::vector<CurveFrame> frames = curve_frames(set.curves[c], plan[c]);
        const uint32_t first = uint32_t(mesh.positions.size());
        const uint32_t rings = uint32_t(frames.size());
        for (uint32_t i = 0; i < rings; ++i) {
            const CurveFrame& f = frames[i];
            const glm::vec3 binormal = glm::cross(f.tangent, f.normal);
            for (uint32_t k = 0; k < sides; ++k) {
                const float a = kTwoPi * float(k) / float(sides);
                const glm::vec3 n = std::cos(a) * f.normal + std::sin(a) * binormal;
                mesh.positions.push_back(f.point + set.radius * n);
                mesh.normals.push_back(n);
                mesh.uvs.push_back(glm::vec2(float(i) / float(rings - 1), float(k) / float(sides)));
            }
        }
        // The tube: each quad between ring i and i + 1, wound so that its normal points out
        // (tangent × around = outward, with around = binormal at k = 0).
        for (uint32_t i = 0; i + 1 < rings; ++i)
            for (uint32_t k = 0; k < sides; ++k) {
                const uint32_t a = first + i * sides + k, b = first + i * sides + (k + 1) % sides;
                const uint32_t c0 = a + sides, d = b + sides;
                mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c0});
            }
        // The caps: a fan about each end's point, facing away along the curve, on copies of
        // the end ring's vertices that carry the cap's normal (the mesh welds by position).
        for (int end = 0; end < 2; ++end) {
            const uint32_t at = end == 0 ? 0 : rings - 1;
            const CurveFrame& f = frames[at];
            const glm::vec3 facing = end == 0 ? -f.tangent : f.tangent;
            const uint32_t centre = uint32_t(mesh.positions.size());
            mesh.positions.push_back(f.point);
            mesh.normals.push_back(facing);
            mesh.uvs.push_back(glm::vec2(float(end), 0.0f));
            for (uint32_t k = 0; k < sides; ++k) {
                mesh.positions.push_back(mesh.positions[first + at * sides + k]);
                mesh.normals.push_back(facing);
                mesh.uvs.push_back(mesh.uvs[first + at * sides + k]);
            }
            for (uint32_t k = 0; k < sides; ++k) {
                const uint32_t a = centre + 1 + k, b = centre + 1 + (k + 1) % sides;
                if (end == 0)
                    mesh.indices.insert(mesh.indices.end(), {centre, b, a});
                else
                    mesh.indices.insert(mesh.indices.end(), {centre, a, b});
            }
        }
    }
    return mesh;
}

} // namespace lantern
