#ifndef LANTERN_SHARED_CONSTANTS_H
#define LANTERN_SHARED_CONSTANTS_H
#include "shared/math/prelude.h"

SHARED_BEGIN

const float PI = 3.14159265358979f;
const float INV_PI = 0.318309886183791f;
const float TWO_PI = 6.28318530717959f;
const float FLOAT_MAX = 3.402823466e+38f;
const uint INVALID_ID = 0xffffffffu;

// Rec. 709 luminance of linear RGB.
INLINE float luminance(vec3 c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

SHARED_END
#endif
