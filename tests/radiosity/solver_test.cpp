// The solvers: closed rooms of known radiance, row sums and energy balance, and the three
// solvers agreeing on the Cornell box (Embree form factors).
#include "radiosity_support.h"

#include "cpu/embree_scene.h"
#include "cpu/radiosity_form_factors.h"
#include "core/error.h"
#include "scene/loader.h"

#include <catch2/catch.hpp>

using namespace lantern;

namespace {

// A meshed scene and its Embree form-factor backend, kept together.
struct Setup {
    Scene scene;
    FlatScene flat;
    radiosity::PatchMesh mesh;
    std::unique_ptr<cpu::EmbreeScene> embree;
    std::unique_ptr<cpu::RadiosityFormFactors> ff;

    explicit Setup(Scene s) : scene(std::move(s)), flat(flatten_scene(scene)) {
        mesh = radiosity::build_patch_mesh(scene, flat, scene.radiosity);
        embree = std::make_unique<cpu::EmbreeScene>(flat);
        ff = std::make_unique<cpu::RadiosityFormFactors>(*embree, flat, scene.radiosity, 3);
        ff->set_mesh(mesh);
    }
    std::vector<glm::vec3> solve(RadiositySolver solver, radiosity::RadiosityStats& stats) {
        scene.radiosity.solver = solver;
        return radiosity::solve_on_mesh(mesh, scene, *ff, {}, stats);
    }
};

// An emitting, reflecting room: every wall emits Le and reflects albedo a.
Scene furnace_room(float albedo, float le) {
    Scene s = test::empty_scene();
    uint32_t m = test::add_material(s, glm::vec3(albedo), glm::vec3(le));
    test::add_box(s, glm::vec3(0.0f), glm::vec3(1.0f), true, m);
    s.radiosity.patch_size = 0.75f;
    return s;
}

// A closed room with a block standing in it and a lamp patch on the ceiling.
Scene room_with_block() {
    Scene s = test::empty_scene();
    uint32_t wall = test::add_material(s, glm::vec3(0.6f, 0.5f, 0.4f));
    uint32_t lamp = test::add_material(s, glm::vec3(0.5f), glm::vec3(10.0f));
    test::add_box(s, glm::vec3(0.0f), glm::vec3(2.0f), true, wall);
    test::add_box(s, glm::vec3(0.6f, 0.0f, 0.6f), glm::vec3(1.2f, 0.8f, 1.3f), false, wall, false);
    test::add_quad_facing(s, {0.8f, 1.999f, 0.8f}, {1.2f, 1.999f, 0.8f}, {1.2f, 1.999f, 1.2f},
                          {0.8f, 1.999f, 1.2f}, {0, -1, 0}, lamp);
    s.radiosity.patch_size = 0.75f;
    return s;
}

// A closed room with a block floating in it: partial visibility everywhere, no pockets.
Scene room_with_floating_block(float patch_size = 0.75f) {
    Scene s = test::empty_scene();
    uint32_t wall = test::add_material(s, glm::vec3(0.6f, 0.5f, 0.4f));
    uint32_t lamp = test::add_material(s, glm::vec3(0.5f), glm::vec3(10.0f));
    test::add_box(s, glm::vec3(0.0f), glm::vec3(2.0f), true, wall);
    test::add_box(s, glm::vec3(0.6f, 0.5f, 0.6f), glm::vec3(1.2f, 1.1f, 1.3f), false, wall);
    test::add_quad_facing(s, {0.8f, 1.9f, 0.8f}, {1.2f, 1.9f, 0.8f}, {1.2f, 1.9f, 1.2f},
                          {0.8f, 1.9f, 1.2f}, {0, -1, 0}, lamp);
    s.radiosity.patch_size = patch_size;
    return s;
}

double weighted_difference(const radiosity::PatchMesh& mesh, const std::vector<glm::vec3>& a,
                           const std::vector<glm::vec3>& b) {
    double diff = 0.0, norm = 0.0;
    for (size_t i = 0; i < a.size(); ++i) {
        glm::vec3 d = glm::abs(a[i] - b[i]);
        diff += mesh.elements[i].area * (d.x + d.y + d.z);
        norm += mesh.elements[i].area * (b[i].x + b[i].y + b[i].z);
    }
    return diff / norm;
}

} // namespace

TEST_CASE("solvers: a closed room emitting Le with albedo a has L = Le / (1 - a) everywhere") {
    Setup setup(furnace_room(0.5f, 0.5f));
    for (RadiositySolver solver :
         {RadiositySolver::jacobi, RadiositySolver::gauss_seidel, RadiositySolver::progressive}) {
        radiosity::RadiosityStats stats;
        std::vector<glm::vec3> l = setup.solve(solver, stats);
        INFO("solver " << int(solver) << ": " << stats.iterations << " iterations, residual "
                       << stats.residual);
        CHECK(stats.converged);
        for (const glm::vec3& v : l) {
            CHECK(v.x == Approx(1.0).epsilon(0.01));
            CHECK(v.z == Approx(1.0).epsilon(0.01));
        }
    }
}

