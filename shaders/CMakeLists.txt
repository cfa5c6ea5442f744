# Compiles every kernel to SPIR-V at build time and embeds it as a uint32_t array in a
# generated header (shaders/<name>.spv.h, symbol lantern_spv_<name>), so that `lantern`
# needs no files beside it.
file(GLOB kernel_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.comp")
set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/include/shaders")
file(MAKE_DIRECTORY "${out_dir}")
set(spv_headers "")
foreach(src ${kernel_sources})
  get_filename_component(name "${src}" NAME_WE)
  set(out "${out_dir}/${name}.spv.h")
  add_custom_command(
    OUTPUT "${out}"
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.1 -I${CMAKE_CURRENT_SOURCE_DIR}
            --vn lantern_spv_${name} --depfile "${out}.d" -o "${out}" "${src}"
    DEPENDS "${src}"
    DEPFILE "${out}.d"
    COMMENT "glslang: ${name}.comp"
    VERBATIM)
  list(APPEND spv_headers "${out}")
endforeach()
add_custom_target(lantern_spirv DEPENDS ${spv_headers})

add_library(lantern_shaders INTERFACE)
add_dependencies(lantern_shaders lantern_spirv)
target_include_directories(lantern_shaders INTERFACE
  "${CMAKE_CURRENT_BINARY_DIR}/include" "${CMAKE_CURRENT_SOURCE_DIR}")
