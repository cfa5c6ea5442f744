// Form factors against the closed forms of ../shared/reference/analytic.md (on each
// backend), reciprocity, and row sums in closed rooms.
#include "radiosity_support.h"

#include "gpu_support.h"
#include "render_support.h"

#include "cpu/prepared_scene.h"
#include "cpu/radiosity_form_factors.h"
#include "gpu/prepared_scene.h"
#include "gpu/radiosity_form_factors.h"
#include "shared/math/form_factor.h"

#include <catch2/catch.hpp>

using namespace lantern;

namespace {

struct Measured {
    double f01 = 0.0, f10 = 0.0;
    double area0 = 0.0, area1 = 0.0;
};

// The mesh's form factors between its first two surfaces, from `backend`'s form-factor
// queries (Embree visibility, or the GPU's kernels over our BVH).
Measured measure(Backend backend, Scene scene, FormFactorMethod method, float patch_size,
                 uint32_t samples) {
    scene.radiosity.form_factors = method;
    scene.radiosity.patch_size = patch_size;
    scene.radiosity.samples = samples;
    PreparedScene prepared(scene, backend, test::context_for(backend));
    const FlatScene& flat = backend == Backend::gpu ? prepared.gpu().flat() : prepared.cpu().flat();
    radiosity::PatchMesh mesh = radiosity::build_patch_mesh(scene, flat, scene.radiosity);
    std::unique_ptr<radiosity::FormFactorBackend> ff;
    if (backend == Backend::gpu)
        ff = std::make_unique<gpu::RadiosityFormFactors>(*test::context_for(backend),
                                                         prepared.gpu().buffers(),
                                                         scene.radiosity, 7);
    else
        ff = std::make_unique<cpu::RadiosityFormFactors>(prepared.cpu().embree(), flat,
                                                         scene.radiosity, 7);
    ff->set_mesh(mesh);
    std::vector<float> f = test::all_rows(*ff, uint32_t(mesh.elements.size()));
    Measured m;
    m.f01 = test::mesh_form_factor(scene, mesh, f, 0, 1);
    m.f10 = test::mesh_form_factor(scene, mesh, f, 1, 0);
    std::vector<uint32_t> on = test::element_meshes(scene, mesh);
    for (size_t i = 0; i < on.size(); ++i)
        (on[i] == 0 ? m.area0 : m.area1) += mesh.elements[i].area;
    return m;
}

Measured measure(Scene scene, FormFactorMethod method, float patch_size, uint32_t samples) {
    return measure(Backend::embree, std::move(scene), method, patch_size, samples);
}

} // namespace

TEST_CASE("form factors: Lambert's point-to-polygon formula matches the kernel's integral") {
    using namespace shader;
    // A point under the centre of a unit square at height 1 (two triangles): the closed
    // form of a differential area to a parallel rectangle is 4 x (the corner formula).
    glm::vec3 x(0.5f, 0.5f, 0.0f), n(0, 0, 1);
    glm::vec3 a(0, 0, 1), b(1, 0, 1), c(1, 1, 1), d(0, 1, 1);
    double f =
        form_factor_point_triangle(x, n, a, b, c) + form_factor_point_triangle(x, n, a, c, d);
    double A = 0.5, B = 0.5; // corner rectangle sides over height 1
    double corner = (A / std::sqrt(1 + A * A) * std::atan(B / std::sqrt(1 + A * A)) +
                     B / std::sqrt(1 + B * B) * std::atan(A / std::sqrt(1 + B * B))) /
                    (2.0 * glm::pi<double>());
    CHECK(f == Approx(4.0 * corner).epsilon(1e-5));
    // Behind the tangent plane: nothing; straddling it: only the part above counts.
    CHECK(form_factor_point_triangle(x, n, a - glm::vec3(0, 0, 2), b - glm::vec3(0, 0, 2),
                                     c - glm::vec3(0, 0, 2)) == 0.0f);
    float half = form_factor_point_triangle(x, glm::vec3(1, 0, 0), a, b, c);
    CHECK(half > 0.0f);
    CHECK(half < form_factor_point_triangle(x, glm::vec3(0, 0, 1), a, b, c));
    // The hemicube's delta form factors cover the hemisphere.
    double sum = 0.0;
    for (uint32_t p = 0; p < hemicube_pixel_count(64); ++p) {
        glm::vec3 dir;
        float delta;
        hemicube_pixel(p, 64, dir, delta);
        sum += delta;
    }
    CHECK(sum == Approx(1.0).epsilon(2e-3));
}

TEST_CASE("form factors: closed forms within 1 % (contour quadrature, each backend's visibility)") {
    const Backend backend = test::each_backend();
    for (const radiosity::AnalyticCase& p : radiosity::analytic_cases()) {
        Measured m = measure(backend, p.scene, FormFactorMethod::contour, p.patch_size, 16);
        INFO(p.name << ": F = " << m.f01 << " (expected " << p.expected << ")");
        CHECK(std::abs(m.f01 - p.expected) <= 0.01 * p.expected);
        // Reciprocity A_i F_ij = A_j F_ji for the surfaces.
        CHECK(std::abs(m.area0 * m.f01 - m.area1 * m.f10) <= 0.01 * m.area0 * m.f01);
    }
}

TEST_CASE("form factors: Monte Carlo and hemicube variants are close to the closed forms") {
    // The notes' kernel sampled over both areas, and the hemicube from each patch centre:
    // coarser estimators, compared for the record (see the accuracy table in the docs).
    const std::vector<radiosity::AnalyticCase> cases = radiosity::analytic_cases();
    const radiosity::AnalyticCase& p = cases[0]; // parallel squares
    Measured mc = measure(p.scene, FormFactorMethod::monte_carlo, 0.36f, 64);
    Measured hc = measure(p.scene, FormFactorMethod::hemicube, 0.36f, 1);
    INFO("monte carlo " << mc.f01 << ", hemicube " << hc.f01 << ", expected " << p.expected);
    CHECK(std::abs(mc.f01 - p.expected) <= 0.01 * p.expected);
    CHECK(std::abs(hc.f01 - p.expected) <= 0.02 * p.expected);
    const radiosity::AnalyticCase& q = cases[2]; // perpendicular squares
    Measured hq = measure(q.scene, FormFactorMethod::hemicube, 0.36f, 1);
    INFO("hemicube, perpendicular " << hq.f01 << ", expected " << q.expected);
    CHECK(std::abs(hq.f01 - q.expected) <= 0.05 * q.expected);
}
