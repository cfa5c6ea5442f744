// Bad scene files: each must be rejected with the file, the JSON path and the line:column
// of the offending value, and a message that says what was expected.
#include "scene/loader.h"

#include "scene_test_util.h"

#include <filesystem>

using namespace lantern;
using lantern::test::check_scene_error;
using lantern::test::check_scene_error_at;
using lantern::test::expect_input_error;
using lantern::test::scene_fixture;

namespace {

const std::string materials =
    R"("materials": {"white": {"type": "diffuse"}, "red": {"type": "diffuse"}})";

std::string with_shape(const std::string& shape) {
    return "{" + materials + R"(, "shapes": [)" + shape + "]}";
}

const std::string quad_corners = R"("corners": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])";

} // namespace

TEST_CASE("errors: malformed JSON", "[errors]") {
    check_scene_error(R"({"film": {"width": 1)", "", 1, 21,
                      "expected ',' or '}' but found end of input");
    check_scene_error(R"({"film": {"width": 1,}})", "", 1, 22,
                      "expected a string key but found '}'");
    check_scene_error(R"({"background": [1, 1, 1,]})", "", 1, 25, "expected a value but found ']'");
    check_scene_error_at(R"({"film": {"spp": 1e999}})", "", "1e999", "out of range");
    check_scene_error_at(R"({"film": {"spp": 1}, "film": {}})", "", "\"film\": {}",
                         "duplicate key 'film'");
    check_scene_error("[]", "", 1, 1, "expected an object but found an array");
}

TEST_CASE("errors: unknown keys name the key and suggest the intended one", "[errors]") {
    check_scene_error_at(R"({"shape": []})", "shape", "\"shape\"",
                         "unknown key 'shape' (did you mean 'shapes'?)");
    check_scene_error_at(R"({"camera": {"positon": [0, 0, 0]}})", "camera.positon", "\"positon\"",
                         "unknown key 'positon' (did you mean 'position'?)");
    check_scene_error_at(R"({"film": {"samples": 4}})", "film.samples", "\"samples\"",
                         "expected one of: width, height, resolution, spp, seed");
    check_scene_error_at("{" + materials.substr(0, materials.size() - 1) +
                             R"(, "blue": {"type": "diffuse", "colour": [0, 0, 1]}}})",
                         "materials.blue.colour", "\"colour\"", "unknown key 'colour'");
    check_scene_error_at(with_shape(R"({"type": "quad", "material": "white", "corner": []})"),
                         "shapes[0].corner", "\"corner\"", "did you mean 'corners'?");
    check_scene_error_at(with_shape(R"({"type": "quad", "material": "white", )" + quad_corners +
                                    R"(, "transform": {"translation": [0, 0, 1]}})"),
                         "shapes[0].transform.translation", "\"translation\"",
                         "did you mean 'translate'?");
}

TEST_CASE("errors: materials", "[errors]") {
    check_scene_error_at(R"({"materials": {"white": {"type": "glossy"}}})", "materials.white.type",
                         "\"glossy\"",
                         "unknown material type 'glossy' (expected one of: diffuse, phong, "
                         "metal_rough, mirror, glass, gooch)");
    check_scene_error_at(R"({"materials": {"white": {"albedo": [1, 1, 1]}}})", "materials.white",
                         "{\"albedo\"", "missing required key 'type'");
    check_scene_error_at(
        R"({"materials": {"white": {"type": "diffuse", "albedo": [0.5, 1.5, 0.5]}}})",
        "materials.white.albedo[1]", "1.5", "expected a number in [0, 1] but found 1.5");
    check_scene_error_at(R"({"materials": {"white": {"type": "diffuse", "albedo": [0.5, 0.5]}}})",
                         "materials.white.albedo", "[0.5",
                         "expected an array of 3 numbers but found 2 elements");
    check_scene_error_at(R"({"materials": {"w": {"type": "diffuse", "emission": [0, -1, 0]}}})",
                         "materials.w.emission[1]", "-1", "expected a number >= 0");
    check_scene_error_at(R"({"materials": {"w": {"type": "diffuse", "two_sided": 1}}})",
                         "materials.w.two_sided", "1}",
                         "expected true or false but found a number");
    check_scene_error_at(R"({"materials": {"my mat": {"type": 3}}})", "materials[\"my mat\"].type",
                         "3", "expected a string but found a number");
    check_scene_error_at(R"({"materials": [1]})", "materials", "[1]",
                         "expected an object but found an array");
}

