# libFuzzer targets (configure with clang and -DLANTERN_FUZZ=ON; see tools/fuzz-smoke.sh).
# The whole build is instrumented for coverage and AddressSanitizer by the top-level
# CMakeLists; only these executables link libFuzzer's main.
function(lantern_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE lantern_render ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

lantern_fuzzer(fuzz_scene_json lantern_geometry)
lantern_fuzzer(fuzz_gltf)
lantern_fuzzer(fuzz_mesh)
lantern_fuzzer(fuzz_texture)
lantern_fuzzer(fuzz_exr lantern_io)
lantern_fuzzer(fuzz_sdf lantern_sdf lantern_vk)
lantern_fuzzer(fuzz_bpt lantern_geometry)
