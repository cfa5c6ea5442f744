// A "bezier_patch" shape (docs/patches.md): bicubic Bezier patches given inline ("patches":
// arrays of 16 control points) or by a .bpt file ("file"), placed by "transform" (applied
// to the control points, which moves the surface exactly: a Bezier patch is affine
// invariant), and cut into triangles when the scene is prepared, as "tessellation" says.
#include "scene/json_patches.h"
#include "scene/json_scene.h"

#include "core/error.h"
#include "scene/bpt_file.h"

#include <cmath>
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

} // namespace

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
