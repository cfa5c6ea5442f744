// The radiosity keys of the scene's integrator object, and the errors bad ones give.
#include "core/error.h"
#include "scene/loader.h"

#include <catch2/catch.hpp>

using namespace lantern;

namespace {

std::string scene_with(const std::string& integrator) {
    return R"({"integrator": )" + integrator + R"(,
  "materials": {"w": {"type": "diffuse", "emission": [1, 1, 1]}},
  "shapes": [{"type": "quad", "material": "w",
              "corners": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]}]})";
}

InputError error_of(const std::string& integrator) {
    try {
        load_scene_json(scene_with(integrator), "test.json", ".");
    } catch (const InputError& e) {
        return e;
    }
    FAIL("expected an InputError");
    return InputError("unreachable");
}

} // namespace

TEST_CASE("radiosity settings: every key is read from the integrator object") {
    Scene s = load_scene_json(scene_with(R"({"type": "radiosity", "patch_size": 0.25,
        "solver": "progressive", "form_factors": "hemicube", "samples": 32,
        "hemicube_resolution": 128, "tolerance": 0.01, "max_iterations": 50, "shoot_batch": 4,
        "adaptive": false, "subdivision_levels": 3, "gradient_threshold": 0.5,
        "max_patches": 999, "final_gather": true})"),
                              "test.json", ".");
    const RadiositySettings& r = s.radiosity;
    CHECK(s.integrator == "radiosity");
    CHECK(r.patch_size == 0.25f);
    CHECK(r.solver == RadiositySolver::progressive);
    CHECK(r.form_factors == FormFactorMethod::hemicube);
    CHECK(r.samples == 32);
    CHECK(r.hemicube_resolution == 128);
    CHECK(r.tolerance == 0.01f);
    CHECK(r.max_iterations == 50);
    CHECK(r.shoot_batch == 4);
    CHECK_FALSE(r.adaptive);
    CHECK(r.subdivision_levels == 3);
    CHECK(r.gradient_threshold == 0.5f);
    CHECK(r.max_patches == 999);
    CHECK(r.final_gather);
    // Defaults when only the name is given.
    Scene d = load_scene_json(scene_with(R"("radiosity")"), "test.json", ".");
    CHECK(d.radiosity.solver == RadiositySolver::gauss_seidel);
    CHECK(d.radiosity.form_factors == FormFactorMethod::contour);
    CHECK(d.radiosity.patch_size == 0.0f);
    CHECK(d.radiosity.adaptive);
}

TEST_CASE("radiosity settings: bad values name the key, its place and the choices") {
    InputError solver = error_of(R"({"type": "radiosity", "solver": "multigrid"})");
    CHECK(solver.json_path == "integrator.solver");
    CHECK(solver.line == 1);
    CHECK(std::string(solver.what()).find("jacobi, gauss_seidel, progressive") !=
          std::string::npos);
    InputError method = error_of(R"({"type": "radiosity", "form_factors": "nusselt"})");
    CHECK(method.json_path == "integrator.form_factors");
    CHECK(std::string(method.what()).find("contour, monte_carlo, hemicube") != std::string::npos);
    CHECK(error_of(R"({"type": "radiosity", "patch_size": 0})").json_path ==
          "integrator.patch_size");
    CHECK(error_of(R"({"type": "radiosity", "samples": 0})").json_path == "integrator.samples");
    CHECK(error_of(R"({"type": "radiosity", "hemicube_resolution": 63})").json_path ==
          "integrator.hemicube_resolution");
    CHECK(error_of(R"({"type": "radiosity", "tolerance": -1})").json_path ==
          "integrator.tolerance");
    CHECK(error_of(R"({"type": "radiosity", "adaptive": 1})").json_path == "integrator.adaptive");
    // Unknown keys stay errors.
    InputError unknown = error_of(R"({"type": "radiosity", "patchsize": 1})");
    CHECK(std::string(unknown.what()).find("patchsize") != std::string::npos);
}