TEST_CASE("form factors: rows sum to 1 in a closed room, also around an occluder") {
    for (FormFactorMethod method : {FormFactorMethod::contour, FormFactorMethod::hemicube}) {
        Scene s = room_with_block();
        s.radiosity.form_factors = method;
        Setup setup(s);
        const uint32_t n = uint32_t(setup.mesh.elements.size());
        std::vector<float> f = test::all_rows(*setup.ff, n);
        double worst = 0.0, mean = 0.0;
        uint32_t counted = 0;
        for (uint32_t i = 0; i < n; ++i) {
            // Sides inside the block or above the lamp see closed pockets: every row counts.
            double sum = 0.0;
            for (uint32_t j = 0; j < n; ++j)
                sum += f[size_t(i) * n + j];
            worst = std::max(worst, std::abs(sum - 1.0));
            mean += std::abs(sum - 1.0);
            counted++;
        }
        mean /= counted;
        INFO("method " << int(method) << ": " << n << " elements, mean |row sum - 1| " << mean
                       << ", worst " << worst);
        // The hemicube partitions the hemisphere exactly; the contour estimator weighs
        // partial visibility by area, which is off where a patch reaches under the block.
        CHECK(mean < (method == FormFactorMethod::hemicube ? 1e-3 : 0.01));
        CHECK(worst < (method == FormFactorMethod::hemicube ? 0.01 : 0.1));
    }
}

TEST_CASE("solvers: energy is conserved: what the lamp emits, the room absorbs") {
    Setup setup(room_with_block());
    radiosity::RadiosityStats stats;
    std::vector<glm::vec3> l = setup.solve(RadiositySolver::gauss_seidel, stats);
    REQUIRE(stats.converged);
    glm::dvec3 emitted(0.0), absorbed(0.0);
    for (size_t i = 0; i < l.size(); ++i) {
        const radiosity::Element& e = setup.mesh.elements[i];
        emitted += double(e.area) * glm::dvec3(e.emission);
        // Incident (per pi) H = (L - Le) / rho, of which 1 - rho is absorbed.
        glm::dvec3 rho(e.reflectance);
        glm::dvec3 h = (glm::dvec3(l[i]) - glm::dvec3(e.emission)) / rho;
        absorbed += double(e.area) * (glm::dvec3(1.0) - rho) * h;
    }
    INFO("emitted " << emitted.x << ", absorbed " << absorbed.x);
    CHECK(absorbed.x == Approx(emitted.x).epsilon(0.02));
    CHECK(absorbed.y == Approx(emitted.y).epsilon(0.02));
    CHECK(absorbed.z == Approx(emitted.z).epsilon(0.02));
}

TEST_CASE("solvers: Jacobi, Gauss-Seidel and progressive refinement agree on the Cornell box") {
    Scene s = builtin_cornell_box();
    s.radiosity.patch_size = 240.0f;
    s.radiosity.samples = 8;
    s.radiosity.tolerance = 1e-4f;
    Setup setup(s);
    radiosity::RadiosityStats js, gs, ps;
    std::vector<glm::vec3> jacobi = setup.solve(RadiositySolver::jacobi, js);
    std::vector<glm::vec3> gauss = setup.solve(RadiositySolver::gauss_seidel, gs);
    std::vector<glm::vec3> progressive = setup.solve(RadiositySolver::progressive, ps);
    INFO("sweeps: jacobi " << js.iterations << ", gauss-seidel " << gs.iterations
                           << "; progressive steps " << ps.iterations << " (" << ps.form_factors
                           << " form factors, " << gs.form_factors << " for the matrix)");
    CHECK(js.converged);
    CHECK(gs.converged);
    CHECK(ps.converged);
    CHECK(gs.iterations < js.iterations);
    // One system (the same F_ij), three ways to its solution.
    CHECK(weighted_difference(setup.mesh, jacobi, gauss) < 1e-3);
    CHECK(weighted_difference(setup.mesh, progressive, gauss) < 1e-3);
    // A looser tolerance stops earlier, further from the answer.
    setup.scene.radiosity.tolerance = 0.05f;
    radiosity::RadiosityStats loose;
    std::vector<glm::vec3> early = setup.solve(RadiositySolver::jacobi, loose);
    CHECK(loose.iterations < js.iterations);
    CHECK(weighted_difference(setup.mesh, early, gauss) > 1e-3);
}

