// "bezier_patch" and "nurbs" shapes (docs/patches.md). A "bezier_patch" shape: bicubic Bezier patches given inline ("patches":
// arrays of 16 control points) or by a .bpt file ("file"), placed by "transform" (applied
// to the control points, which moves the surface exactly: a Bezier patch is affine
// invariant), and cut into triangles when the scene is prepared, as "tessellation" says.
// A "nurbs" shape: degrees, knot vectors and a grid of control points with optional
// weights, checked as the notes define them (count + degree + 1 knots, non-decreasing).
#include "scene/json_patches.h"
#include "scene/json_scene.h"

#include "core/error.h"
#include "core/memory_budget.h"
#include "scene/bpt_file.h"
#include "scene/transform.h"
#include "shared/geometry/implicit_data.h"

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <filesystem>

namespace fs = std::filesystem;

namespace lantern::scene_json {

namespace {

Tessellation read_tessellation(const JsonField& f) {
    f.require_object();
    f.expect_keys({"pixels", "tolerance", "segments", "max_segments"});
    const int modes = int(f.has("pixels")) + int(f.has("tolerance")) + int(f.has("segments"));
    if (modes != 1)
        f.fail("expected exactly one of \"pixels\", \"tolerance\" and \"segments\"");
    Tessellation t;
    if (auto p = f.find("pixels")) {
        t.mode = TessellationMode::pixels;
        t.tolerance = p->as_float_min(0.0f, false);
    } else if (auto w = f.find("tolerance")) {
        t.mode = TessellationMode::world;
        t.tolerance = w->as_float_min(0.0f, false);
    } else {
        t.mode = TessellationMode::segments;
        t.segments = uint32_t(f.get("segments").as_integer(2, kMaxTessellationSegments));
    }
    if (auto m = f.find("max_segments")) {
        if (t.mode == TessellationMode::segments)
            m->fail("\"max_segments\" bounds the adaptive modes; \"segments\" is already fixed");
        t.max_segments = uint32_t(m->as_integer(2, kMaxTessellationSegments));
    }
    return t;
}

// Whether all 16 points of patch p coincide (a patch with no surface at all).
bool degenerate(const std::vector<glm::vec3>& points, size_t p) {
    for (size_t i = 1; i < 16; ++i)
        if (points[16 * p + i] != points[16 * p]) return false;
    return true;
}

// One knot vector for `count` control points of `degree`.
std::vector<float> read_knots(const JsonField& f, uint32_t count, uint32_t degree,
                              const char* direction) {
    const size_t expected = size_t(count) + degree + 1;
    if (f.size() != expected)
        f.fail("expected " + std::to_string(expected) + " knots (" + std::to_string(count) +
               " control points along " + direction + " + degree " + std::to_string(degree) +
               " + 1) but found " + std::to_string(f.size()));
    std::vector<float> knots;
    for (size_t i = 0; i < expected; ++i) {
        const float k = f.at(i).as_float();
        if (i > 0 && k < knots.back())
            f.at(i).fail("knots must not decrease, but " + std::to_string(k) + " follows " +
                         std::to_string(knots.back()));
        knots.push_back(k);
    }
    if (!(knots[degree] < knots[count]))
        f.fail("the domain [knot " + std::to_string(degree) + ", knot " + std::to_string(count) +
               "] is empty: every knot there is " + std::to_string(knots[degree]));
    return knots;
}

} // namespace

void read_implicit(const JsonField& shape, const MaterialLookup& material, Scene& scene) {
    ImplicitSurface s;
    s.name = shape.find("name") ? shape.find("name")->as_string() : shape.path();
    s.material = material(shape.get("material"));
    if (auto f = shape.find("field")) {
        const std::string& name = f->as_string();
        if (name == "blobby")
            s.field = shader::IMPLICIT_BLOBBY;
        else if (name == "metaballs")
            s.field = shader::IMPLICIT_METABALLS;
        else if (name == "soft_objects")
            s.field = shader::IMPLICIT_SOFT_OBJECTS;
        else
            f->fail("unknown implicit field '" + name + "' (expected blobby, metaballs or soft_objects)");
    }
    const JsonField threshold = shape.get("threshold");
    s.threshold = threshold.as_float_min(0.0f, false);
    if (auto f = shape.find("resolution")) {
        s.resolution = uint32_t(f->as_integer(8, 1024));
        if (s.resolution & (s.resolution - 1)) f->fail("expected a power of two (8, 16, ... 1024)");
    }
    if (auto f = shape.find("render")) {
        const std::string& how = f->as_string();
        if (how == "trace")
            s.traced = true;
        else if (how != "polygonise")
            f->fail("unknown implicit render '" + how + "' (expected polygonise or trace)");
    }
    glm::mat4 m(1.0f);
    float scale = 1.0f;
    const auto transform = shape.find("transform");
    if (transform) m = read_similarity(*transform, "implicit shapes", scale);
    const JsonField balls = shape.get("balls");
    if (balls.size() == 0) balls.fail("expected at least one ball");
    if (balls.size() > 4096) balls.fail("more than 4096 balls in one implicit shape");
    double most = 0.0;
    for (size_t i = 0; i < balls.size(); ++i) {
        const JsonField b = balls.at(i);
        b.require_object();
        b.expect_keys({"center", "strength", "radius"});
        ImplicitBall ball;
        ball.center = glm::vec3(m * glm::vec4(b.get("center").as_vec3(), 1.0f));
        if (auto f = b.find("strength")) ball.strength = f->as_float_min(0.0f, false);
        ball.radius = b.get("radius").as_float_min(0.0f, false) * scale;
        if (!std::isfinite(ball.center.x) || !std::isfinite(ball.center.y) ||
            !std::isfinite(ball.center.z) || !std::isfinite(ball.radius) || !(ball.radius > 0.0f))
            (transform ? *transform : b).fail("the transformed ball is not finite");
        most += ball.strength;
        s.balls.push_back(ball);
    }
    // Every field peaks at its centre with its strength: the sum can never reach a threshold
    // above the strengths' sum.
    if (most < double(s.threshold))
        threshold.fail("no surface: the field is at most " + std::to_string(most) +
                       " (the balls' strengths added), below this threshold");
    scene.implicit_surfaces.push_back(std::move(s));
}

void read_bezier_curve(const JsonField& shape, const MaterialLookup& material, Scene& scene) {
    BezierCurveSet set;
    set.name = shape.find("name") ? shape.find("name")->as_string() : shape.path();
    set.material = material(shape.get("material"));
    set.radius = shape.get("radius").as_float_min(0.0f, false);
    if (auto f = shape.find("sides")) set.sides = uint32_t(f->as_integer(3, 64));
    if (auto t = shape.find("tessellation")) set.tessellation = read_tessellation(*t);
    if (auto f = shape.find("continuity")) {
        const std::string& c = f->as_string();
        if (c == "C0")
            set.continuity = CurveContinuity::c0;
        else if (c == "G1")
            set.continuity = CurveContinuity::g1;
        else if (c == "C1")
            set.continuity = CurveContinuity::c1;
        else
            f->fail("unknown continuity '" + c + "' (expected C0, G1 or C1)");
    }
    const auto one = shape.find("control_points");
    const auto many = shape.find("curves");
    if (bool(one) == bool(many))
        shape.fail("expected exactly one of \"control_points\" (one curve) and \"curves\" "
                   "(a list of them)");
    std::vector<JsonField> lists;
    if (one) {
        lists.push_back(*one);
    } else {
        if (many->size() == 0) many->fail("expected at least one curve");
        if (many->size() > 1000000) many->fail("more than 10^6 curves in one shape");
        for (size_t c = 0; c < many->size(); ++c) lists.push_back(many->at(c));
    }
    glm::mat4 m(1.0f);
    float scale = 1.0f;
    const auto transform = shape.find("transform");
    if (transform) m = read_similarity(*transform, "curves", scale, " (the tube's radius scales with it)");
    set.radius *= scale;
    std::string broken; // "curves[2] at join 3, ..." for the warning
    size_t broken_count = 0;
    for (const JsonField& list : lists) {
        const size_t n = list.size();
        if (n < 4 || (n - 1) % 3 != 0)
            list.fail("expected 3n + 1 control points (n cubics sharing their ends: 4, 7, 10, "
                      "...) but found " + std::to_string(n));
        std::vector<glm::vec3> points;
        points.reserve(n);
        for (size_t i = 0; i < n; ++i) {
            const glm::vec3 p = glm::vec3(m * glm::vec4(list.at(i).as_vec3(), 1.0f));
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                (transform ? *transform : list.at(i)).fail("the transformed point is not finite");
            points.push_back(p);
        }
        bool all_same = true;
        for (const glm::vec3& p : points) all_same = all_same && p == points[0];
        if (all_same) list.fail("degenerate curve: every control point is the same");
        for (size_t k : curve_joins_breaking(points, set.continuity)) {
            if (++broken_count <= 4)
                broken += (broken.empty() ? "" : ", ") + list.path() + " at join " +
                          std::to_string(k) + " (point " + std::to_string(3 * k) + ")";
        }
        set.curves.push_back(std::move(points));
    }
    if (!std::isfinite(set.radius) || !(set.radius > 0.0f))
        shape.get("radius").fail("the transformed radius is not a positive number");
    if (broken_count > 0)
        std::fprintf(stderr, "warning: %s: %s asks for %s joins, but %zu break it: %s%s\n",
                     shape.source().c_str(), shape.path().c_str(),
                     set.continuity == CurveContinuity::c1 ? "C1" : "G1", broken_count,
                     broken.c_str(), broken_count > 4 ? ", ..." : "");
    scene.bezier_curves.push_back(std::move(set));
}

void read_nurbs(const JsonField& shape, const MaterialLookup& material, Scene& scene) {
    NurbsSurface s;
    s.name = shape.find("name") ? shape.find("name")->as_string() : shape.path();
    s.material = material(shape.get("material"));
    if (auto t = shape.find("tessellation")) s.tessellation = read_tessellation(*t);
    const JsonField degree = shape.get("degree");
    if (degree.size() != 2) degree.fail("expected [degree in u, degree in v]");
    s.degree_u = uint32_t(degree.at(0).as_integer(1, kMaxNurbsDegree));
    s.degree_v = uint32_t(degree.at(1).as_integer(1, kMaxNurbsDegree));
    const JsonField rows = shape.get("control_points");
    if (rows.size() == 0) rows.fail("expected rows of control points (along v), each a row along u");
    s.count_v = uint32_t(std::min<size_t>(rows.size(), 1u << 20));
    s.count_u = uint32_t(std::min<size_t>(rows.at(0).size(), 1u << 20));
    if (s.count_v <= s.degree_v)
        rows.fail("degree " + std::to_string(s.degree_v) + " in v needs at least " +
                  std::to_string(s.degree_v + 1) + " rows of control points, but there are " +
                  std::to_string(s.count_v));
    if (s.count_u <= s.degree_u)
        rows.at(0).fail("degree " + std::to_string(s.degree_u) + " in u needs at least " +
                        std::to_string(s.degree_u + 1) + " control points per row, but there are " +
                        std::to_string(s.count_u));
    check_memory_budget(uint64_t(s.count_u) * s.count_v * sizeof(glm::vec4), "the control points",
                        rows.source(), rows.path(), rows.line(), rows.column());
    for (uint32_t j = 0; j < s.count_v; ++j) {
        const JsonField row = rows.at(j);
        if (row.size() != s.count_u)
            row.fail("expected " + std::to_string(s.count_u) + " control points (as in row 0) but found " +
                     std::to_string(row.size()));
        for (uint32_t i = 0; i < s.count_u; ++i) {
            const JsonField point = row.at(i);
            if (point.size() != 3 && point.size() != 4)
                point.fail("expected [x, y, z] or [x, y, z, weight]");
            glm::vec3 p(point.at(0).as_float(), point.at(1).as_float(), point.at(2).as_float());
            const float w = point.size() == 4 ? point.at(3).as_float_min(0.0f, false) : 1.0f;
            s.control_points.push_back(glm::vec4(w * p, w));
        }
    }
    s.knots_u = read_knots(shape.get("knots_u"), s.count_u, s.degree_u, "u");
    s.knots_v = read_knots(shape.get("knots_v"), s.count_v, s.degree_v, "v");
    if (auto t = shape.find("transform")) {
        // Affine, so it applies to the homogeneous points as they are: M (w p, w) = (w M p, w).
        const glm::mat4 m = read_transform(*t);
        for (glm::vec4& c : s.control_points) {
            c = m * c;
            if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z))
                t->fail("transformed control points are not finite");
        }
    }
    for (const glm::vec4& c : s.control_points)
        if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z))
            rows.fail("weighted control points are not finite");
    glm::vec3 first = glm::vec3(s.control_points[0]) / s.control_points[0].w;
    bool all_same = true;
    for (const glm::vec4& c : s.control_points)
        all_same = all_same && glm::vec3(c) / c.w == first;
    if (all_same) rows.fail("degenerate control net: every point is the same");
    scene.nurbs_surfaces.push_back(std::move(s));
}

