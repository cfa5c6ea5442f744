// The notes' screen-space ambient occlusion, from the G-buffer alone:
//   1. per pixel, `samples` points (8–32 in the notes) of a kernel in the normal-oriented
//      hemisphere of radius `radius` about the pixel's surface point, the kernel rotated
//      about the normal by a per-pixel random angle (so the banding of a small kernel
//      becomes noise, which the blur removes);
//   2. each point is projected to the screen (project_to_film) and its depth compared with
//      that of the surface the G-buffer holds there (the texel's tangent plane, met by the
//      camera ray through the point);
//   3. a surface nearer the camera than the point (by more than `bias`) occludes it,
//   4. weighted by ssao_falloff: geometry much nearer than the pixel's own point is a
//      separate object in front and does not count (the range check);
//   then a depth-aware blur (the low-pass pass) averages each pixel with the neighbours
//   that lie on the same surface (similar depth and normal).
// A point that projects outside the image or onto the background counts as unoccluded.
//
// Included INSIDE a kernel context (no include guard), which must provide
// `FrameParams frame`, `GpuGBufferTexel gbuffer[]` (frame.width × frame.height, row-major)
// and, for the blur, `float ssao_raw[]`; shared/data/ao_data.h included before it.

// Depth of the surface seen along the camera ray through q, from the G-buffer texel o of
// q's pixel: the texel's tangent plane met by that ray, so that a plane's depth is exact
// between pixel centres (no false occlusion at grazing angles); o's own depth when the ray
// runs along the plane.
INLINE float ssao_surface_depth(FrameParams frame, GpuGBufferTexel o, vec3 q) {
    vec3 eye = vec3(frame.camera_position);
    vec3 d = q - eye;
    vec3 n = vec3(o.normal);
    float denom = dot(n, d);
    float s = denom != 0.0f ? dot(vec3(o.position_depth) - eye, n) / denom : -1.0f;
    if (s > 0.0f && s < 2.0f) return s * view_depth(frame, q);
    return view_depth(frame, vec3(o.position_depth));
}

INLINE float ssao_pixel(uint x, uint y, AoPassParams params) {
    uint pixel = y * frame.width + x;
    GpuGBufferTexel g = gbuffer[pixel];
    if (!(g.position_depth.w > 0.0f) || params.samples == 0u) return 1.0f;
    vec3 p = vec3(g.position_depth);
    vec3 n = vec3(g.normal);
    float zp = view_depth(frame, p);
    // the kernel's frame about the normal, turned by this pixel's angle
    vec3 t;
    vec3 b;
    orthonormal_basis(n, t, b);
    float angle = TWO_PI * bits_to_unit_float(rng_hash(pixel, 0u, AO_DIM_ROTATION, frame.seed));
    float c = cos(angle);
    float s = sin(angle);
    vec3 tr = c * t + s * b;
    vec3 br = c * b - s * t;
    float occlusion = 0.0f;
    for (uint k = 0u; k < params.samples; ++k) {
        vec3 local = ssao_kernel_sample(k, params.samples);
        vec3 q = p + params.radius * (local.x * tr + local.y * br + local.z * n);
        float zq = view_depth(frame, q);
        if (!(zq > 0.0f)) continue;
        vec2 film = project_to_film(frame, q);
        if (!(film.x >= 0.0f && film.y >= 0.0f && film.x < float(frame.width) &&
              film.y < float(frame.height)))
            continue;
        GpuGBufferTexel o = gbuffer[uint(film.y) * frame.width + uint(film.x)];
        if (!(o.position_depth.w > 0.0f)) continue;
        float zs = ssao_surface_depth(frame, o, q);
        if (zs < zq - params.bias) occlusion += ssao_falloff(zp - zs, params.radius);
    }
    return 1.0f - occlusion / float(params.samples);
}

// The depth-aware blur of ssao_raw over a (2·blur + 1)² window: neighbours count by how
// close their depth is to the centre's (within half the radius) and how alike their normal.
INLINE float ssao_blur_pixel(uint x, uint y, AoPassParams params) {
    uint pixel = y * frame.width + x;
    GpuGBufferTexel g = gbuffer[pixel];
    if (!(g.position_depth.w > 0.0f)) return 1.0f;
    float zc = view_depth(frame, vec3(g.position_depth));
    vec3 nc = vec3(g.normal);
    int r = int(params.blur);
    float sum = 0.0f;
    float weight_sum = 0.0f;
    for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
            int qx = int(x) + dx;
            int qy = int(y) + dy;
            if (qx < 0 || qy < 0 || qx >= int(frame.width) || qy >= int(frame.height)) continue;
            uint q = uint(qy) * frame.width + uint(qx);
            GpuGBufferTexel o = gbuffer[q];
            if (!(o.position_depth.w > 0.0f)) continue;
            float dz = abs(view_depth(frame, vec3(o.position_depth)) - zc);
            float w = max(0.0f, 1.0f - dz / (0.5f * params.radius)) *
                      max(0.0f, dot(nc, vec3(o.normal)));
            if (dx == 0 && dy == 0) w = 1.0f;
            sum += w * ssao_raw[q];
            weight_sum += w;
        }
    }
    return sum / weight_sum;
}