TEST_CASE("errors: shapes", "[errors]") {
    check_scene_error_at(
        with_shape(R"({"type": "quad", "material": "whit", )" + quad_corners + "}"),
        "shapes[0].material", "\"whit\"", "unknown material 'whit' (defined: white, red)");
    check_scene_error_at(
        R"({"shapes": [{"type": "sphere", "material": "x", "center": [0, 0, 0], "radius": 1}]})",
        "shapes[0].material", "\"x\"", "unknown material 'x' (no materials are defined)");
    check_scene_error_at(
        with_shape(R"({"type": "cube", "material": "white"})"), "shapes[0].type", "\"cube\"",
        "unknown shape type 'cube' (expected one of: sphere, quad, triangle, mesh, csg, bezier_patch, nurbs, implicit, bezier_curve)");
    check_scene_error_at(with_shape(R"({"material": "white"})"), "shapes[0]", "{\"material\"",
                         "missing required key 'type'");
    check_scene_error_at(with_shape(R"({"type": "quad", )" + quad_corners + "}"), "shapes[0]",
                         "{\"type\": \"quad\"", "missing required key 'material'");
    check_scene_error_at(
        with_shape(
            R"({"type": "quad", "material": "white", "corners": [[0, 0, 0], [1, 0, 0], [1, 1, 0]]})"),
        "shapes[0].corners", "[[", "expected an array of 4 points but found 3 elements");
    check_scene_error_at(
        with_shape(
            R"({"type": "triangle", "material": "white", "vertices": [[0, 0, 0], [1, 0], [1, 1, 0]]})"),
        "shapes[0].vertices[1]", "[1, 0]", "expected an array of 3 numbers but found 2 elements");
    check_scene_error_at(
        with_shape(
            R"({"type": "triangle", "material": "white", "vertices": [[0, 0, 0], [1, "0", 0], [1, 1, 0]]})"),
        "shapes[0].vertices[1][1]", "\"0\"", "expected a number but found a string");
    check_scene_error_at(
        with_shape(R"({"type": "sphere", "material": "red", "center": [0, 0, 0], "radius": 0})"),
        "shapes[0].radius", "0}", "expected a number > 0 but found 0");
    check_scene_error_at(R"({"shapes": {}})", "shapes", "{}",
                         "expected an array but found an object");
}

TEST_CASE("errors: transforms", "[errors][transform]") {
    auto sphere = [](const std::string& transform) {
        return with_shape(
            R"({"type": "sphere", "material": "red", "center": [0, 0, 0], "radius": 1, "transform": )" +
            transform + "}");
    };
    check_scene_error_at(sphere(R"({"scale": [1, 2, 1]})"), "shapes[0].transform", "{\"scale\"",
                         "spheres accept only a uniform scale, rotation and translation");
    check_scene_error_at(
        sphere(R"({"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1]})"),
        "shapes[0].transform", "{\"matrix\"", "spheres accept only");
    check_scene_error_at(
        sphere(
            R"({"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], "translate": [1, 0, 0]})"),
        "shapes[0].transform.translate", "\"translate\"",
        "'translate' cannot be combined with 'matrix'");
    check_scene_error_at(sphere(R"({"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]})"),
                         "shapes[0].transform.matrix", "[1, 0", "expected an array of 16 numbers");
    check_scene_error_at(sphere(R"({"matrix": [1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]})"),
                         "shapes[0].transform.matrix", "[1, 0", "expected an affine matrix");
    check_scene_error_at(sphere(R"({"scale": 0})"), "shapes[0].transform.scale", "0}",
                         "expected a nonzero scale");
    check_scene_error_at(sphere(R"({"rotate": 90})"), "shapes[0].transform.rotate", "90",
                         "expected an array of 3 numbers but found a number");
    // Finite inputs can still overflow once multiplied.
    check_scene_error_at(
        with_shape(
            R"({"type": "triangle", "material": "white", "vertices": [[1e38, 0, 0], [0, 1, 0], [0, 0, 1]], "transform": {"scale": 1e10}})"),
        "shapes[0].transform", "{\"scale\"", "not finite");
}

