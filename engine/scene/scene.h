// Scene IR: the backend-neutral description of what to render. Both the GPU path and the
// Embree reference read exactly this; nothing here knows about Vulkan or Embree.
#pragma once

#include "scene/sdf_tree.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace lantern {

// The notes' camera: position, facing direction, up, and the distance from the eye to a
// viewing plane whose half-height is 1 (so the vertical field of view is
// 2·atan(1 / plane_distance)). A thin lens of radius `aperture_radius`, focused at
// `focus_distance` along `direction`, gives depth of field; radius 0 is a pinhole.
struct Camera {
    glm::vec3 position{0.0f, 0.0f, 0.0f};
    glm::vec3 direction{0.0f, 0.0f, 1.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float plane_distance = 2.0f;
    float aperture_radius = 0.0f;
    float focus_distance = 1.0f;
};

// The camera of every frame of an animation, sampled when the scene is loaded (a JSON
// scene's camera_path, a glTF animation of the camera node: scene/camera_animation.h), so
// that both backends and every farm task see the same camera for a frame number.
// The most frames an animation may have (a glTF clip or a camera_path's span): an hour at
// 24 fps and then some, and a bounded allocation whatever a file declares.
constexpr uint32_t kMaxAnimationFrames = 100000;

struct CameraAnimation {
    uint32_t first_frame = 0;
    std::vector<Camera> cameras; // cameras[i] is frame first_frame + i
    float fps = 24.0f;           // frames per second (a glTF animation's clock)

