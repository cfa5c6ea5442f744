// The discrete geometry of a triangle mesh as the notes compute it ("Gaussian curvature on
// discrete surfaces", "Genus, Poincaré and the Euler Characteristic"): vertices, edges and
// faces, boundary loops, non-manifold edges and vertices, connected components, the Euler
// characteristic χ = V − E + F and the genus, the angle deficit of every vertex and its
// total (Descartes: 2πχ), and the Gaussian curvature it gives per vertex. Written here: the
// notes teach these counts, and they are a few passes over an edge map.
//
// Vertices are welded by exact position first, so a mesh split at uv seams or into one
// triangle list per material (as files often are) counts as the surface it draws.
// Boundary vertices' deficits are π − Σα (the boundary's turning angle), so that the total
// is 2πχ for surfaces with boundary too; the Gaussian curvature is reported for interior
// vertices only: AD(v) / (A(v) / 3), A(v) the area of the triangles around v.
// The mean curvature of interior vertices is the cotangent formula's (Meyer, Desbrun,
// Schröder and Barr, 2003, over their mixed Voronoi area A_M, which keeps it accurate at
// irregular vertices where a third of the area does not): H(v) = (Σ_j (cot α_j + cot β_j)
// (v − v_j) · n) / (4 A_M(v)), n the area-weighted vertex normal, positive where
// the surface bends away from its normal as a sphere's outward side does (on an oriented
// mesh; an unoriented one's sign is its normal's, which is arbitrary).
// The convex hull (its area and volume beside the mesh's) is qhull's, through
// render/convex_hull.h.
#pragma once

#include "scene/scene.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace lantern {

struct MeshAnalysis {
    uint64_t input_vertices = 0;   // as the meshes store them, before welding
    uint64_t vertices = 0;         // distinct positions that faces use
    uint64_t edges = 0;            // distinct undirected edges
    uint64_t faces = 0;            // triangles (after Lantern's triangulation of polygons)
    uint64_t degenerate_faces = 0; // triangles with two corners at one position: not counted
    uint64_t boundary_edges = 0;   // edges of one face
    uint64_t boundary_loops = 0;   // connected runs of boundary edges
    uint64_t nonmanifold_edges = 0;    // edges of three or more faces
    uint64_t nonmanifold_vertices = 0; // vertices whose faces are not one fan
    uint64_t components = 0;           // connected by shared vertices
    bool manifold = false;   // no non-manifold edges or vertices
    bool oriented = false;   // every interior edge used once each way (manifold meshes only)
    int64_t euler = 0;       // χ = V − E + F
    // For a manifold, oriented mesh: χ = 2c − 2g − b summed over components gives the total
    // genus g; -1 otherwise (not defined).
    int64_t genus = -1;
    double area = 0.0;
    double total_angle_deficit = 0.0; // Σ over vertices (π − Σα at boundary vertices)
    double two_pi_chi = 0.0;
    uint64_t interior_vertices = 0;
    double curvature_min = 0.0, curvature_mean = 0.0, curvature_max = 0.0; // interior vertices
    double mean_curvature_min = 0.0, mean_curvature_mean = 0.0, mean_curvature_max = 0.0; // H
    // The volume the surface encloses: for a closed (no boundary), oriented manifold only
    // (|Σ a · (b × c)| / 6 over its triangles); -1 otherwise.
    double volume = -1.0;
    // The convex hull of the vertices; hull_error says why there is none (coplanar points).
    bool has_hull = false;
    double hull_area = 0.0, hull_volume = 0.0;
    std::string hull_error;
};

// One triangle list (indices three per triangle into positions). With vertex_curvature, also
// the Gaussian curvature of every input vertex (its welded vertex's; NaN at boundary and
// unused vertices, and where the faces around it have no area), and no convex hull; with
// vertex_mean_curvature, the mean curvature likewise.
MeshAnalysis analyse_mesh(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
                          std::vector<double>* vertex_curvature = nullptr,
                          std::vector<double>* vertex_mean_curvature = nullptr);

// Every mesh of a scene, in the world (instanced meshes once per placement), welded together.
MeshAnalysis analyse_scene_meshes(const Scene& scene);

} // namespace lantern
