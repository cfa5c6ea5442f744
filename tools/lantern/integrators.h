// The integrators `lantern render` offers, on each backend. Adding an integrator means adding
// one entry to the table in integrators.cpp (and the scene's "integrator" field accepts it).
#pragma once

#include "core/render.h"
#include "io/image.h"
#include "scene/scene.h"
#include "vk/context.h"

#include <functional>
#include <string>
#include <vector>

namespace lantern::cli {

enum class Backend { gpu, embree };

struct RenderOutput {
    Image beauty;                   // the EXR's R, G, B
    std::vector<ImageLayer> layers; // extra EXR layers (AOVs), may be empty
    RenderStats stats;
};

struct IntegratorEntry {
    const char* name;
    const char* description;
    // `ctx` is null for the embree backend.
    std::function<RenderOutput(const Scene&, Backend, vk::Context*, const RenderOptions&)> render;
};

const std::vector<IntegratorEntry>& integrators();
// Throws InputError naming the known ones when `name` is not among them.
const IntegratorEntry& find_integrator(const std::string& name);

// Only the path-tracing kernel compiles a scene's SDF functions; the other integrators
// would render its SDF objects as if they were not there, so they call this first.
void reject_sdf_objects(const Scene& scene, const char* integrator);

} // namespace lantern::cli
