// The notes' camera (getRayDir): the eye looks along `direction` at a viewing plane
// `plane distance` away whose half-height is 1; image x grows along cross(direction, up).
// A thin lens of radius `aperture` focused at `focus distance` adds depth of field.
#ifndef LANTERN_SHARED_CAMERA_H
#define LANTERN_SHARED_CAMERA_H
#include "shared/math/sampling.h"
#include "shared/data/scene_data.h"

SHARED_BEGIN

// `film` is a continuous position in pixels: (0,0) is the top-left corner of the image.
INLINE void camera_ray(FrameParams frame, vec2 film, vec2 lens_u, OUT(vec3) origin,
                       OUT(vec3) direction) {
    vec3 eye = vec3(frame.camera_position);
    vec3 forward = vec3(frame.camera_direction);
    vec3 up = vec3(frame.camera_up);
    vec3 side = vec3(frame.camera_side);
    float plane_distance = frame.camera_position.w;
    float w = float(frame.width);
    float h = float(frame.height);
    vec2 p = vec2(2.0f * film.x / w - 1.0f, 1.0f - 2.0f * film.y / h);
    p.x *= w / h;
    vec3 pinhole = normalize(p.x * side + p.y * up + plane_distance * forward);
    float aperture = frame.camera_direction.w;
    if (aperture <= 0.0f) {
        origin = eye;
        direction = pinhole;
        return;
    }
    float focus = frame.camera_up.w;
    vec3 focal_point = eye + pinhole * (focus / dot(pinhole, forward));
    vec2 lens = aperture * sample_concentric_disk(lens_u);
    origin = eye + lens.x * side + lens.y * up;
    direction = normalize(focal_point - origin);
}

SHARED_END
#endif