    bool empty() const { return cameras.empty(); }
    uint32_t last_frame() const { return first_frame + uint32_t(cameras.size()) - 1; }
    bool has_frame(uint32_t frame) const {
        return !empty() && frame >= first_frame && frame <= last_frame();
    }
    const Camera& at(uint32_t frame) const { return cameras[frame - first_frame]; }
};

// Builds the notes' camera from look-at form; vertical field of view in degrees.
Camera camera_look_at(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float vfov_degrees);
float camera_vfov_degrees(const Camera& camera);

struct Film {
    uint32_t width = 256;
    uint32_t height = 256;
    uint32_t spp = 64;
    uint32_t seed = 0;
};

// Which reflectance model a material uses; shaders/shared/data/scene_data.h (MATERIAL_*) has
// the same numbers and says what each one computes.
enum class MaterialType : uint32_t {
    diffuse = 0,     // Lambertian
    phong = 1,       // the notes' Phong lighting as an energy-normalised BRDF
    metal_rough = 2, // glTF metallic-roughness (GGX), anisotropic when anisotropy != 0
    mirror = 3,      // perfect specular reflection
    glass = 4,       // dielectric: smooth when roughness is 0, else rough GGX
    gooch = 5,       // the notes' warm/cool non-photorealistic shading
};

// glTF's alphaMode (the numbers are the GPU's ALPHA_*): opaque ignores alpha; mask cuts the
// surface out where alpha < alpha_cutoff; blend keeps each hit with probability alpha
// (stochastic transparency). Alpha is Material::alpha × the base colour texture's alpha ×
// the vertex colour's alpha.
enum class AlphaMode : uint32_t { opaque = 0, mask = 1, blend = 2 };

// An index into Scene::textures that refers to none.
constexpr uint32_t no_texture = 0xffffffffu;

// Every field is stored for every type (the GPU struct has room for all); each type reads
// the ones docs/scene-format.md lists for it. Colours are linear RGB.
struct Material {
    std::string name;
    MaterialType type = MaterialType::diffuse;
    glm::vec3 albedo{0.8f};   // diffuse reflectance / base colour / glass and mirror tint
    glm::vec3 emission{0.0f}; // emitted radiance
    bool two_sided = false;   // emit from both sides (surfaces always reflect on both)
    float roughness = 0.5f;   // perceptual roughness in [0, 1] (GGX alpha = roughness²)
    float metallic = 0.0f;    // [0, 1]
    float ior = 1.5f;         // index of refraction in [1, 4]
    float transmission = 0.0f; // [0, 1], glTF KHR_materials_transmission
    float anisotropy = 0.0f;   // [-1, 1]: stretches the highlight along the tangent (> 0)
                               // or the bitangent (< 0)
    float phong_exponent = 32.0f;
    float phong_ks = 0.5f; // weight of the Phong lobe
    // Phong's specular colour; metal_rough: glTF KHR_materials_specular's specularColorFactor
    // (the dielectric F0 is ((ior - 1) / (ior + 1))^2 times it, at most 1).
    glm::vec3 specular_color{1.0f};
    // metal_rough only: KHR_materials_specular's specularFactor (the dielectric specular
    // reflection's strength), KHR_materials_clearcoat (a GGX coat of F0 0.04 over the rest)
    // and KHR_materials_sheen (the Charlie sheen lobe over the base).
    float specular = 1.0f;
    float clearcoat = 0.0f;
    float clearcoat_roughness = 0.0f;
    glm::vec3 sheen_color{0.0f};
    float sheen_roughness = 0.0f;
    glm::vec3 gooch_cool{0.0f, 0.0f, 0.6f};
    glm::vec3 gooch_warm{0.6f, 0.0f, 0.0f};
    float gooch_alpha = 0.3f; // the notes' DiffuseCool: how much albedo the cool colour takes
    float gooch_beta = 0.3f;  // the notes' DiffuseWarm
    float normal_scale = 1.0f;
    // Glass only: light inside the object is attenuated as exp(-sigma t), with sigma =
    // -ln(attenuation_color) / attenuation_distance per channel (glTF KHR_materials_volume;
    // Beer-Lambert). An infinite distance (the default) attenuates nothing.
    glm::vec3 attenuation_color{1.0f};
    float attenuation_distance = std::numeric_limits<float>::infinity();
    AlphaMode alpha_mode = AlphaMode::opaque;
    float alpha = 1.0f;        // [0, 1]: glTF baseColorFactor's fourth component
    float alpha_cutoff = 0.5f; // mask only
    // Indices into Scene::textures, or no_texture.
    uint32_t base_color_texture = no_texture;  // multiplies albedo (rgb)
    uint32_t metal_rough_texture = no_texture; // glTF layout: G × roughness, B × metallic
    uint32_t normal_texture = no_texture;      // tangent-space normal map
    uint32_t emission_texture = no_texture;    // multiplies emission (rgb)
    // metal_rough's layers (glTF KHR_materials_clearcoat, _specular, _sheen): each multiplies
    // its factor by the channel the extension names. Colour textures (specular and sheen
    // colour) are sRGB-decoded; the others are data.
    uint32_t clearcoat_texture = no_texture;           // R × clearcoat
    uint32_t clearcoat_roughness_texture = no_texture; // G × clearcoat_roughness
    // The coat's own tangent-space normal map, over the interpolated normal (the base's
    // normal map does not tilt the coat); without one the coat follows the interpolated
    // normal.
    uint32_t clearcoat_normal_texture = no_texture;
    float clearcoat_normal_scale = 1.0f;
    uint32_t specular_texture = no_texture;        // A × specular
    uint32_t specular_color_texture = no_texture;  // rgb × specular_color
    uint32_t sheen_color_texture = no_texture;     // rgb × sheen_color
    uint32_t sheen_roughness_texture = no_texture; // A × sheen_roughness

