// The engine's one way to render (DESIGN decision 4): a scene is prepared once per backend
// (PreparedScene: the flat scene and its BVH on the GPU, or the flat scene and its Embree
// scene), and make_integrator(name, prepared) gives the integrator of that name on that
// backend. Every integrator answers one call, render(options), with the image of the crop,
// its extra EXR layers and its statistics. The CLI, the bench and the tests render only
// through this; the names, their descriptions and their factories are the registry in
// registry.cpp, which is also what checks a scene file's integrator.type.
#pragma once

#include "core/render.h"
#include "io/exact_film.h"
#include "io/image.h"
#include "scene/scene.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lantern {

namespace vk {
class Context;
}
namespace gpu {
class PreparedScene;
}
namespace cpu {
class PreparedScene;
}

enum class Backend { gpu, embree };

const char* backend_name(Backend backend); // "gpu" or "embree"
// "gpu" or "embree"; InputError naming `what` (an option, say) otherwise.
Backend parse_backend(const std::string& name, const std::string& what = "--backend");
// Both backends, for tests that run once per backend.
const std::vector<Backend>& all_backends();

struct RenderOutput {
    Image beauty;                   // the EXR's R, G, B: the crop of options.crop
    std::vector<ImageLayer> layers; // extra EXR layers (AOVs), crop-sized; may be empty
    RenderStats stats;
    // The exact sums beauty and layers were developed from (io/exact_film.h), for the
    // integrators that add samples per pixel (all but ao and ssao): what `render --sums`
    // stores so that `merge` adds runs exactly.
    std::optional<ExactFilm> film;
};

// A scene prepared for one backend, built once and borrowed by every integrator made from
// it (so two integrators over one scene build one BVH). Keeps references to the scene and,
// on the GPU, to the Vulkan context: both must outlive it.
class PreparedScene {
  public:
    // `ctx` is needed for (and only read by) Backend::gpu.
    PreparedScene(const Scene& scene, Backend backend, vk::Context* ctx = nullptr);
    PreparedScene(Scene&&, Backend, vk::Context* = nullptr) = delete; // would dangle
    ~PreparedScene();
    PreparedScene(const PreparedScene&) = delete;
    PreparedScene& operator=(const PreparedScene&) = delete;

    Backend backend() const { return backend_; }
    // The scene rendered: the one given, or its copy with Bezier patches tessellated.
    const Scene& scene() const { return *scene_; }
    // The backend's part; std::logic_error when asked for the other backend's.
    const gpu::PreparedScene& gpu() const;
    const cpu::PreparedScene& cpu() const;

  private:
    std::unique_ptr<Scene> tessellated_; // when the scene had patches
    const Scene* scene_;
    Backend backend_;
    std::unique_ptr<gpu::PreparedScene> gpu_;
    std::unique_ptr<cpu::PreparedScene> cpu_;
};

class Integrator {
  public:
    virtual ~Integrator() = default;
    // options.crop (the whole frame when empty), options.spp samples from
    // options.sample_offset, in passes that honour the time limit, cancel flag and progress
    // callback. InputError for options the integrator cannot honour; DeviceError on the GPU.
    virtual RenderOutput render(const RenderOptions& options) = 0;
};

struct IntegratorInfo {
    const char* name;
    const char* description; // one line for --help
    bool exact_sums = false; // its RenderOutput has a film (exact sums: io/exact_film.h)
};

// Every integrator, in the order --help lists them.
const std::vector<IntegratorInfo>& integrators();
// Whether integrator `name` (a known one) hands back its exact sums.
bool integrator_keeps_sums(const std::string& name);
// InputError when `name` is none of them, listing them; it names `place` (a scene file's
// integrator.type) when that is given, else `what` (a command-line option, say).
void check_integrator_name(const std::string& name, const std::string& file = "",
                           const SourcePlace& place = {}, const std::string& what = "integrator");
// The scene's integrator name checked, with its place in the scene file.
void check_scene_integrator(const Scene& scene);

// What the scene's integrator needs changed before the scene is prepared: radiosity cuts its
// patches from world-space triangles, so its instances become world-space copies
// (expand_instances; InputError beyond the memory budget), and the curvature view is the
// Whitted integrator over a scene it recolours (make_curvature_view, integrator/curvature.h).
// The others take scenes as they are.
void adapt_scene_to_integrator(Scene& scene);

// Every Bezier patch, NURBS and implicit shape of `scene` tessellated (implicit ones
// polygonised; Bezier curves cut into tubes on the host for either backend) by `backend` (the GPU's kernels, or the same code in C++ for Embree) into a
// mesh appended to scene.meshes; scene.bezier_patches, nurbs_surfaces and bezier_curves are
// then empty,
// and implicit_surfaces holds only those traced directly ("render": "trace"). PreparedScene does this to a copy when it is given patches; callers that
// adapt the scene first (the curvature view colours meshes) call it before
// adapt_scene_to_integrator. InputError beyond the memory budget.
struct TessellationReport {
    size_t patches = 0;  // Bezier patches
    size_t surfaces = 0; // NURBS surfaces
    size_t implicit = 0; // implicit surfaces (polygonised)
    size_t curves = 0;   // Bezier curves (tubes)
    uint64_t triangles = 0;
    double milliseconds = 0.0; // wall time of the tessellation (plan, kernels, read-back)
};
TessellationReport tessellate_scene(Scene& scene, Backend backend, vk::Context* ctx);
bool has_surfaces_to_tessellate(const Scene& scene);

// The integrator `name` over `scene`, on the scene's backend. InputError for an unknown
// name, or for a scene the integrator cannot render (SDF objects in radiosity, none in
// sdf-steps, bad photon settings).
std::unique_ptr<Integrator> make_integrator(const std::string& name, const PreparedScene& scene);

// Prepares `scene` for `backend`, makes its integrator (scene.integrator) and renders: for
// one-off renders (the scene is prepared anew each call).
RenderOutput render_scene(const Scene& scene, Backend backend, vk::Context* ctx,
                          const RenderOptions& options);

} // namespace lantern
