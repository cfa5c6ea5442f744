file(GLOB lantern_cli_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/lantern/*.cpp")
add_executable(lantern ${lantern_cli_srcs})
target_link_libraries(lantern PRIVATE lantern_gpu lantern_cpu lantern_io CLI11::CLI11)
install(TARGETS lantern RUNTIME DESTINATION bin)

find_package(nlohmann_json 3 REQUIRED)
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}"
                OUTPUT_VARIABLE lantern_commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT lantern_commit)
  set(lantern_commit "unknown")
endif()
target_link_libraries(lantern PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(lantern PRIVATE LANTERN_COMMIT="${lantern_commit}")
# Where `lantern bench` finds ../shared/data (BenchOptions.shared_dir overrides it).
target_compile_definitions(lantern PRIVATE LANTERN_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
target_compile_definitions(lantern PRIVATE LANTERN_SCENES_DIR="${CMAKE_SOURCE_DIR}/scenes") # bench sdf