    // Every texture slot, for code that renumbers or visits them all.
    std::array<uint32_t*, 11> texture_slots() {
        return {&base_color_texture,       &metal_rough_texture,
                &normal_texture,           &emission_texture,
                &clearcoat_texture,        &clearcoat_roughness_texture,
                &clearcoat_normal_texture, &specular_texture,
                &specular_color_texture,   &sheen_color_texture,
                &sheen_roughness_texture};
    }
    // Whether a metal_rough material needs the layers' code: a coat, a sheen, or a texture
    // on one of them or on the specular factors.
    bool has_layers() const {
        return type == MaterialType::metal_rough &&
               (clearcoat > 0.0f || sheen_color != glm::vec3(0.0f) ||
                specular_texture != no_texture || specular_color_texture != no_texture);
    }
};

enum class TextureKind : uint32_t { image = 0, brick = 1, perlin = 2, wood = 3, checker = 4, voronoi = 5 };

// How an image texture is read outside [0, 1) (glTF's sampler wrap modes; the numbers are the
// GPU's TEXTURE_WRAP_*).
enum class TextureWrap : uint32_t { repeat = 0, clamp = 1, mirror = 2 };

// An image (decoded to linear texels at load) or one of the notes' procedural patterns.
// The numbers of TextureKind are the GPU's TEXTURE_* kinds.
struct Texture {
    std::string name;
    TextureKind kind = TextureKind::image;
    uint32_t width = 0; // image only
    uint32_t height = 0;
    // Image only: width × height texels, row-major, row 0 at v = 0 (the top of the image,
    // as in glTF). LINEAR values: colour images stored in sRGB are decoded at load; normal
    // and metallic-roughness maps are kept as stored.
    std::vector<glm::vec4> texels;
    bool srgb_decoded = false;
    // Image only: the sampler. Texture coordinates are first mapped by uv_transform
    // (uv' = uv_matrix · uv + uv_offset: glTF's KHR_texture_transform), then wrapped per
    // axis, then read bilinearly between texel centres, or from the nearest texel.
    TextureWrap wrap_u = TextureWrap::repeat;
    TextureWrap wrap_v = TextureWrap::repeat;
    bool nearest = false;
    // Minified reads filtered through mip-maps (trilinear; linear filtering only): the
    // renderers' ray cones give the footprint. Off: always the full-size image.
    bool mipmaps = true;
    uint32_t uv_set = 0;       // 0: the mesh's uvs; 1: its uvs1 (glTF TEXCOORD_1)
    glm::mat2 uv_matrix{1.0f}; // column-major, as glm
    glm::vec2 uv_offset{0.0f};
    glm::vec3 color_a{1.0f}; // brick, checker: first colour; perlin: at noise -1; wood: early;
                             // voronoi: at distance 0 (cells: each cell mixes a and b)
    glm::vec3 color_b{0.0f}; // brick: mortar; checker: second; perlin: at +1; wood: late;
                             // voronoi: at distance 1 and beyond
    float scale = 1.0f;      // frequency: repetitions per unit of uv or of world space
    float param = 0.0f;      // brick: mortar width (fraction of a brick); perlin, wood: octaves;
                             // voronoi: the pattern (shader::VORONOI_*: F1, borders, cells)
};

// Sets texture.uv_matrix and uv_offset to glTF's KHR_texture_transform
// T(offset) · R(rotation) · S(scale): u' = cos r · sx u + sin r · sy v + offset.x,
// v' = -sin r · sx u + cos r · sy v + offset.y (rotation in radians).
void uv_transform_from_trs(glm::vec2 offset, float rotation, glm::vec2 scale, Texture& texture);

struct Sphere {
    glm::vec3 center{0.0f};
    float radius = 1.0f;
    uint32_t material = 0;
};

// A CSG shape (scene files' "csg" shapes, docs/csg.md): its tree in postfix order, solids
// and operations, traced by ray intervals (shaders/shared/integrators/csg.h). `kind` is a
// shader::CSG_* value; a solid's `params` are those csg.h reads for its kind, in the space
// that `world_to_local` maps the world into; operations use neither.
struct CsgNode {
    uint32_t kind = 0;
    glm::vec3 params{0.0f};
    glm::mat4 world_to_local{1.0f};
    uint32_t material = 0;
};

struct CsgShape {
    std::string name;
    std::vector<CsgNode> program;
    uint32_t material = 0; // the shape's own (a solid that names none uses it)
    glm::vec3 bounds_min{0.0f}, bounds_max{0.0f}; // world box of the tree's solid set
};

// How a patch shape is cut into triangles (scene files' "tessellation", docs/patches.md):
// adaptively, by the notes' flatness test (a Bezier curve is flat when its inner control
// points lie within the tolerance of its chord) to a tolerance in pixels at the patch's
// distance from the camera or in world units; or into a fixed number of segments per
// patch edge.
enum class TessellationMode : uint32_t { pixels, world, segments };
struct Tessellation {
    TessellationMode mode = TessellationMode::pixels;
    float tolerance = 0.5f;       // pixels or world units (the adaptive modes)
    uint32_t segments = 8;        // the segments mode's count per edge
    uint32_t max_segments = 64;   // adaptive modes: the most segments along a patch's side
};
constexpr uint32_t kMaxTessellationSegments = 1024;

// Bicubic Bezier patches (scene files' "bezier_patch" shapes): 16 world-space control
// points per patch, control_points[16 p + 4 j + i] = P_ij of patch p (i along u). Each
// backend tessellates them when the scene is prepared (tessellate_scene in
// engine/integrator/integrator.h): the GPU by kernels/bezier_tessellate.comp, Embree's by
// the same code in C++.
struct BezierPatchSet {
    std::string name;
    std::vector<glm::vec3> control_points;
    uint32_t material = 0;
    Tessellation tessellation;
    size_t patch_count() const { return control_points.size() / 16; }
};

// A NURBS surface (scene files' "nurbs" shapes, docs/patches.md): degrees, knot vectors
// (count + degree + 1 knots each, non-decreasing) and a count_u × count_v grid of weighted
// control points, stored homogeneous as (w x, w y, w z, w), world space, u fastest.
// Tessellated like the patches (tessellate_scene): the GPU by kernels/nurbs_tessellate.comp,
// Embree's by the same code in C++.
constexpr uint32_t kMaxNurbsDegree = 7;
struct NurbsSurface {
    std::string name;
    uint32_t degree_u = 3, degree_v = 3;
    uint32_t count_u = 0, count_v = 0;
    std::vector<float> knots_u, knots_v;
    std::vector<glm::vec4> control_points;
    uint32_t material = 0;
    Tessellation tessellation;
};

// Cubic Bezier splines drawn as tubes (scene files' "bezier_curve" shapes, docs/patches.md):
// each curve is 3n + 1 world-space control points, n cubics that share their joints (so
// C0 by construction). `continuity` is what the scene asks of the joins; the reader warns
// where the control points break it (curve_joins_breaking). tessellate_scene cuts each
// curve into rings of `sides` vertices `radius` from it, on rotation-minimising frames,
// each cubic into segments by the notes' flatness test (or a fixed count), capped at both
// ends.
enum class CurveContinuity { c0, g1, c1 };
struct BezierCurveSet {
    std::string name;
    std::vector<std::vector<glm::vec3>> curves;
    float radius = 0.01f;
    uint32_t sides = 8;
    CurveContinuity continuity = CurveContinuity::c0;
    Tessellation tessellation;
    uint32_t material = 0;
};

// The joins of `points` (3n + 1 control points; join k is point 3k, 1 <= k < n) where the
// curve is not as `continuity` asks: G1, the tangents into and out of the join point the
// same way (within 10^-3 rad); C1, they are also equal (within 10^-3 of their length).
// A zero tangent beside a join breaks G1 (it has no direction).
std::vector<size_t> curve_joins_breaking(const std::vector<glm::vec3>& points,
                                         CurveContinuity continuity);

// An implicit surface (scene files' "implicit" shapes, docs/patches.md): the notes'
// Appendix D force fields around control points, summed; the surface is where the sum is
// `threshold`. `field` is a shader::IMPLICIT_* value. Polygonised like the patches
// (tessellate_scene) by the notes' octree, to `resolution` cells across the cube around it,
// or, when `traced`, kept as it is and traced directly by the traversals' root finder
// (shared/geometry/implicit_trace.h; engine/render/flat_scene.cpp writes its records).
struct ImplicitBall {
    glm::vec3 center{0.0f};
    float strength = 1.0f; // a
    float radius = 1.0f;   // b (for blobby molecules, the length 1 / sqrt(b))
};
struct ImplicitSurface {
    std::string name;
    uint32_t field = 1;
    float threshold = 0.5f;
    std::vector<ImplicitBall> balls;
    uint32_t resolution = 128; // a power of two, 8 to 1024
    uint32_t material = 0;
    bool traced = false; // "render": "trace"
};

// The box around an implicit surface: every ball's reach (its radius for metaballs and soft
// objects; for blobby molecules where its field falls below a thousandth of the threshold).
void implicit_bounds(const ImplicitSurface& surface, glm::vec3& lo, glm::vec3& hi);

// Triangles in world space (transforms are applied on load), or, for a mesh that
// `instanced` marks, in its own space, drawn only where Scene::instances place it.
// `triangle_materials` is either empty (every triangle uses `material`) or holds one index
// per triangle.
struct TriangleMesh {
    std::string name;
    bool instanced = false;
    std::vector<glm::vec3> positions;
    std::vector<uint32_t> indices; // three per triangle
    // Optional per-vertex attributes: empty, or one per position. Normals are unit, in
    // world space.
    std::vector<glm::vec3> normals; // (in the mesh's own space when instanced)
    std::vector<glm::vec2> uvs;
    std::vector<glm::vec2> uvs1;   // a second set (glTF TEXCOORD_1), for textures that ask
    std::vector<glm::vec4> colors; // linear RGBA (glTF COLOR_0): multiplies the base colour
    uint32_t material = 0;
    std::vector<uint32_t> triangle_materials;
    // The polygons the triangles were cut from, as a mesh file gave them (OBJ and PLY faces
    // of any size: their sizes and their corners, indices into positions), for subdivision
    // surfaces; empty when the triangles are the faces (glTF, scene quads).
    std::vector<uint32_t> face_sizes;
    std::vector<uint32_t> face_corners;
    size_t triangle_count() const { return indices.size() / 3; }
};

// One placement of an instanced mesh (Scene::meshes[mesh], whose `instanced` is set):
// `transform` takes its positions to world space. Traced through a two-level BVH, so a mesh
// placed 10^4 times is stored once (docs/architecture.md, "Instances"). The transform's
// linear part has a positive determinant: mirroring placements are stored as world-space
// copies instead (add_instance in scene/transform.h decides).
struct MeshInstance {
    uint32_t mesh = 0;
    glm::mat4 transform{1.0f};
};

enum class LightType : uint32_t { point = 0, spot = 1, directional = 2 };

// A punctual light. Point and spot: radiant intensity in W/sr (linear RGB) at `position`.
// Spot: the notes' falloff (max(L·S, 0))^spot_exponent about the unit axis `direction`
// (L the unit vector from the light to the point lit), and, when cone_cos > -1, a hard
// cone: nothing outside the half-angle whose cosine is cone_cos. Directional: `intensity`
// is the irradiance (W/m²) on a surface facing it, arriving along `direction` (the way the
// light travels, unit); `position` is unused.
struct PointLight {
    LightType type = LightType::point;
    glm::vec3 position{0.0f};
    glm::vec3 intensity{1.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};
    float spot_exponent = 0.0f; // 0: no falloff
    float cone_cos = -1.0f;     // -1: no hard cone
};

// Radiance arriving from infinitely far away in every direction: an equirectangular image
// (+Y up; the direction d maps to u = 0.5 + atan2(d.x, -d.z) / 2π, v = acos(d.y) / π)
// scaled by `intensity`. Without a texture, Scene::background is the environment.
struct Environment {
    uint32_t texture = no_texture; // index into Scene::textures
    float intensity = 1.0f;
};

// Parameters of the radiosity integrator (the integrator object's keys, docs/scene-format.md).
enum class RadiositySolver : uint32_t { jacobi, gauss_seidel, progressive };
enum class FormFactorMethod : uint32_t { contour, monte_carlo, hemicube };
struct RadiositySettings {
    float patch_size = 0.0f; // longest patch edge before adaptive subdivision; 0: diagonal / 8
    RadiositySolver solver = RadiositySolver::gauss_seidel;
    FormFactorMethod form_factors = FormFactorMethod::contour;
    uint32_t samples = 8;              // sample points per patch pair (contour, monte_carlo)
    uint32_t hemicube_resolution = 64; // pixels across the hemicube's top face
    float tolerance = 1e-3f;           // stop when the residual / emitted power falls below
    uint32_t max_iterations = 10000;   // sweeps (jacobi, gauss_seidel) or shooting steps
    uint32_t shoot_batch = 8;          // patches shot per progressive step
    bool adaptive = true;              // subdivide where the radiance changes fast
    uint32_t subdivision_levels = 1;   // adaptive rounds, each one level finer at most
    float gradient_threshold = 0.3f;   // change across a patch / mean radiance that splits it
    uint32_t max_patches = 20000;
    bool final_gather = false; // display: one gather bounce into the solution, not Gouraud
};

// The ambient-occlusion views (integrators "ao" and "ssao") and the occlusion of the
// Whitted ambient term (the integrator object's ao_* keys, docs/scene-format.md). Lengths
// are in scene units; 0 means automatic (resolve_ao_settings in render/ao_settings.h).
struct AoSettings {
    float radius = 0.0f;       // SSAO hemisphere radius; 0: a tenth of the bounds' diagonal
    float max_distance = 0.0f; // ray-traced AO: occluders farther away are ignored; 0: radius
    float bias = 0.025f;       // SSAO depth bias, a fraction of the radius
    uint32_t samples = 16;     // SSAO kernel samples; ray-traced AO rays per pixel sample
    uint32_t blur = 2;         // SSAO depth-aware blur radius in pixels; 0: no blur
};

// The photon mapper (integrator "photon"; the integrator object's photon_* keys,
// docs/photon-mapping.md). Progressive: every image pass traces a fresh photon map, with a
// radius that shrinks as r²_{i+1} = r²_i (i + alpha) / (i + 1).
struct PhotonSettings {
    uint32_t photons = 100000;        // photons emitted per pass, over all lights
    float radius = 0.0f;              // gather radius of the first pass; 0: automatic
    float alpha = 2.0f / 3.0f;        // progressive photon mapping's alpha, in (0, 1)
    uint32_t final_gather = 0;        // final-gather rays per camera sample; 0: none
};

// Where in the scene file a value was read (for errors found after loading).
struct SourcePlace {
    std::string json_path; // empty when the value did not come from the file
    int line = 0;
    int column = 0;
};

struct Scene {
    std::string source; // file it came from, for messages
    Camera camera;
    CameraAnimation camera_animation; // empty for a still camera
    Film film;
    // The integrator's name; engine/integrator's registry knows which names exist and checks
    // it (naming integrator_place when the name came from the scene file).
    std::string integrator = "path";
    SourcePlace integrator_place;
    uint32_t max_depth = 8;
    RadiositySettings radiosity;
    AoSettings ao;
    PhotonSettings photon;
    glm::vec3 background{0.0f}; // radiance of a uniform environment seen by escaping rays
    Environment environment;    // an image environment, which replaces `background`
    float ambient = 0.1f;       // strength of the Whitted integrator's ambient term
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<Sphere> spheres;
    std::vector<TriangleMesh> meshes;
    std::vector<MeshInstance> instances;
    std::vector<PointLight> point_lights;
    std::vector<SdfObject> sdf_objects; // scene files' "sdf" (docs/sdf.md)
    std::vector<CsgShape> csg_shapes;   // scene files' "csg" shapes (docs/csg.md)
    // Patch shapes not yet tessellated (docs/patches.md): tessellate_scene turns each into a
    // mesh; the backends draw only triangles.
    std::vector<BezierPatchSet> bezier_patches;
    std::vector<NurbsSurface> nurbs_surfaces; // likewise
    std::vector<ImplicitSurface> implicit_surfaces; // likewise (polygonised; or traced)
    std::vector<BezierCurveSet> bezier_curves;      // likewise (tubes)
    SdfRenderSettings sdf_render;
    // Set when adapt_scene_to_integrator has made the scene the curvature view
    // (engine/integrator/curvature.h): the colour ramp's full scale, in 1 / length².
    float curvature_view_scale = 0.0f;
    // Which curvature the view shows (integrator.curvature, --curvature): the notes'
    // Gaussian curvature (angle deficit), or the mean curvature (the cotangent formula).
    bool curvature_view_mean = false;

    // Triangles drawn: those of the world-space meshes, and each instanced mesh's once per
    // instance.
    size_t triangle_count() const;
    // Any emissive material in use, punctual light, background or environment.
    bool has_emitters() const;
};

// Points scene.camera at frame `frame` of its animation; an InputError naming the scene file
// when it has no animation or the frame lies outside it.
void select_frame(Scene& scene, uint64_t frame);

} // namespace lantern
