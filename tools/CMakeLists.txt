# Bench-only experiments, measured against the engine's choices (an Embree-built BVH, a
# photon kd-tree); the bench and their tests link them, the engine does not.
add_library(lantern_experiments STATIC experiments/embree_bvh.cpp experiments/photon_kdtree.cpp)
target_include_directories(lantern_experiments PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(lantern_experiments PUBLIC lantern_cpu)

file(GLOB lantern_cli_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/lantern/*.cpp")
# The commit `lantern bench --json` records, taken at build time (not when cmake configured).
set(commit_cpp "${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp")
add_custom_target(lantern_build_commit
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -DOUTPUT=${commit_cpp}
          -P ${CMAKE_SOURCE_DIR}/cmake/write_commit.cmake
  BYPRODUCTS "${commit_cpp}"
  VERBATIM)
add_executable(lantern ${lantern_cli_srcs} "${commit_cpp}")
add_dependencies(lantern lantern_build_commit)
target_link_libraries(lantern PRIVATE lantern_integrator lantern_experiments lantern_io lantern_geometry CLI11::CLI11)
install(TARGETS lantern RUNTIME DESTINATION bin)

find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(lantern PRIVATE nlohmann_json::nlohmann_json)
# Where `lantern bench` finds ../shared/data (BenchOptions.shared_dir overrides it).
target_compile_definitions(lantern PRIVATE LANTERN_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
target_compile_definitions(lantern PRIVATE LANTERN_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes") # bench sdf
