cmake_minimum_required(VERSION 3.20)
project(lantern VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Vulkan REQUIRED)
find_package(glslang REQUIRED)
# SPIRV-Tools (spirv-tools): the optimiser the wavefront's shading kernels are passed through
# (engine/vk/shader_compiler.h).
find_package(SPIRV-Tools-opt REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
# OBJ models (engine/scene/mesh_file.cpp): the header-only tinyobjloader
find_path(TINYOBJLOADER_INCLUDE_DIR tiny_obj_loader.h REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(Qhull REQUIRED) # convex hulls for `lantern mesh-info` (engine/geometry/mesh_analysis.h)
# Subdivision surfaces (engine/scene/subdivision.h): OpenSubdiv's Far library. Debian 12's
# OpenSubdivConfig.cmake names static libraries the package does not ship, so the shared
# one is found directly.
find_library(OPENSUBDIV_CPU osdCPU REQUIRED)
# JPEG textures: libjpeg-turbo's TurboJPEG API (engine/scene/image_texture.cpp).
find_library(TURBOJPEG turbojpeg REQUIRED)
find_path(OPENSUBDIV_INCLUDE opensubdiv/far/topologyRefiner.h REQUIRED)
add_library(OpenSubdiv::osdCPU SHARED IMPORTED)
set_target_properties(OpenSubdiv::osdCPU PROPERTIES IMPORTED_LOCATION "${OPENSUBDIV_CPU}"
  INTERFACE_INCLUDE_DIRECTORIES "${OPENSUBDIV_INCLUDE}")
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

option(LANTERN_BUILD_TESTS "Build the Catch2 test suite" ON)
# libFuzzer targets under fuzz/ (needs clang: CC=clang CXX=clang++); everything is built
# with coverage instrumentation and AddressSanitizer. tools/fuzz-smoke.sh runs them.
option(LANTERN_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(LANTERN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LANTERN_FUZZ needs clang (configure with CC=clang CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=address,fuzzer-no-link -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address)
endif()

# AddressSanitizer + UndefinedBehaviorSanitizer for the readers and the bad-input tests
# (tools/sanitize-check.sh, part of CI): any report ends the process with an error. The
# vptr check is off: it needs the typeinfo of every polymorphic class, and Debian's glslang
# is built without RTTI.
option(LANTERN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(LANTERN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(tools)
if(LANTERN_FUZZ)
  add_subdirectory(fuzz)
endif()

if(LANTERN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
