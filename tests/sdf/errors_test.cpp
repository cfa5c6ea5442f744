// Malformed SDF objects: each is rejected with the JSON path of the bad node or value.
#include "scene/scene_test_util.h"

using namespace lantern;
using lantern::test::check_scene_error_at;

namespace {

std::string with_sdf(const std::string& object) {
    return R"({"materials": {"m": {"type": "diffuse"}}, "sdf": [)" + object + "]}";
}

} // namespace

TEST_CASE("sdf errors: bad nodes name their JSON path", "[sdf][errors]") {
    check_scene_error_at(with_sdf(R"({"material": "m", "root": {"type": "blob"}})"),
                         "sdf[0].root.type", "\"blob\"", "unknown SDF node type 'blob'");
    check_scene_error_at(
        with_sdf(
            R"({"material": "m", "root": {"type": "union", "children": [{"type": "sphere", "radius": 1}, {"type": "sphere", "radius": -1}]}})"),
        "sdf[0].root.children[1].radius", "-1", "expected a number > 0");
    check_scene_error_at(with_sdf(R"({"material": "m", "root": {"type": "union"}})"), "sdf[0].root",
                         "{\"type\": \"union\"}", "missing required key 'children'");
    check_scene_error_at(
        with_sdf(
            R"({"material": "m", "root": {"type": "difference", "children": [{"type": "sphere", "radius": 1}]}})"),
        "sdf[0].root.children", "[{\"type\": \"sphere\", \"radius\": 1}]}",
        "expected at least two child nodes");
    check_scene_error_at(
        with_sdf(R"({"material": "m", "root": {"type": "sphere", "radius": 1, "size": 2}})"),
        "sdf[0].root.size", "\"size\"", "unknown key 'size'");
    check_scene_error_at(
        with_sdf(
            R"({"material": "m", "root": {"type": "sphere", "radius": 1, "material": "gold"}})"),
        "sdf[0].root.material", "\"gold\"", "unknown material 'gold'");
    check_scene_error_at(
        with_sdf(
            R"({"material": "m", "root": {"type": "twist", "rate": 1, "child": {"type": "box", "half_size": [1, 0, 1]}}})"),
        "sdf[0].root.child.half_size", "[1, 0, 1]", "expected three numbers > 0");
    check_scene_error_at(
        with_sdf(
            R"({"material": "m", "root": {"type": "rounded_box", "half_size": [1, 0.2, 1], "radius": 0.5}})"),
        "sdf[0].root.radius", "0.5", "no larger than the smallest half_size");
    check_scene_error_at(
        with_sdf(
            R"({"material": "m", "root": {"type": "bezier", "points": [[0, 0, 0], [1, 1, 1]], "radius": 0.1}})"),
        "sdf[0].root.points", "[[0", "expected four control points");
}

TEST_CASE("sdf errors: unbounded objects need bounds, and objects need a material",
          "[sdf][errors]") {
    check_scene_error_at(
        with_sdf(
            R"({"material": "m", "root": {"type": "repeat", "period": [2, 0, 2], "child": {"type": "sphere", "radius": 0.5}}})"),
        "sdf[0]", "{\"material\"", "unbounded");
    check_scene_error_at(with_sdf(R"({"root": {"type": "sphere", "radius": 1}})"), "sdf[0]",
                         "{\"root\"", "missing required key 'material'");
    check_scene_error_at(
        with_sdf(
            R"({"material": "m", "bounds": {"min": [1, 1, 1], "max": [0, 2, 2]}, "root": {"type": "plane", "normal": [0, 1, 0]}})"),
        "sdf[0].bounds", "{\"min\"", "expected min < max");
    check_scene_error_at(
        with_sdf(
            R"({"material": "m", "normals": "sobel", "root": {"type": "sphere", "radius": 1}})"),
        "sdf[0].normals", "\"sobel\"", "unknown normals 'sobel'");
}
