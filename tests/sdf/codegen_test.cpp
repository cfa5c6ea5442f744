// SDF code generation (engine/sdf/codegen.cpp) for what a scene file may put in it: the
// generated file must compile whatever the objects are named.
#include "scene/loader.h"
#include "sdf/codegen.h"
#include "vk/shader_compiler.h"

#include <catch2/catch.hpp>

#include <stdexcept>

using namespace lantern;

TEST_CASE("sdf codegen: object names with line breaks, backslashes or non-ASCII stay in "
          "their comment",
          "[sdf]") {
    // fuzz_sdf's find: a carriage return in a name ended the comment that carries it, and
    // the rest of the name became code (fuzz/regressions/sdf/).
    Scene scene = load_scene_json(R"({"materials": {"m": {"type": "diffuse"}}, "sdf": [
        {"name": "octa\rhedron", "material": "m", "root": {"type": "sphere", "radius": 1}},
        {"name": "two\nlines", "material": "m", "root": {"type": "sphere", "radius": 1}},
        {"name": "ends in a backslash\\", "material": "m", "root": {"type": "sphere", "radius": 1}},
        {"name": "na\u00efve \u2028 sep", "material": "m", "root": {"type": "sphere", "radius": 1}}]})",
                                  "names.json", "");
    const std::string glsl = sdf::scene_glsl(scene.sdf_objects);
    CHECK(glsl.find('\r') == std::string::npos);
    CHECK(glsl.find("// object 0: octa?hedron\n") != std::string::npos);
    CHECK(glsl.find("// object 2: ends in a backslash?\n") != std::string::npos);
    CHECK_NOTHROW(vk::compile_kernel("kernels/sdf_eval.comp", {{sdf::kGeneratedInclude, glsl}}));
}
