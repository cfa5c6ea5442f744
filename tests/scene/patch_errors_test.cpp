// Bad Bezier patch shapes and .bpt files (engine/scene/json_patches.cpp, bpt_file.cpp): each
// is refused with its JSON path, or its file and line. In test_scene, so that
// tools/sanitize-check.sh runs them under ASan and UBSan.
#include "scene_test_util.h"

#include "scene/bpt_file.h"

#include <catch2/catch.hpp>

#include <string>

using namespace lantern;
using lantern::test::check_scene_error_at;

namespace {

std::string patch_points(float x_offset = 0.0f) {
    std::string s = "[";
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i)
            s += std::string(i || j ? ", " : "") + "[" + std::to_string(i + x_offset) + ", " +
                 std::to_string(j) + ", 0]";
    return s + "]";
}

std::string with_shape(const std::string& body) {
    return R"({"materials": {"m": {"type": "diffuse"}}, "shapes": [{"type": "bezier_patch", "material": "m", )" +
           body + "}]}";
}

std::string bpt_patch(const std::string& degrees = "3 3") {
    std::string s = degrees + "\n";
    for (int k = 0; k < 16; ++k)
        s += std::to_string(k % 4) + " " + std::to_string(k / 4) + " 0\n";
    return s;
}

void check_bpt_error(const std::string& text, int line, int column, const std::string& message) {
    INFO("file:\n" << text);
    InputError e = test::expect_input_error([&] { parse_bpt(text, "bad.bpt"); });
    INFO("error: " << e.what());
    CHECK(e.file == "bad.bpt");
    CHECK(e.line == line);
    CHECK(e.column == column);
    CHECK_THAT(e.what_is_wrong, Catch::Contains(message));
}

} // namespace

TEST_CASE("patch errors: bad bezier_patch shapes name their JSON path", "[patch][errors]") {
    // A good one loads, with its points in order.
    Scene ok = load_scene_json(with_shape(R"("patches": [)" + patch_points() + "]"), "ok.json", "");
    REQUIRE(ok.bezier_patches.size() == 1);
    CHECK(ok.bezier_patches[0].patch_count() == 1);
    CHECK(ok.bezier_patches[0].control_points[5] == glm::vec3(1, 1, 0));

    check_scene_error_at(with_shape(R"("patches": [[[0, 0, 0], [1, 0, 0]]])"), "shapes[0].patches[0]",
                         "[[0, 0, 0], [1", "expected 16 control points");
    std::string same = "[";
    for (int k = 0; k < 16; ++k) same += std::string(k ? ", " : "") + "[1, 2, 3]";
    same += "]";
    check_scene_error_at(with_shape(R"("patches": [)" + patch_points() + ", " + same + "]"),
                         "shapes[0].patches[1]", "[[1, 2, 3]", "degenerate control net");
    check_scene_error_at(with_shape(R"("patches": [])"), "shapes[0].patches", "[]}",
                         "expected at least one patch");
    check_scene_error_at(with_shape(R"("name": "p")"), "shapes[0]", "{\"type\": \"bezier_patch\"",
                         "expected exactly one of \"patches\"");
    check_scene_error_at(with_shape(R"("file": "a.bpt", "patches": [)" + patch_points() + "]"),
                         "shapes[0]", "{\"type\": \"bezier_patch\"", "expected exactly one of");
    check_scene_error_at(with_shape(R"("file": "missing.bpt")"), "shapes[0].file", "\"missing.bpt\"",
                         "patch file 'missing.bpt' not found");
    const std::string p = R"("patches": [)" + patch_points() + "], ";
    check_scene_error_at(with_shape(p + R"("tessellation": {"pixels": 0.5, "segments": 4})"),
                         "shapes[0].tessellation", "{\"pixels\"", "expected exactly one of");
    check_scene_error_at(with_shape(p + R"("tessellation": {"pixels": 0})"),
                         "shapes[0].tessellation.pixels", "0}", "expected a number > 0");
    check_scene_error_at(with_shape(p + R"("tessellation": {"segments": 1})"),
                         "shapes[0].tessellation.segments", "1}", "expected an integer");
    check_scene_error_at(with_shape(p + R"("tessellation": {"segments": 4096})"),
                         "shapes[0].tessellation.segments", "4096", "expected an integer");
    check_scene_error_at(with_shape(p + R"("tessellation": {"segments": 4, "max_segments": 8})"),
                         "shapes[0].tessellation.max_segments", "8}", "bounds the adaptive modes");
    check_scene_error_at(with_shape(p + R"("tessellation": {"tolerance": 0.1, "levels": 3})"),
                         "shapes[0].tessellation.levels", "\"levels\"", "unknown key 'levels'");
    check_scene_error_at(with_shape(p + R"("transform": {"scale": 3e38})"),
                         "shapes[0].transform", "{\"scale\"", "not finite");
}

TEST_CASE("patch errors: bad .bpt files name their line", "[patch][errors]") {
    CHECK(parse_bpt("# a comment\n1\n" + bpt_patch(), "ok.bpt").size() == 16);
    check_bpt_error("", 1, 1, "expected the number of patches but the file ends");
    check_bpt_error("two\n", 1, 1, "expected the number of patches (a whole number) but found 'two'");
    check_bpt_error("-1\n", 1, 1, "a whole number");
    check_bpt_error("0\n", 1, 1, "expected at least one patch");
    check_bpt_error("1000000000\n3 3\n", 1, 1, "too short to hold them");
    check_bpt_error("1\n" + bpt_patch("3 2"), 2, 3, "only bicubic patches (3 3) are read");
    std::string short_patch = bpt_patch();
    short_patch.resize(short_patch.size() - 6); // the last point loses its y and z
    check_bpt_error("1\n" + short_patch, 18, 1, "but the file ends");
    std::string bad_number = bpt_patch();
    bad_number.replace(bad_number.find("1 0 0"), 5, "1 nan 0");
    check_bpt_error("1\n" + bad_number, 4, 3, "(a finite number) but found 'nan'");
    check_bpt_error("1\n" + bpt_patch() + "3 3\n", 19, 1, "unexpected text after the last of the 1 patches");
}

