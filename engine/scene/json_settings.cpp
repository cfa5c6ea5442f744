// The small sections that set how to render rather than what: film and integrator.
#include "scene/json_scene.h"

namespace lantern::scene_json {

namespace {

constexpr uint64_t max_resolution = 16384;

// The radiosity integrator's keys (read whatever the type, so a scene can switch with
// --integrator radiosity).
void read_radiosity(const JsonField& field, RadiositySettings& r) {
    if (auto f = field.find("patch_size")) r.patch_size = f->as_float_min(0.0f, false);
    if (auto f = field.find("solver")) {
        const std::string& s = f->as_string();
        if (s == "jacobi") r.solver = RadiositySolver::jacobi;
        else if (s == "gauss_seidel") r.solver = RadiositySolver::gauss_seidel;
        else if (s == "progressive") r.solver = RadiositySolver::progressive;
        else f->fail("unknown solver '" + s + "' (expected one of: " +
                     join_names({"jacobi", "gauss_seidel", "progressive"}) + ")");
    }
    if (auto f = field.find("form_factors")) {
        const std::string& s = f->as_string();
        if (s == "contour") r.form_factors = FormFactorMethod::contour;
        else if (s == "monte_carlo") r.form_factors = FormFactorMethod::monte_carlo;
        else if (s == "hemicube") r.form_factors = FormFactorMethod::hemicube;
        else f->fail("unknown form-factor method '" + s + "' (expected one of: " +
                     join_names({"contour", "monte_carlo", "hemicube"}) + ")");
    }
    if (auto f = field.find("samples")) r.samples = uint32_t(f->as_integer(1, 4096));
    if (auto f = field.find("hemicube_resolution"))
        r.hemicube_resolution = uint32_t(f->as_integer(2, 1024));
    if (auto f = field.find("hemicube_resolution"); f && r.hemicube_resolution % 2 != 0)
        f->fail("expected an even number (the side faces are half as tall)");
    if (auto f = field.find("tolerance")) r.tolerance = f->as_float_range(0.0f, 1.0f);
    if (auto f = field.find("max_iterations")) r.max_iterations = uint32_t(f->as_integer(1, 10000000));
    if (auto f = field.find("shoot_batch")) r.shoot_batch = uint32_t(f->as_integer(1, 4096));
    if (auto f = field.find("adaptive")) r.adaptive = f->as_bool();
    if (auto f = field.find("subdivision_levels")) r.subdivision_levels = uint32_t(f->as_integer(0, 8));
    if (auto f = field.find("gradient_threshold")) r.gradient_threshold = f->as_float_min(0.0f, false);
    if (auto f = field.find("max_patches")) r.max_patches = uint32_t(f->as_integer(1, 1000000));
    if (auto f = field.find("final_gather")) r.final_gather = f->as_bool();
}

// The ambient-occlusion keys (read whatever the type, like the radiosity ones).
void read_ao(const JsonField& field, AoSettings& ao) {
    if (auto f = field.find("ao_radius")) ao.radius = f->as_float_min(0.0f, true);
    if (auto f = field.find("ao_distance")) ao.max_distance = f->as_float_min(0.0f, true);
    if (auto f = field.find("ao_bias")) ao.bias = f->as_float_range(0.0f, 1.0f);
    if (auto f = field.find("ao_samples")) ao.samples = uint32_t(f->as_integer(1, 64));
    if (auto f = field.find("ao_blur")) ao.blur = uint32_t(f->as_integer(0, 8));
}

// The photon mapper's keys (read whatever the type, like the radiosity ones).
void read_photon(const JsonField& field, PhotonSettings& p) {
    if (auto f = field.find("photons")) p.photons = uint32_t(f->as_integer(1, 1u << 26));
    if (auto f = field.find("photon_radius")) p.radius = f->as_float_min(0.0f, true);
    if (auto f = field.find("photon_alpha")) {
        p.alpha = f->as_float_range(0.0f, 1.0f);
        if (p.alpha <= 0.0f || p.alpha >= 1.0f)
            f->fail("expected a number strictly between 0 and 1 (progressive photon mapping's "
                    "alpha)");
    }
    if (auto f = field.find("photon_final_gather"))
        p.final_gather = uint32_t(f->as_integer(0, 256));
}

} // namespace

Film read_film(const JsonField& field) {
    field.expect_keys({"width", "height", "resolution", "spp", "seed"});
    for (const char* key : {"width", "height"}) {
        if (field.has("resolution") && field.has(key))
            field.fail_at_key("resolution", std::string("'resolution' cannot be combined with '") +
                                                key + "' (give one)");
    }
    Film film;
    if (auto f = field.find("width")) film.width = uint32_t(f->as_integer(1, max_resolution));
    if (auto f = field.find("height")) film.height = uint32_t(f->as_integer(1, max_resolution));
    if (auto f = field.find("resolution")) {
        if (f->size() != 2)
            f->fail("expected an array of 2 integers [width, height] but found " +
                    std::to_string(f->size()) + " elements");
        film.width = uint32_t(f->at(0).as_integer(1, max_resolution));
        film.height = uint32_t(f->at(1).as_integer(1, max_resolution));
    }
    if (auto f = field.find("spp")) film.spp = uint32_t(f->as_integer(1, 1000000));
    if (auto f = field.find("seed")) film.seed = uint32_t(f->as_integer(0, 0xFFFFFFFFull));
    return film;
}

void read_integrator(const JsonField& field, Scene& scene) {
    // The engine's integrator registry owns the list of names (engine/integrator), so here
    // the name is only checked for being one, and its place kept for the registry's error.
    auto read_type = [&](const JsonField& f) {
        const std::string& type = f.as_string();
        if (type.empty()) f.fail("expected an integrator name but found an empty string");
        scene.integrator = type;
        scene.integrator_place = SourcePlace{f.path(), f.line(), f.column()};
    };
    if (field.value().is_string()) {
        read_type(field);
        return;
    }
    if (!field.value().is_object()) field.fail_type("a string or an object");
    field.expect_keys({"type", "max_depth", "patch_size", "solver", "form_factors", "samples",
                       "hemicube_resolution", "tolerance", "max_iterations", "shoot_batch",
                       "adaptive", "subdivision_levels", "gradient_threshold", "max_patches",
                       "final_gather", "ambient", "ao_radius", "ao_distance", "ao_bias",
                       "ao_samples", "ao_blur", "photons", "photon_radius", "photon_alpha",
                       "photon_final_gather", "sdf_soft_shadows", "curvature",
                       "sdf_penumbra", "sdf_ao_distance"});
    if (auto f = field.find("type")) read_type(*f);
    if (auto f = field.find("max_depth")) scene.max_depth = uint32_t(f->as_integer(1, 1024));
    if (auto f = field.find("ambient")) scene.ambient = f->as_float_min(0.0f, true);
    read_radiosity(field, scene.radiosity);
    read_ao(field, scene.ao);
    read_photon(field, scene.photon);
    // SDF soft shadows and ambient occlusion (docs/sdf.md).
    if (auto f = field.find("sdf_soft_shadows"))
        scene.sdf_render.soft_shadow_k = f->as_float_min(0.0f, true);
    if (auto f = field.find("sdf_ao_distance"))
        scene.sdf_render.ao_distance = f->as_float_min(0.0f, true);
    if (auto f = field.find("curvature")) {
        const std::string& c = f->as_string();
        if (c != "gaussian" && c != "mean")
            f->fail("unknown curvature '" + c + "' (expected gaussian or mean)");
        scene.curvature_view_mean = c == "mean";
    }
    if (auto f = field.find("sdf_penumbra")) {
        const std::string& s = f->as_string();
        if (s != "plain" && s != "improved")
            f->fail("unknown penumbra '" + s + "' (expected plain or improved)");
        scene.sdf_render.improved_penumbra = s == "improved";
    }
}

} // namespace lantern::scene_json
