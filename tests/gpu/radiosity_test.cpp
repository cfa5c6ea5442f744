// Radiosity on the GPU against the Embree reference: the same form factors (contour
// estimator and hemicube) and the same rendered solution (the closed forms are checked on
// each backend in tests/radiosity/form_factor_test.cpp).
#include "integrator/integrator.h"
#include "gpu_support.h"

#include "radiosity/radiosity_support.h"

#include "cpu/embree_scene.h"
#include "cpu/radiosity.h"
#include "cpu/radiosity_form_factors.h"
#include "gpu/radiosity.h"
#include "gpu/radiosity_form_factors.h"
#include "io/compare.h"
#include "scene/loader.h"

using namespace lantern;

namespace {

// Both backends' form-factor matrices of one mesh.
struct BothMatrices {
    Scene scene;
    radiosity::PatchMesh mesh;
    std::vector<float> gpu, cpu;
};

BothMatrices both_matrices(Scene scene) {
    BothMatrices b;
    b.scene = scene;
    FlatScene flat = flatten_scene(scene);
    b.mesh = radiosity::build_patch_mesh(scene, flat, scene.radiosity);
    const uint32_t n = uint32_t(b.mesh.elements.size());
    gpu::SceneBuffers buffers(test::gpu_context(), scene, flat);
    gpu::RadiosityFormFactors gff(test::gpu_context(), buffers, scene.radiosity, 11);
    gff.rays_per_submit = 20000; // many submissions, as a large mesh would take
    gff.set_mesh(b.mesh);
    b.gpu = test::all_rows(gff, n);
    cpu::EmbreeScene embree(flat);
    cpu::RadiosityFormFactors cff(embree, flat, scene.radiosity, 11);
    cff.set_mesh(b.mesh);
    b.cpu = test::all_rows(cff, n);
    return b;
}

struct Agreement {
    double relative_l1 = 0.0; // sum |gpu - cpu| / sum cpu
    double worst = 0.0;       // largest |gpu - cpu|
    double same = 0.0;        // fraction of entries equal within 1e-6 absolute
};

Agreement compare(const std::vector<float>& a, const std::vector<float>& b) {
    Agreement g;
    double diff = 0.0, total = 0.0;
    size_t same = 0;
    for (size_t k = 0; k < a.size(); ++k) {
        double d = std::abs(double(a[k]) - b[k]);
        diff += d;
        total += b[k];
        g.worst = std::max(g.worst, d);
        same += d <= 1e-6;
    }
    g.relative_l1 = diff / total;
    g.same = double(same) / double(a.size());
    return g;
}

Scene cornell_coarse() {
    Scene s = builtin_cornell_box();
    s.radiosity.patch_size = 240.0f;
    s.radiosity.samples = 8;
    s.radiosity.adaptive = false;
    return s;
}

} // namespace

TEST_CASE("radiosity: GPU form factors with visibility agree with Embree's (Cornell box)") {
    BothMatrices b = both_matrices(cornell_coarse());
    Agreement a = compare(b.gpu, b.cpu);
    INFO(b.mesh.elements.size() << " elements: relative L1 " << a.relative_l1 << ", worst "
                                << a.worst << ", identical " << a.same);
    CHECK(a.relative_l1 < 1e-4);
    CHECK(a.same > 0.99);
    CHECK(a.worst < 0.02);

    Scene hemicube = cornell_coarse();
    hemicube.radiosity.form_factors = FormFactorMethod::hemicube;
    hemicube.radiosity.hemicube_resolution = 32;
    BothMatrices h = both_matrices(hemicube);
    Agreement ah = compare(h.gpu, h.cpu);
    INFO("hemicube: relative L1 " << ah.relative_l1 << ", worst " << ah.worst);
    CHECK(ah.relative_l1 < 2e-3);
    CHECK_NO_VALIDATION_MESSAGES();
}

TEST_CASE("radiosity: the GPU renders the Cornell box's solution as Embree does") {
    Scene scene = cornell_coarse();
    scene.film.width = scene.film.height = 32;
    RenderOptions o;
    o.spp = 2;
    for (RadiositySolver solver : {RadiositySolver::gauss_seidel, RadiositySolver::progressive}) {
        scene.radiosity.solver = solver;
        scene.radiosity.shoot_batch = 32; // fewer, larger steps: each one is a submission
        scene.radiosity.tolerance = 0.01f;
        gpu::PreparedScene g_scene(test::gpu_context(), scene);
        gpu::Radiosity g(g_scene);
        cpu::PreparedScene c_scene(scene);
        cpu::Radiosity c(c_scene);
        Image gi = g.render(o);
        Image ci = c.render(o);
        glm::dvec3 mg = mean_rgb(gi), mc = mean_rgb(ci);
        INFO("solver " << int(solver) << ": gpu " << mg.x << " " << mg.y << " " << mg.z
                       << ", embree " << mc.x << " " << mc.y << " " << mc.z);
        for (int k = 0; k < 3; ++k)
            CHECK(std::abs(mg[k] - mc[k]) <= 0.002 * mc[k]);
        CHECK(g.solve().stats.elements == c.solve().stats.elements);
        CHECK(g.solve().stats.converged);
        // Pixel by pixel: the same primary rays and the same Gouraud data.
        size_t close = 0;
        for (size_t k = 0; k < gi.rgb.size(); ++k)
            close += std::abs(gi.rgb[k] - ci.rgb[k]) <= 0.01f * std::max(ci.rgb[k], 0.05f);
        CHECK(close >= gi.rgb.size() * 99 / 100);
    }
    // The final gather draws the same gather rays on both backends.
    scene.radiosity.final_gather = true;
    scene.radiosity.solver = RadiositySolver::gauss_seidel;
    glm::dvec3 mg = mean_rgb(render_scene(scene, Backend::gpu, &test::gpu_context(), o).beauty);
    glm::dvec3 mc = mean_rgb(render_scene(scene, Backend::embree, nullptr, o).beauty);
    INFO("final gather: gpu " << mg.x << ", embree " << mc.x);
    for (int k = 0; k < 3; ++k)
        CHECK(std::abs(mg[k] - mc[k]) <= 0.005 * mc[k]);
    CHECK_NO_VALIDATION_MESSAGES();
}