TEST_CASE("solvers: progressive refinement's ambient term stands in for the unshot power") {
    Setup setup(room_with_floating_block());
    radiosity::RadiosityStats full, early;
    std::vector<glm::vec3> answer = setup.solve(RadiositySolver::gauss_seidel, full);
    setup.scene.radiosity.max_iterations = 2; // two shooting steps: most power unshot
    std::vector<glm::vec3> shot = setup.solve(RadiositySolver::progressive, early);
    CHECK_FALSE(early.converged);
    CHECK(early.residual > 0.1);
    // Without the ambient term the room would be far too dark; with it, the total is close.
    double with = 0.0, exact = 0.0;
    for (size_t i = 0; i < answer.size(); ++i) {
        with += setup.mesh.elements[i].area * shot[i].x;
        exact += setup.mesh.elements[i].area * answer[i].x;
    }
    CHECK(with == Approx(exact).epsilon(0.15));
}

TEST_CASE("form factors: reciprocity A_i F_ij = A_j F_ji between patches and surfaces") {
    Setup setup(room_with_floating_block(0.5f));
    const uint32_t n = uint32_t(setup.mesh.elements.size());
    std::vector<float> f = test::all_rows(*setup.ff, n);
    double diff = 0.0, total = 0.0;
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = i + 1; j < n; ++j) {
            double a = setup.mesh.elements[i].area * f[size_t(i) * n + j];
            double b = setup.mesh.elements[j].area * f[size_t(j) * n + i];
            diff += std::abs(a - b);
            total += 0.5 * (a + b);
        }
    INFO("mean relative reciprocity error of element pairs " << diff / total);
    CHECK(diff / total < 0.03);
    // Summed over whole walls and faces, the sampling errors cancel.
    const size_t m = setup.scene.meshes.size();
    std::vector<uint32_t> on = test::element_meshes(setup.scene, setup.mesh);
    std::vector<double> exchange(m * m, 0.0);
    for (uint32_t i = 0; i < n; ++i)
        for (uint32_t j = 0; j < n; ++j)
            exchange[on[i] * m + on[j]] += setup.mesh.elements[i].area * f[size_t(i) * n + j];
    double worst = 0.0;
    for (size_t a = 0; a < m; ++a)
        for (size_t b = a + 1; b < m; ++b) {
            double ab = exchange[a * m + b], ba = exchange[b * m + a];
            if (ab + ba < 1e-3) continue;
            worst = std::max(worst, std::abs(ab - ba) / (0.5 * (ab + ba)));
        }
    INFO("worst relative reciprocity error of surface pairs " << worst);
    CHECK(worst < 0.015);
}

TEST_CASE("solvers: albedo-1 surfaces under a uniform background of 1 are invisible") {
    // An open box (a room without its front wall) and a block inside it: every side sees
    // the sky through what its rows leave uncovered, and interreflection makes up the rest.
    Scene s = test::empty_scene();
    uint32_t white = test::add_material(s, glm::vec3(1.0f));
    test::add_box(s, glm::vec3(0.0f), glm::vec3(1.0f), true, white);
    s.meshes.pop_back(); // the last face (x = hi) is left open
    test::add_box(s, glm::vec3(0.3f, 0.0f, 0.3f), glm::vec3(0.6f, 0.4f, 0.6f), false, white, false);
    s.background = glm::vec3(1.0f);
    s.radiosity.patch_size = 0.4f;
    s.radiosity.tolerance = 1e-5f;
    Setup setup(s);
    radiosity::RadiosityStats stats;
    std::vector<glm::vec3> l = setup.solve(RadiositySolver::gauss_seidel, stats);
    CHECK(stats.converged);
    double mean = 0.0, area = 0.0, worst = 0.0;
    for (size_t i = 0; i < l.size(); ++i) {
        mean += setup.mesh.elements[i].area * l[i].x;
        area += setup.mesh.elements[i].area;
        worst = std::max(worst, std::abs(double(l[i].x) - 1.0));
    }
    INFO("mean " << mean / area << ", worst |L - 1| " << worst);
    CHECK(mean / area == Approx(1.0).epsilon(0.01));
    CHECK(worst < 0.01);
    // Progressive refinement has no rows to find the sky through: an input error.
    CHECK_THROWS_AS(setup.solve(RadiositySolver::progressive, stats), InputError);
}

TEST_CASE("radiosity: point lights and environment images are input errors, not dark images") {
    Scene s = builtin_cornell_box();
    s.point_lights.push_back(PointLight{});
    Setup setup(s);
    CHECK_THROWS_AS(radiosity::solve_radiosity(setup.scene, setup.flat, *setup.ff), InputError);
}
