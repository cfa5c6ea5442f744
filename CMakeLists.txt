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
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

option(LANTERN_BUILD_TESTS "Build the Catch2 test suite" ON)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(tools)

if(LANTERN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