TEST_CASE("patch errors: bad nurbs shapes name their JSON path", "[nurbs][errors]") {
    // A bilinear 2 × 2 patch, then one thing wrong at a time.
    auto nurbs = [](const std::string& degree, const std::string& knots_u, const std::string& knots_v,
                    const std::string& points) {
        return R"({"materials": {"m": {"type": "diffuse"}}, "shapes": [{"type": "nurbs", "material": "m", )" +
               std::string("\"degree\": ") + degree + ", \"knots_u\": " + knots_u +
               ", \"knots_v\": " + knots_v + ", \"control_points\": " + points + "}]}";
    };
    const std::string grid = "[[[0, 0, 0], [1, 0, 0]], [[0, 1, 0], [1, 1, 0.5, 2]]]";
    Scene ok = load_scene_json(nurbs("[1, 1]", "[0, 0, 1, 1]", "[0, 0, 1, 1]", grid), "ok.json", "");
    REQUIRE(ok.nurbs_surfaces.size() == 1);
    CHECK(ok.nurbs_surfaces[0].control_points[3] == glm::vec4(2, 2, 1, 2)); // (w x, w y, w z, w)

    check_scene_error_at(nurbs("[2, 1]", "[0, 0, 0, 1, 1]", "[0, 0, 1, 1]", grid),
                         "shapes[0].control_points[0]", "[[0, 0, 0], [1, 0, 0]]",
                         "degree 2 in u needs at least 3 control points per row, but there are 2");
    check_scene_error_at(nurbs("[1, 8]", "[0, 0, 1, 1]", "[0, 0, 1, 1]", grid),
                         "shapes[0].degree[1]", "8]", "expected an integer");
    check_scene_error_at(nurbs("[1, 1]", "[0, 0, 1]", "[0, 0, 1, 1]", grid), "shapes[0].knots_u",
                         "[0, 0, 1]", "expected 4 knots (2 control points along u + degree 1 + 1) but found 3");
    check_scene_error_at(nurbs("[1, 1]", "[0, 0, 1, 1]", "[0, 1, 0.5, 1]", grid),
                         "shapes[0].knots_v[2]", "0.5", "knots must not decrease");
    check_scene_error_at(nurbs("[1, 1]", "[0, 1, 1, 2]", "[0, 0, 1, 1]", grid), "shapes[0].knots_u",
                         "[0, 1, 1, 2]", "the domain [knot 1, knot 2] is empty");
    check_scene_error_at(nurbs("[1, 1]", "[0, 0, 1, 1]", "[0, 0, 1, 1]",
                               "[[[0, 0, 0], [1, 0, 0, 0]], [[0, 1, 0], [1, 1, 0]]]"),
                         "shapes[0].control_points[0][1][3]", "0]]", "expected a number > 0");
    check_scene_error_at(nurbs("[1, 1]", "[0, 0, 1, 1]", "[0, 0, 1, 1]",
                               "[[[0, 0, 0], [1, 0, 0]], [[0, 1, 0]]]"),
                         "shapes[0].control_points[1]", "[[0, 1, 0]]]", "expected 2 control points (as in row 0)");
    check_scene_error_at(nurbs("[1, 1]", "[0, 0, 1, 1]", "[0, 0, 1, 1]",
                               "[[[1, 1, 1], [1, 1, 1]], [[1, 1, 1], [1, 1, 1]]]"),
                         "shapes[0].control_points", "[[[1, 1, 1]", "degenerate control net");
}

TEST_CASE("patch errors: bad implicit shapes name their JSON path", "[implicit][errors]") {
    auto implicit = [](const std::string& body) {
        return R"({"materials": {"m": {"type": "diffuse"}}, "shapes": [{"type": "implicit", "material": "m", )" +
               body + "}]}";
    };
    const std::string ball = R"("balls": [{"center": [0, 0, 0], "radius": 1}])";
    Scene ok = load_scene_json(implicit(R"("threshold": 0.5, )" + ball), "ok.json", "");
    REQUIRE(ok.implicit_surfaces.size() == 1);
    CHECK(ok.implicit_surfaces[0].resolution == 128);
    check_scene_error_at(implicit(R"("threshold": 1.5, )" + ball), "shapes[0].threshold", "1.5",
                         "no surface: the field is at most 1.000000");
    check_scene_error_at(implicit(R"("threshold": 0.5, "field": "wyvill", )" + ball), "shapes[0].field",
                         "\"wyvill\"", "unknown implicit field 'wyvill'");
    check_scene_error_at(implicit(R"("threshold": 0.5, "resolution": 100, )" + ball),
                         "shapes[0].resolution", "100", "expected a power of two");
    check_scene_error_at(implicit(R"("threshold": 0.5, "balls": [])"), "shapes[0].balls", "[]",
                         "expected at least one ball");
    check_scene_error_at(implicit(R"("threshold": 0.5, "balls": [{"center": [0, 0, 0], "radius": 0}])"),
                         "shapes[0].balls[0].radius", "0}", "expected a number > 0");
    check_scene_error_at(implicit(R"("threshold": 0.5, "transform": {"scale": [1, 2, 1]}, )" + ball),
                         "shapes[0].transform", "{\"scale\"", "only a uniform scale");
}