void read_bezier_patch(const JsonField& shape, const MaterialLookup& material,
                       const std::string& base_dir, Scene& scene) {
    BezierPatchSet set;
    set.name = shape.find("name") ? shape.find("name")->as_string() : shape.path();
    set.material = material(shape.get("material"));
    if (auto t = shape.find("tessellation")) set.tessellation = read_tessellation(*t);
    const auto inline_patches = shape.find("patches");
    const auto file = shape.find("file");
    if (bool(inline_patches) == bool(file))
        shape.fail("expected exactly one of \"patches\" (arrays of 16 control points) and "
                   "\"file\" (a .bpt file)");
    if (inline_patches) {
        if (inline_patches->size() == 0) inline_patches->fail("expected at least one patch");
        for (size_t p = 0; p < inline_patches->size(); ++p) {
            const JsonField patch = inline_patches->at(p);
            if (patch.size() != 16)
                patch.fail("expected 16 control points (a bicubic patch's 4 × 4) but found " +
                           std::to_string(patch.size()));
            for (size_t i = 0; i < 16; ++i)
                set.control_points.push_back(patch.at(i).as_vec3());
            if (degenerate(set.control_points, p))
                patch.fail("degenerate control net: all 16 points are the same");
        }
    } else {
        const std::string& name = file->as_string();
        if (name.empty()) file->fail("expected a file name but found an empty string");
        const fs::path resolved =
            fs::path(name).is_absolute() ? fs::path(name) : fs::path(base_dir) / name;
        const std::string path = resolved.lexically_normal().string();
        std::error_code ec;
        if (!fs::is_regular_file(resolved, ec))
            file->fail("patch file '" + name + "' not found (looked for " + path + ")");
        try {
            set.control_points = read_bpt_file(path);
        } catch (const InputError& e) {
            file->fail(std::string("cannot read patch file: ") + e.what());
        }
        for (size_t p = 0; p < set.patch_count(); ++p)
            if (degenerate(set.control_points, p))
                file->fail(path + ": patch " + std::to_string(p) +
                           ": degenerate control net: all 16 points are the same");
    }
    if (auto t = shape.find("transform")) {
        const glm::mat4 m = read_transform(*t);
        for (glm::vec3& c : set.control_points) {
            c = glm::vec3(m * glm::vec4(c, 1.0f));
            if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z))
                t->fail("transformed control points are not finite");
        }
    }
    scene.bezier_patches.push_back(std::move(set));
}

} // namespace lantern::scene_json