TEST_CASE("errors: camera", "[errors][camera]") {
    check_scene_error_at(R"({"camera": {"direction": [0, 0, 1], "look_at": [0, 0, 5]}})",
                         "camera.look_at", "\"look_at\"",
                         "'look_at' cannot be combined with 'direction'");
    check_scene_error_at(R"({"camera": {"plane_distance": 2, "fov": 40}})", "camera.fov", "\"fov\"",
                         "'fov' cannot be combined with 'plane_distance'");
    check_scene_error_at(R"({"camera": {"direction": [0, 1, 0]}})", "camera.direction", "[0, 1, 0]",
                         "up must not be parallel to the viewing direction");
    check_scene_error_at(R"({"camera": {"direction": [0, 0, 1], "up": [0, 0, -2]}})", "camera.up",
                         "[0, 0, -2]", "up must not be parallel");
    check_scene_error_at(R"({"camera": {"direction": [0, 0, 0]}})", "camera.direction", "[0, 0, 0]",
                         "expected a nonzero vector");
    check_scene_error_at(R"({"camera": {"position": [1, 2, 3], "look_at": [1, 2, 3]}})",
                         "camera.look_at", "[1, 2, 3]}", "look_at coincides with the position");
    check_scene_error_at(R"({"camera": {"fov": 180}})", "camera.fov", "180", "in (0, 180)");
    check_scene_error_at(R"({"camera": {"fov": 0}})", "camera.fov", "0}", "in (0, 180)");
    check_scene_error_at(R"({"camera": {"plane_distance": -1}})", "camera.plane_distance", "-1",
                         "expected a number > 0");
    check_scene_error_at(R"({"camera": {"aperture_radius": -0.5}})", "camera.aperture_radius",
                         "-0.5", "expected a number >= 0");
    check_scene_error_at(R"({"camera": {"focus_distance": 0}})", "camera.focus_distance", "0}",
                         "expected a number > 0");
    check_scene_error_at(R"({"camera": {"position": [0, 0, 1e39]}})", "camera.position[2]", "1e39",
                         "single-precision range");
}

TEST_CASE("errors: film and integrator", "[errors]") {
    check_scene_error_at(R"({"film": {"width": 0}})", "film.width", "0}",
                         "expected an integer in [1, 16384] but found 0");
    check_scene_error_at(R"({"film": {"height": 16385}})", "film.height", "16385",
                         "expected an integer in [1, 16384]");
    check_scene_error_at(R"({"film": {"resolution": [0, 256]}})", "film.resolution[0]", "0,",
                         "in [1, 16384]");
    check_scene_error_at(R"({"film": {"resolution": [256]}})", "film.resolution", "[256]",
                         "expected an array of 2 integers");
    check_scene_error_at(R"({"film": {"resolution": [256, 256], "width": 256}})", "film.resolution",
                         "\"resolution\"", "'resolution' cannot be combined with 'width'");
    check_scene_error_at(R"({"film": {"spp": -4}})", "film.spp", "-4",
                         "expected an integer in [1, 1000000] but found -4");
    check_scene_error_at(R"({"film": {"spp": 1.5}})", "film.spp", "1.5",
                         "expected an integer but found 1.5");
    check_scene_error_at(R"({"film": {"width": "256"}})", "film.width", "\"256\"",
                         "expected a number but found a string");
    check_scene_error_at(R"({"film": {"seed": 4294967296}})", "film.seed", "4294967296",
                         "in [0, 4294967295]");
    check_scene_error_at(R"({"film": {"seed": -1}})", "film.seed", "-1", "in [0, 4294967295]");
    check_scene_error_at(R"({"integrator": 3})", "integrator", "3",
                         "expected a string or an object but found a number");
    check_scene_error_at(R"({"integrator": ["path"]})", "integrator", "[",
                         "expected a string or an object but found an array");
    check_scene_error_at(R"({"integrator": {"type": "path", "max_depth": 0}})",
                         "integrator.max_depth", "0}", "expected an integer in [1, 1024]");
    check_scene_error_at(R"({"integrator": {"type": "path", "depth": 4}})", "integrator.depth",
                         "\"depth\"", "did you mean 'max_depth'?");
    check_scene_error_at(R"({"integrator": ""})", "integrator", "\"\"",
                         "expected an integrator name");
    check_scene_error_at(R"({"background": [0, -0.1, 0]})", "background[1]", "-0.1",
                         "expected a number >= 0");
    check_scene_error_at(R"({"description": 7})", "description", "7", "expected a string");
}

