// Camera animation: the interpolants that turn keyframes into a camera per frame
// (Scene::camera_animation).
//
// - glTF animation samplers (glTF 2.0, section 3.11): STEP, LINEAR (quaternions by
//   spherical linear interpolation, the shorter way) and CUBICSPLINE (cubic Hermite
//   segments with the file's in- and out-tangents, scaled by the key interval); before
//   the first key and after the last a track holds its end value.
// - A JSON scene's camera_path: keys at frame numbers joined by the notes' Overhauser
//   cubics ("Curves and surfaces": a Bezier cubic through the data points, control points
//   B + (C − A)/6 and C − (D − B)/6, evaluated by de Casteljau's nested linear
//   interpolations), with the tangent scaled by the key spacing where keys are not evenly
//   spaced, and the end keys doubled; or straight lines.
// Written here: the notes teach the curves, and the glTF formulas are a few lines each.
#pragma once

#include "scene/scene.h"

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace lantern {

enum class KeyInterpolation { step, linear, cubic_spline };

struct KeyTrack {
    std::vector<float> times;      // seconds, strictly increasing, at least one key
    std::vector<glm::vec4> values; // per key; cubic_spline: three per key (in-tangent,
                                   // value, out-tangent); vec3 tracks leave w at 0
    KeyInterpolation interpolation = KeyInterpolation::linear;
    bool rotation = false; // unit quaternions (x, y, z, w), normalised after interpolation
};

// The track's value at time t.
glm::vec4 sample_track(const KeyTrack& track, float t);

// The point at u in [0, 1] of the Bezier cubic with control points p0..p3.
glm::vec3 bezier_point(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, float u);

struct CameraKey {
    uint32_t frame = 0;
    Camera camera;
    std::optional<glm::vec3> target; // when the key gave look_at
};

enum class PathInterpolation { linear, overhauser };

// A camera for every frame from the first key's to the last's. Keys have strictly
// increasing frames; a key's frame is that key's camera exactly. Between keys, positions
// (and look_at targets when every key has one, else the viewing directions) and up vectors
// follow the curve; directions and up are renormalised; plane distance, aperture and focus
// distance are interpolated linearly.
CameraAnimation sample_camera_path(const std::vector<CameraKey>& keys,
                                   PathInterpolation interpolation);

} // namespace lantern
