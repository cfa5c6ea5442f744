// SDF objects of the Scene IR: a tree of primitive, combination and distortion nodes in a
// flat array (children by index), each node with an optional affine transform (applied to
// the point as its inverse) and a material; one object is one tree with a bounding box.
// engine/sdf turns a tree into GLSL and evaluates it on the CPU, both with the functions
// of shaders/shared/sdf_*.h. Parameters by kind are listed in docs/sdf.md.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace lantern {

enum class SdfKind : uint32_t {
    // primitives (leaves)
    sphere,          // a.x radius
    box,             // a.xyz half-extents
    rounded_box,     // a.xyz half-extents, a.w edge radius
    cylinder,        // a.x radius; infinite along y
    capped_cylinder, // a.x radius, a.y half-height
    torus,           // a.x ring radius, a.y tube radius
    capsule,         // a.xyz, b.xyz the segment's ends, a.w radius
    cone,            // a.x base radius, a.y height; apex at the origin, base at y = -height
    plane,           // a.xyz unit normal, a.w offset: dot(p, n) = offset
    ellipsoid,       // a.xyz semi-axes (a bound)
    octahedron,      // a.x size: |x| + |y| + |z| = size
    bezier,          // a, b, c, d .xyz control points; a.w radius; b.w 0 iterative, 1 adaptive;
                     // c.w segments (iterative) or maximum depth (adaptive); d.w flatness
    // combinations (one or more children, folded left to right); a.x blend radius (0: sharp)
    union_op,
    intersection_op,
    difference_op, // the first child minus every later one
    // one child
    twist,          // a.x radians per unit of y
    bend,           // a.x radians per unit of x
    repeat,         // a.xyz period per axis (0: not repeated)
    repeat_limited, // a.xyz period, b.xyz copies on each side of the original
    displace,       // a.x amplitude, a.y frequency of Perlin noise
    round,          // a.x radius
    onion,          // a.x half-thickness
};

bool sdf_is_leaf(SdfKind kind);
bool sdf_is_combination(SdfKind kind);
const char* sdf_kind_name(SdfKind kind);

struct SdfNode {
    SdfKind kind = SdfKind::sphere;
    glm::vec4 a{0.0f}, b{0.0f}, c{0.0f}, d{0.0f};
    std::vector<uint32_t> children; // indices into SdfObject::nodes
    bool has_transform = false;
    // World (parent) to local: rows of the inverse affine transform (xyz the 3×3 part, w
    // the translation), and the factor that turns a local distance into a parent one that
    // never over-estimates: the transform's smallest singular value (exact for a uniform
    // scale; a bound for a non-uniform one).
    glm::vec4 inverse_rows[3] = {glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0),
                                 glm::vec4(0, 0, 1, 0)};
    float distance_scale = 1.0f;
    uint32_t material = 0; // resolved: the node's own, else the nearest ancestor's, else the
                           // object's
};

enum class SdfNormals : uint32_t { tetrahedron = 0, central = 1 }; // shared/integrators/sphere_trace.h

// The most SDF nodes a scene may hold, over all its objects. Each object's tree is compiled
// into the scene's kernel as straight-line code, and the driver inlines it at every place the
// kernel evaluates a field (the march, the normal, shadows, AO): on lavapipe a node costs
// about 40 MB and 0.6 s of pipeline compilation (measured: 30 nodes 1.8 GB and 19 s, 100
// nodes 4.5 GB and 70 s, 1000 nodes past 24 GB), so a larger tree is refused when it is read
// rather than left to exhaust the machine's memory while the kernel compiles.
constexpr uint32_t max_sdf_nodes = 64;

struct SdfObject {
    std::string name;
    std::vector<SdfNode> nodes;
    uint32_t root = 0;
    glm::vec3 bounds_min{0.0f}, bounds_max{0.0f}; // world box: the march stays inside it
    // The field is divided by this before a step (> 1 for distorted fields, which can
    // change faster than distance).
    float lipschitz = 1.0f;
    SdfNormals normals = SdfNormals::tetrahedron;
};

// How the Whitted integrator treats SDF objects (the scene's integrator keys sdf_*).
struct SdfRenderSettings {
    float soft_shadow_k = 0.0f;     // the notes' k of the soft shadows; 0: hard shadows
    bool improved_penumbra = false; // the improved estimate instead of k·d/t
    float ao_distance = 0.0f;       // reach of the SDF ambient occlusion; 0: ray-traced AO
};

// Box of node `index` in its parent's frame (components ±inf where unbounded) and an upper
// bound of how fast its field changes per unit of distance.
void sdf_node_bounds(const SdfObject& object, uint32_t index, glm::vec3& lo, glm::vec3& hi);
float sdf_node_lipschitz(const SdfObject& object, uint32_t index);
bool sdf_bounded(glm::vec3 lo, glm::vec3 hi);

// Sets the inverse rows and distance scale of a node from its local-to-parent matrix.
void sdf_set_transform(SdfNode& node, const glm::mat4& local_to_parent);

} // namespace lantern
