// `lantern mesh-info FILE`: what the notes compute of a mesh (geometry/mesh_analysis.h), for
// any file Lantern renders: a mesh file, a glTF model, or a JSON scene's triangle meshes
// (with its patches, NURBS and implicit surfaces tessellated).
#include "commands.h"

#include "core/error.h"
#include "geometry/mesh_analysis.h"
#include "integrator/integrator.h"
#include "scene/loader.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>

namespace lantern::cli {

void add_mesh_info_command(CLI::App& app, MeshInfoArgs& a) {
    CLI::App* m = app.add_subcommand(
        "mesh-info",
        "Report a mesh's discrete geometry, as the notes compute it: vertices (welded by exact "
        "position), edges, faces (triangles), boundary loops, non-manifold edges and vertices, "
        "connected components, Euler characteristic V - E + F and genus, the total angle "
        "deficit beside 2 pi chi (Descartes' theorem; boundary vertices count pi minus their "
        "angles), the Gaussian curvature of interior vertices (angle deficit over a third "
        "of the area around them) and their mean curvature (the cotangent formula), the "
        "enclosed volume, and the convex hull's area and volume "
        "(qhull)");
    m->add_option("file", a.input,
                  "A mesh file (.obj, .ply, .stl), a glTF model or a JSON scene (its patch, NURBS "
                  "and implicit shapes tessellated as for Embree)")
        ->required();
    m->add_flag("--json", a.json, "Print the figures as one JSON object instead");
}

int run_mesh_info(const MeshInfoArgs& a) {
    std::vector<std::string> warnings;
    Scene scene = load_scene_file(a.input);
    // A JSON scene's Bezier patches, NURBS and implicit surfaces count as the meshes they
    // become (cut by the C++ tessellators, as for Embree); one traced directly counts as
    // polygonised.
    for (ImplicitSurface& s : scene.implicit_surfaces) s.traced = false;
    tessellate_scene(scene, Backend::embree, nullptr);
    if (scene.meshes.empty())
        throw InputError(a.input, "", 0, 0, "the file has no triangle meshes to analyse");
    const MeshAnalysis m = analyse_scene_meshes(scene);
    if (m.faces == 0) throw InputError(a.input, "", 0, 0, "every triangle of the file is degenerate");
    if (a.json) {
        nlohmann::json j = {
            {"file", a.input},
            {"stored_vertices", m.input_vertices},
            {"vertices", m.vertices},
            {"edges", m.edges},
            {"faces", m.faces},
            {"degenerate_faces", m.degenerate_faces},
            {"boundary_edges", m.boundary_edges},
            {"boundary_loops", m.boundary_loops},
            {"nonmanifold_edges", m.nonmanifold_edges},
            {"nonmanifold_vertices", m.nonmanifold_vertices},
            {"components", m.components},
            {"manifold", m.manifold},
            {"oriented", m.oriented},
            {"euler_characteristic", m.euler},
            {"genus", m.genus >= 0 ? nlohmann::json(m.genus) : nlohmann::json(nullptr)},
            {"area", m.area},
            {"total_angle_deficit", m.total_angle_deficit},
            {"two_pi_chi", m.two_pi_chi},
            {"interior_vertices", m.interior_vertices},
            {"gaussian_curvature", {{"min", m.curvature_min}, {"mean", m.curvature_mean}, {"max", m.curvature_max}}},
            {"mean_curvature", {{"min", m.mean_curvature_min}, {"mean", m.mean_curvature_mean}, {"max", m.mean_curvature_max}}},
            {"volume", m.volume >= 0.0 ? nlohmann::json(m.volume) : nlohmann::json(nullptr)},
            {"convex_hull", m.has_hull ? nlohmann::json{{"area", m.hull_area}, {"volume", m.hull_volume}}
                                       : nlohmann::json{{"error", m.hull_error}}}};
        std::printf("%s\n", j.dump(2).c_str());
        return kExitOk;
    }
    const std::string name = std::filesystem::path(a.input).filename().string();
    std::printf("%s\n", name.c_str());
    std::printf("  vertices    %llu (%llu stored, welded by position)\n", (unsigned long long)m.vertices,
                (unsigned long long)m.input_vertices);
    std::printf("  edges       %llu\n", (unsigned long long)m.edges);
    std::printf("  faces       %llu triangles", (unsigned long long)m.faces);
    if (m.degenerate_faces) std::printf(" (%llu degenerate left out)", (unsigned long long)m.degenerate_faces);
    std::printf("\n  boundary    %llu loops, %llu edges\n", (unsigned long long)m.boundary_loops,
                (unsigned long long)m.boundary_edges);
    std::printf("  non-manifold %llu edges, %llu vertices: %s\n", (unsigned long long)m.nonmanifold_edges,
                (unsigned long long)m.nonmanifold_vertices,
                !m.manifold ? "not a manifold" : m.oriented ? "a manifold, consistently oriented"
                                                            : "a manifold, not consistently oriented");
    std::printf("  components  %llu\n", (unsigned long long)m.components);
    std::printf("  Euler characteristic  V - E + F = %lld\n", (long long)m.euler);
    if (m.genus >= 0)
        std::printf("  genus       %lld (chi = 2c - 2g - b)\n", (long long)m.genus);
    else
        std::printf("  genus       not defined (%s)\n", m.manifold ? "not orientable as stored" : "not a manifold");
    std::printf("  angle deficit  total %.9g, 2 pi chi %.9g\n", m.total_angle_deficit, m.two_pi_chi);
    if (m.interior_vertices)
        std::printf("  Gaussian curvature  min %.6g, mean %.6g, max %.6g (%llu interior vertices)\n", m.curvature_min,
                    m.curvature_mean, m.curvature_max, (unsigned long long)m.interior_vertices);
        std::printf("  mean curvature      min %.6g, mean %.6g, max %.6g (cotangent formula)\n",
                    m.mean_curvature_min, m.mean_curvature_mean, m.mean_curvature_max);
    std::printf("  area        %.9g\n", m.area);
    if (m.volume >= 0.0)
        std::printf("  volume      %.9g\n", m.volume);
    else
        std::printf("  volume      not defined (the surface is not closed and oriented)\n");
    if (m.has_hull)
        std::printf("  convex hull area %.9g, volume %.9g\n", m.hull_area, m.hull_volume);
    else
        std::printf("  convex hull none: %s\n", m.hull_error.c_str());
    return kExitOk;
}

} // namespace lantern::cli
