// The few words that differ between GLSL and C++, so that the files in shaders/shared/
// compile as both. In C++ GLM supplies vec3, dot, mix, clamp, floatBitsToUint, ...
//
// Rules for shared code: no swizzles (write vec3(v) for v.xyz), no constructor-style struct
// literals (fill fields), `INLINE` before every function, OUT()/INOUT() for out parameters,
// float literals with an `f` suffix.
#ifndef LANTERN_SHARED_PRELUDE_H
#define LANTERN_SHARED_PRELUDE_H

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
#include <glm/gtc/constants.hpp>
namespace lantern::shader {
using namespace glm;
typedef unsigned int uint;
} // namespace lantern::shader
#define INLINE inline
#define OUT(T) T&
#define INOUT(T) T&
#define OUT_ARRAY(T) T // an array parameter the function fills (C++ passes a pointer)
#define SHARED_BEGIN namespace lantern::shader {
#define SHARED_END }
#define STATIC_ASSERT_SIZE(T, n) static_assert(sizeof(T) == (n), #T " must be " #n " bytes")
#else
#define INLINE
#define OUT(T) out T
#define INOUT(T) inout T
#define OUT_ARRAY(T) out T
#define SHARED_BEGIN
#define SHARED_END
#define STATIC_ASSERT_SIZE(T, n)
#endif

#endif
