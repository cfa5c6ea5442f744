// The rectangle an accumulation buffer holds, shared by every kernel that adds samples per
// pixel (path tracer, photon gather, radiosity display).
#ifndef LANTERN_SHARED_ACCUM_WINDOW_H
#define LANTERN_SHARED_ACCUM_WINDOW_H
#include "shared/math/prelude.h"

SHARED_BEGIN

// 16 bytes. The rectangle of the frame whose pixels an accumulation buffer holds, row by
// row (engine/gpu/accumulation_image.h): the window rendered, or one band of it when the
// window's buffers do not fit the device. Kernels skip pixels outside it.
struct AccumWindow {
    uint x;
    uint y;
    uint width;
    uint height;
};
STATIC_ASSERT_SIZE(AccumWindow, 16);

INLINE bool accum_contains(AccumWindow w, uint x, uint y) {
    return x >= w.x && y >= w.y && x - w.x < w.width && y - w.y < w.height;
}

// The buffer index of frame pixel (x, y), which accum_contains.
INLINE uint accum_index(AccumWindow w, uint x, uint y) {
    return (y - w.y) * w.width + (x - w.x);
}

SHARED_END
#endif
