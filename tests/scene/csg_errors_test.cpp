// Bad CSG trees in scene JSON (engine/scene/json_csg.cpp): each is refused with its JSON
// path. In test_scene, so that tools/sanitize-check.sh runs them under ASan and UBSan.
#include "scene_test_util.h"

#include <catch2/catch.hpp>

#include <string>

using lantern::test::check_scene_error_at;

TEST_CASE("csg errors: bad trees name their JSON path", "[csg][errors]") {
    auto with_csg = [](const std::string& root) {
        return R"({"materials": {"m": {"type": "diffuse"}}, "shapes": [{"type": "csg", "material": "m", "root": )" +
               root + "}]}";
    };
    check_scene_error_at(with_csg(R"({"type": "smooth_union", "radius": 1})"),
                         "shapes[0].root.type", "\"smooth_union\"",
                         "unknown CSG node type 'smooth_union'");
    check_scene_error_at(
        with_csg(R"({"type": "union", "children": [{"type": "sphere", "radius": 0}, {"type": "sphere", "radius": 1}]})"),
        "shapes[0].root.children[0].radius", "0}", "expected a number > 0");
    check_scene_error_at(
        with_csg(R"({"type": "intersection", "children": [{"type": "sphere", "radius": 1}, {"type": "box", "half_size": [1, 1, 1], "transform": {"translate": [5, 0, 0]}}]})"),
        "shapes[0].root", "{\"type\": \"intersection\"", "this intersection is empty");
    check_scene_error_at(with_csg(R"({"type": "cylinder", "radius": 1})"), "shapes[0].root",
                         "{\"type\": \"cylinder\"", "this tree is unbounded");
    check_scene_error_at(
        with_csg(R"({"type": "union", "transform": {"scale": 1e-13}, "children": [{"type": "sphere", "radius": 1},
                     {"type": "union", "transform": {"scale": 1e-13}, "children": [{"type": "sphere", "radius": 1},
                       {"type": "sphere", "radius": 1, "transform": {"scale": 1e-14}}]}]})"),
        "shapes[0].root.children[1].children[1].transform", "{\"scale\": 1e-14}",
        "out of floating-point range");
    check_scene_error_at(with_csg(R"({"type": "box", "half_size": [1, -1, 1]})"),
                         "shapes[0].root.half_size", "[1, -1, 1]", "expected three numbers > 0");
    check_scene_error_at(with_csg(R"({"type": "sphere", "radius": 1, "material": "gold"})"),
                         "shapes[0].root.material", "\"gold\"", "unknown material 'gold'");
    check_scene_error_at(with_csg(R"({"type": "sphere", "radius": 1, "size": 2})"),
                         "shapes[0].root.size", "\"size\"", "unknown key 'size'");
    std::string many = R"({"type": "union", "children": [)";
    for (int i = 0; i < 16; ++i)
        many += R"({"type": "sphere", "radius": 0.5}, )";
    many += R"({"type": "sphere", "radius": 0.25}]})";
    // The 17th solid is the one refused.
    check_scene_error_at(with_csg(many), "shapes[0].root.children[16]",
                         R"({"type": "sphere", "radius": 0.25})",
                         "more than 16 solids in one CSG shape");
}