TEST_CASE("errors: lights", "[errors]") {
    check_scene_error_at(
        R"({"lights": [{"type": "area", "position": [0, 0, 0]}]})", "lights[0].type", "\"area\"",
        "unsupported light type 'area' (expected one of: point, spot, directional; area lights "
        "are shapes");
    check_scene_error_at(R"({"lights": [{"type": "point"}]})", "lights[0]", "{\"type\"",
                         "missing required key 'position'");
    check_scene_error_at(
        R"({"lights": [{"type": "point", "position": [0, 0, 0], "intensity": -1}]})",
        "lights[0].intensity", "-1", "expected a number >= 0");
    check_scene_error_at(R"({"lights": [{"type": "point", "position": [0, 0, 0], "power": 1}]})",
                         "lights[0].power", "\"power\"", "unknown key 'power'");
}

TEST_CASE("errors: referenced model files", "[errors][gltf]") {
    SECTION("a missing model names the file, at the path of \"file\"") {
        InputError e =
            expect_input_error([] { load_scene_file(scene_fixture("missing-mesh.json")); });
        INFO(e.what());
        CHECK(e.file == scene_fixture("missing-mesh.json"));
        CHECK(e.json_path == "shapes[1].file");
        CHECK(e.line == 6);
        CHECK(e.column == 31);
        CHECK_THAT(std::string(e.what()), Catch::Contains("no-such-model.glb"));
        CHECK_THAT(std::string(e.what()),
                   Catch::Contains("missing-mesh.json:6:31: at shapes[1].file: "));
    }
    SECTION("a broken model names both files") {
        InputError e =
            expect_input_error([] { load_scene_file(scene_fixture("broken-mesh.json")); });
        INFO(e.what());
        CHECK(e.json_path == "shapes[0].file");
        CHECK(e.line == 3);
        CHECK(e.column == 31);
        CHECK_THAT(std::string(e.what()), Catch::Contains("broken-mesh.json:3:31"));
        CHECK_THAT(std::string(e.what()), Catch::Contains("bad-accessor.gltf"));
        CHECK_THAT(std::string(e.what()), Catch::Contains("does not fit"));
    }
    SECTION("only glTF models can be referenced") {
        check_scene_error_at(with_shape(R"({"type": "mesh", "file": "bunny.fbx"})"),
                             "shapes[0].file", "\"bunny.fbx\"",
                             "expected a .gltf, .glb, .obj, .ply or .stl file but found 'bunny.fbx'");
        check_scene_error_at(
            with_shape(R"({"type": "mesh", "file": "quad.gltf", "material": "blue"})"),
            "shapes[0].material", "\"blue\"", "unknown material 'blue'");
    }
}

TEST_CASE("errors: scene files that cannot be read", "[errors]") {
    std::string missing = scene_fixture("no-such-scene.json");
    InputError e = expect_input_error([&] { load_scene_file(missing); });
    CHECK(e.file == missing);
    CHECK_THAT(std::string(e.what()), Catch::StartsWith(missing + ": cannot open file"));

    std::string dir_path = lantern::test::temp_dir("scene-dir") + "/dir.json";
    std::filesystem::create_directory(dir_path);
    InputError dir = expect_input_error([&] { load_scene_file(dir_path); });
    CHECK_THAT(dir.what_is_wrong, Catch::Contains("cannot open file"));

    InputError ext = expect_input_error([] { load_scene_file(scene_fixture("quad.fbx")); });
    CHECK_THAT(ext.what_is_wrong,
               Catch::Contains("unknown scene file type '.fbx' (expected .json, .gltf, .glb, "
                               ".obj, .ply or .stl)"));

    // Errors in a file carry its name and the place inside it.
    std::string tmp = lantern::test::temp_dir("scene-bad") + "/typo.json";
    lantern::test::write_file(tmp, "{\n  \"film\": {\n    \"spp\": 0\n  }\n}\n");
    InputError bad = expect_input_error([&] { load_scene_file(tmp); });
    CHECK(std::string(bad.what()) ==
          tmp + ":3:12: at film.spp: expected an integer in [1, 1000000] but found 0");
}
