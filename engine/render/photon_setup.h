// What both photon mappers (engine/gpu, engine/cpu) derive from the scene before tracing:
// the lights photons leave from with their powers, the scene's bounding sphere, the gather
// radius of each progressive pass, and the size of the hash table.
#pragma once

#include "render/flat_scene.h"
#include "shared/data/photon_data.h"

#include <string>
#include <vector>

namespace lantern {

// The photons one pass stored, as both backends return them for tests and benchmarks.
struct PhotonMaps {
    std::vector<shader::GpuPhoton> global;
    std::vector<shader::GpuPhoton> caustic;
    glm::vec3 emitted{0.0f}; // power the pass's photons left the lights with (W)
};

// What a photon-mapped render measured, summed over its passes.
struct PhotonStats {
    uint64_t photons_traced = 0;
    uint64_t photons_stored = 0; // both maps
    uint64_t gather_queries = 0; // camera samples shaded from the maps
    double trace_ms = 0.0;       // photon tracing (GPU timestamps, or CPU wall clock)
    double build_ms = 0.0;       // map building
    double gather_ms = 0.0;      // the camera pass
};

// InputError when a setting is out of range (zero photons, a negative radius, alpha
// outside (0, 1), a final gather of more than 256 rays).
void check_photon_settings(const PhotonSettings& settings, const std::string& file = "");

// Every light with its emitted power (W, linear RGB) and the probability of choosing it,
// proportional to its mean power: an area emitter area × π × Le (twice if two-sided), a
// point light 4π I, a spot the intensity integrated over its cone and falloff, a
// directional light irradiance × π R² (R: the scene's bounding radius), the environment
// (frame.background or its map) π R² ∫ L dω. Empty when nothing emits.
std::vector<shader::GpuPhotonLight> photon_lights(const FlatScene& flat, glm::vec4 bounds,
                                                  const shader::FrameParams& frame);

// ∫ L dω over the sphere of directions of the environment the frame describes: 4π × the
// constant background, or the sum over the map's texels of radiance × intensity × the
// texel's solid angle (the same piecewise-constant map that sample_environment samples).
glm::vec3 environment_integral(const FlatScene& flat, const shader::FrameParams& frame);

// Total power of photon_lights (for the power bookkeeping).
glm::vec3 total_photon_power(const std::vector<shader::GpuPhotonLight>& lights);

// Centre and radius of a sphere around every primitive.
glm::vec4 scene_bounding_sphere(const FlatScene& flat);

// The first pass's gather radius: the setting, or (0) one that holds about 50 photons on a
// surface lit by N photons spread over the scene's whole area.
float initial_photon_radius(const PhotonSettings& settings, const FlatScene& flat);

// Progressive photon mapping (Knaus & Zwicker 2011): the radius of pass `pass` (0-based),
// r²_{i+1} = r²_i (i + alpha) / (i + 1) from r_1 = r0.
float progressive_radius(float r0, float alpha, uint32_t pass);

// Everything a photon mapper of either backend derives from the scene before its passes.
struct PhotonSetup {
    PhotonSettings settings;
    uint32_t max_bounces = 8; // the scene's max_depth, at most PHOTON_MAX_BOUNCES
    glm::vec4 bounds{0.0f};   // scene_bounding_sphere
    float radius0 = 0.0f;     // initial_photon_radius
    std::vector<shader::GpuPhotonLight> lights;
};

// InputError (check_photon_settings) on bad settings.
PhotonSetup prepare_photons(const Scene& scene, const FlatScene& flat,
                            const shader::FrameParams& frame);

// Hash-table entries for a map of `photons` photons: a power of two near the count,
// within [1024, 2^22] (the scan's dispatch limit is far above).
uint32_t photon_table_size(uint32_t photons);

} // namespace lantern
