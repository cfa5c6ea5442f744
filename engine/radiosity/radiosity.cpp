#include "radiosity/radiosity.h"

#include "core/error.h"

#include <algorithm>
#include <chrono>

namespace lantern::radiosity {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

float luminance(glm::vec3 c) {
    return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z;
}

bool emits(const Element& e) {
    return e.emission != glm::vec3(0.0f);
}

} // namespace

std::vector<glm::vec3> solve_on_mesh(const PatchMesh& mesh, const Scene& scene,
                                     FormFactorBackend& backend, std::vector<glm::vec3> initial,
                                     RadiosityStats& stats) {
    const RadiositySettings& settings = scene.radiosity;
    backend.set_mesh(mesh);
    RowFn rows = [&](const std::vector<uint32_t>& ids, std::vector<float>& out) {
        backend.rows(ids, out);
    };
    RowFn columns = [&](const std::vector<uint32_t>& ids, std::vector<float>& out) {
        backend.columns(ids, out);
    };
    const uint32_t n = uint32_t(mesh.elements.size());
    SolveStats s;
    std::vector<glm::vec3> l;
    if (settings.solver == RadiositySolver::progressive) {
        if (scene.background != glm::vec3(0.0f))
            throw InputError(scene.source, "integrator.solver", 0, 0,
                             "the progressive radiosity solver does not light patches by the "
                             "background; use jacobi or gauss_seidel, or a black background");
        l = solve_progressive(mesh.elements, columns, settings, s);
        stats.form_factor_seconds += s.form_factor_seconds;
        stats.form_factors += s.form_factors;
        stats.nonzeros = 0;
    } else {
        auto t0 = Clock::now();
        SparseRows f = gather_rows(n, backend.preferred_batch(), rows);
        stats.form_factors += uint64_t(n) * n;
        stats.form_factor_seconds += seconds_since(t0);
        stats.nonzeros = f.nonzeros();
        l = solve_iterative(mesh.elements, f, settings.solver == RadiositySolver::gauss_seidel,
                            settings, scene.background, std::move(initial), s);
    }
    stats.solve_seconds += s.seconds;
    stats.iterations = s.iterations;
    stats.residual = s.residual;
    stats.converged = s.converged;
    return l;
}

std::vector<uint32_t> leaves_to_split(const PatchMesh& mesh, const Shading& shading,
                                      const std::vector<glm::vec3>& radiance,
                                      float gradient_threshold) {
    double sum = 0.0, area = 0.0;
    for (size_t i = 0; i < mesh.elements.size(); ++i) {
        if (emits(mesh.elements[i])) continue;
        sum += double(mesh.elements[i].area) * luminance(radiance[i]);
        area += mesh.elements[i].area;
    }
    if (!(area > 0.0) || !(sum > 0.0)) return {};
    const float limit = gradient_threshold * float(sum / area);
    std::vector<std::pair<float, uint32_t>> marked; // (change, node)
    for (size_t i = 0; i < mesh.elements.size(); ++i) {
        const Element& e = mesh.elements[i];
        if (emits(e) || mesh.nodes[e.node].level >= kMaxLevel) continue;
        const shader::GpuElementShading& s = shading.elements[i];
        float values[4] = {luminance(radiance[i]),
                           luminance(glm::vec3(shading.vertex_radiance[s.corner0])),
                           luminance(glm::vec3(shading.vertex_radiance[s.corner1])),
                           luminance(glm::vec3(shading.vertex_radiance[s.corner2]))};
        float change =
            *std::max_element(values, values + 4) - *std::min_element(values, values + 4);
        if (change > limit) marked.push_back({change, e.node});
    }
    // Largest change first, one entry per leaf.
    std::sort(marked.begin(), marked.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    std::vector<uint32_t> leaves;
    std::vector<bool> seen(mesh.nodes.size(), false);
    for (const auto& m : marked) {
        if (seen[m.second]) continue;
        seen[m.second] = true;
        leaves.push_back(m.second);
    }
    return leaves;
}

RadiositySolution solve_radiosity(const Scene& scene, const FlatScene& flat,
                                  FormFactorBackend& backend) {
    const RadiositySettings& settings = scene.radiosity;
    // Light reaches patches only from patches (and a uniform background): the other lights
    // would silently be missing from the solution.
    if (!scene.point_lights.empty())
        throw InputError(scene.source, "lights", 0, 0,
                         "the radiosity integrator lights the scene by its emissive surfaces and "
                         "a uniform background only; point, spot and directional lights are not "
                         "supported (use an emissive quad, or another integrator)");
    if (scene.environment.texture != no_texture)
        throw InputError(scene.source, "environment", 0, 0,
                         "the radiosity integrator supports a uniform background, not an "
                         "environment image");
    RadiositySolution sol;
    auto t0 = Clock::now();
    sol.mesh = build_patch_mesh(scene, flat, settings);
    sol.stats.mesh_seconds = seconds_since(t0);
    sol.stats.initial_elements = uint32_t(sol.mesh.elements.size());
    sol.radiance = solve_on_mesh(sol.mesh, scene, backend, {}, sol.stats);
    sol.stats.rounds = 1;
    for (uint32_t round = 0; settings.adaptive && round < settings.subdivision_levels; ++round) {
        Shading shading = make_shading(sol.mesh, sol.radiance);
        std::vector<uint32_t> leaves =
            leaves_to_split(sol.mesh, shading, sol.radiance, settings.gradient_threshold);
        // A split turns one leaf into four: keep within the budget, largest changes first.
        size_t room = settings.max_patches > sol.mesh.elements.size()
                          ? (settings.max_patches - sol.mesh.elements.size()) / 6
                          : 0;
        if (leaves.size() > room) leaves.resize(room);
        if (leaves.empty()) break;
        auto tm = Clock::now();
        std::vector<uint32_t> origin = split_leaves(sol.mesh, scene, leaves);
        sol.stats.mesh_seconds += seconds_since(tm);
        std::vector<glm::vec3> initial(origin.size());
        for (size_t e = 0; e < origin.size(); ++e)
            initial[e] =
                origin[e] == kInvalid ? sol.mesh.elements[e].emission : sol.radiance[origin[e]];
        sol.radiance = solve_on_mesh(sol.mesh, scene, backend, std::move(initial), sol.stats);
        sol.stats.rounds++;
    }
    sol.stats.elements = uint32_t(sol.mesh.elements.size());
    sol.stats.leaves = sol.mesh.leaf_count();
    sol.shading = make_shading(sol.mesh, sol.radiance);
    return sol;
}

} // namespace lantern::radiosity
