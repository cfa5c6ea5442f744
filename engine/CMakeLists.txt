# One static library per module (one folder each); sources are picked up by glob.
function(lantern_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  if(NOT srcs AND NOT M_UNPARSED_ARGUMENTS)
    return()
  endif()
  add_library(lantern_${name} STATIC ${srcs} ${M_UNPARSED_ARGUMENTS})
  target_include_directories(lantern_${name} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(lantern_${name} PUBLIC ${M_DEPS})
endfunction()

set(cornell_cpp "${CMAKE_CURRENT_BINARY_DIR}/cornell_box_json.cpp")
add_custom_command(
  OUTPUT "${cornell_cpp}"
  COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_SOURCE_DIR}/scenes/cornell-box.json
          -DOUTPUT=${cornell_cpp} -DSYMBOL=cornell_box_json
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS "${CMAKE_SOURCE_DIR}/scenes/cornell-box.json" "${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake"
  VERBATIM)

lantern_module(core DEPS glm::glm Threads::Threads lantern_shaders)
lantern_module(scene "${cornell_cpp}" DEPS lantern_core lantern_io TinyGLTF::TinyGLTF OpenSubdiv::osdCPU)
target_include_directories(lantern_scene PRIVATE /usr/include/stb)
# stb_image (libstb-dev) decodes textures; tinygltf links it too, but only for itself.
target_link_libraries(lantern_scene PRIVATE stb ${TURBOJPEG})
lantern_module(io DEPS lantern_core OpenEXR::OpenEXR)
target_include_directories(lantern_io PRIVATE /usr/include/stb)
# The scene prepared for the backends: flat arrays in the shaders' struct layouts.
lantern_module(render DEPS lantern_scene Qhull::qhull_r)
# Film: accumulation of samples into images and layers (AOVs), the same on both backends.
lantern_module(film DEPS lantern_io lantern_core)
lantern_module(bvh DEPS lantern_render TBB::tbb)
set(shader_sources_cpp "${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp")
file(GLOB_RECURSE shader_source_files CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/shaders/*.comp"
     "${CMAKE_SOURCE_DIR}/shaders/*.glsl" "${CMAKE_SOURCE_DIR}/shaders/*.h")
add_custom_command(
  OUTPUT "${shader_sources_cpp}"
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR}/shaders -DOUTPUT=${shader_sources_cpp}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_shader_sources.cmake
  DEPENDS ${shader_source_files} "${CMAKE_SOURCE_DIR}/cmake/embed_shader_sources.cmake"
  VERBATIM)
lantern_module(vk "${shader_sources_cpp}" DEPS lantern_core Vulkan::Vulkan glslang::glslang
               glslang::SPIRV glslang::glslang-default-resource-limits SPIRV-Tools-opt)
lantern_module(radiosity DEPS lantern_render)
lantern_module(gpu DEPS lantern_vk lantern_bvh lantern_render lantern_film lantern_io lantern_shaders lantern_radiosity lantern_geometry)
lantern_module(cpu DEPS lantern_bvh lantern_render lantern_film lantern_io embree TBB::tbb lantern_radiosity)
# The notes' discrete geometry of meshes (`lantern mesh-info`, the curvature view).
lantern_module(geometry DEPS lantern_scene Qhull::qhull_r TBB::tbb)
# SDF trees: code generation for the GPU path tracer, the evaluator for the Embree reference.
lantern_module(sdf DEPS lantern_scene)
target_link_libraries(lantern_gpu PUBLIC lantern_sdf)
target_link_libraries(lantern_cpu PUBLIC lantern_sdf)
# (geometry polygonises SDF trees through the evaluator.)
target_link_libraries(lantern_geometry PUBLIC lantern_sdf)
# Integrators as engine objects: one interface, one registry, one prepared scene per backend.
lantern_module(integrator DEPS lantern_gpu lantern_cpu lantern_geometry)
