#include "scene/camera_animation.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>

namespace lantern {

namespace {

glm::vec4 finish(const KeyTrack& track, glm::vec4 v) {
    if (!track.rotation) return v;
    const float n = glm::length(v);
    return n > 0.0f ? v / n : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
}

glm::quat as_quat(glm::vec4 v) { return glm::quat(v.w, v.x, v.y, v.z); }

} // namespace

glm::vec4 sample_track(const KeyTrack& track, float t) {
    const size_t n = track.times.size();
    const bool cubic = track.interpolation == KeyInterpolation::cubic_spline;
    auto value = [&](size_t k) { return track.values[cubic ? 3 * k + 1 : k]; };
    if (n == 1 || t <= track.times.front()) return finish(track, value(0));
    if (t >= track.times.back()) return finish(track, value(n - 1));
    // The key interval [k, k + 1] holding t.
    const size_t k = size_t(std::upper_bound(track.times.begin(), track.times.end(), t) -
                            track.times.begin()) - 1;
    const float t0 = track.times[k], t1 = track.times[k + 1];
    const float dt = t1 - t0;
    const float u = (t - t0) / dt;
    switch (track.interpolation) {
    case KeyInterpolation::step:
        return finish(track, value(k));
    case KeyInterpolation::linear:
        if (track.rotation) {
            const glm::quat q = glm::slerp(as_quat(value(k)), as_quat(value(k + 1)), u);
            return finish(track, glm::vec4(q.x, q.y, q.z, q.w));
        }
        return glm::mix(value(k), value(k + 1), u);
    case KeyInterpolation::cubic_spline: {
        const glm::vec4 p0 = value(k), p1 = value(k + 1);
        const glm::vec4 b0 = track.values[3 * k + 2] * dt; // out-tangent of key k
        const glm::vec4 a1 = track.values[3 * (k + 1)] * dt; // in-tangent of key k + 1
        const float u2 = u * u, u3 = u2 * u;
        return finish(track, (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * b0 +
                                 (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * a1);
    }
    }
    return value(k);
}

glm::vec3 bezier_point(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, float u) {
    const glm::vec3 a = glm::mix(p0, p1, u), b = glm::mix(p1, p2, u), c = glm::mix(p2, p3, u);
    const glm::vec3 d = glm::mix(a, b, u), e = glm::mix(b, c, u);
    return glm::mix(d, e, u);
}

CameraAnimation sample_camera_path(const std::vector<CameraKey>& keys,
                                   PathInterpolation interpolation) {
    CameraAnimation anim;
    if (keys.empty()) return anim;
    anim.first_frame = keys.front().frame;
    const bool targets = std::all_of(keys.begin(), keys.end(),
                                     [](const CameraKey& k) { return k.target.has_value(); });
    // The curve through the keys' values of one vector property at frame f in segment i.
    auto curve = [&](size_t i, float f, auto get) {
        const size_t n = keys.size();
        const CameraKey &b = keys[i], &c = keys[i + 1];
        const float tb = float(b.frame), tc = float(c.frame);
        const float u = (f - tb) / (tc - tb);
        if (interpolation == PathInterpolation::linear) return glm::mix(get(b), get(c), u);
        const CameraKey& a = keys[i == 0 ? 0 : i - 1];
        const CameraKey& d = keys[std::min(i + 2, n - 1)];
        const float ta = float(a.frame), td = float(d.frame);
        // Overhauser's control points, the tangent (C − A)/(tC − tA) per frame times a third
        // of the segment: (C − A)/6 for evenly spaced keys, as in the notes.
        const glm::vec3 p1 = get(b) + (get(c) - get(a)) * ((tc - tb) / (3.0f * (tc - ta)));
        const glm::vec3 p2 = get(c) - (get(d) - get(b)) * ((tc - tb) / (3.0f * (td - tb)));
        return bezier_point(get(b), p1, p2, get(c), u);
    };
    const uint32_t last = keys.back().frame;
    size_t i = 0;
    for (uint32_t frame = anim.first_frame; frame <= last; ++frame) {
        if (keys.size() == 1) {
            anim.cameras.push_back(keys[0].camera);
            break;
        }
        while (i + 2 < keys.size() && frame > keys[i + 1].frame) ++i;
        const CameraKey &b = keys[i], &c = keys[i + 1];
        // A key's frame is its camera exactly, as the same camera given as a still one.
        if (frame == b.frame || frame == c.frame) {
            anim.cameras.push_back(frame == b.frame ? b.camera : c.camera);
            continue;
        }
        const float f = float(frame);
        const float u = (f - float(b.frame)) / float(c.frame - b.frame);
        Camera cam;
        cam.position = curve(i, f, [](const CameraKey& k) { return k.camera.position; });
        if (targets)
            cam.direction = curve(i, f, [](const CameraKey& k) { return *k.target; }) -
                            cam.position;
        else
            cam.direction = curve(i, f, [](const CameraKey& k) { return k.camera.direction; });
        cam.up = curve(i, f, [](const CameraKey& k) { return k.camera.up; });
        if (glm::length(cam.direction) > 0.0f) cam.direction = glm::normalize(cam.direction);
        if (glm::length(cam.up) > 0.0f) cam.up = glm::normalize(cam.up);
        cam.plane_distance = glm::mix(b.camera.plane_distance, c.camera.plane_distance, u);
        cam.aperture_radius = glm::mix(b.camera.aperture_radius, c.camera.aperture_radius, u);
        cam.focus_distance = glm::mix(b.camera.focus_distance, c.camera.focus_distance, u);
        anim.cameras.push_back(cam);
    }
    return anim;
}

} // namespace lantern
