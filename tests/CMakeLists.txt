find_package(Catch2 2 REQUIRED)
include(Catch)

# One test executable per engine module (tests/<module>/*.cpp), sharing a Catch2 main and
# the helpers in support.h.
add_library(lantern_test_main STATIC main.cpp support.cpp image_fixtures.cpp)
target_link_libraries(lantern_test_main PUBLIC Catch2::Catch2 lantern_core)
target_include_directories(lantern_test_main PRIVATE /usr/include/stb) # stb_image_write
target_include_directories(lantern_test_main PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(lantern_test_main PUBLIC
  LANTERN_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  LANTERN_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
  LANTERN_CLI_PATH="$<TARGET_FILE:lantern>")

# The Vulkan context every GPU test shares and the helpers that render through the engine's
# integrator registry (gpu_support.h, render_support.h).
add_library(lantern_test_render STATIC gpu_support.cpp render_support.cpp)
target_link_libraries(lantern_test_render PUBLIC lantern_test_main lantern_integrator lantern_io)

function(lantern_test module)
  file(GLOB srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp")
  if(NOT srcs)
    return()
  endif()
  # catch_discover_tests splits names at ';' and mis-reads an unbalanced '[': such a test
  # merges with its neighbours into one entry that runs nothing and "passes". Refuse them.
  foreach(src ${srcs})
    file(STRINGS "${src}" cases ENCODING UTF-8 REGEX "TEST_CASE\\(\"")
    foreach(line ${cases})
      string(REGEX MATCH "TEST_CASE\\(\"([^\"]*)\"" whole "${line}")
      set(name "${CMAKE_MATCH_1}")
      if(NOT whole OR name MATCHES ";")
        message(FATAL_ERROR "${src}: a test name near \"${line}\" has a ';', which ctest cannot list")
      endif()
      string(REGEX MATCHALL "\\[" opens "${name}")
      string(REGEX MATCHALL "\\]" closes "${name}")
      list(LENGTH opens n_open)
      list(LENGTH closes n_close)
      if(NOT n_open EQUAL n_close)
        message(FATAL_ERROR "${src}: test name \"${name}\" has unbalanced brackets, which ctest cannot list")
      endif()
    endforeach()
  endforeach()
  add_executable(test_${module} ${srcs})
  target_link_libraries(test_${module} PRIVATE lantern_test_main ${ARGN})
  catch_discover_tests(test_${module} TEST_PREFIX "${module}/"
    PROPERTIES ENVIRONMENT "LANTERN_VALIDATION=1" SKIP_REGULAR_EXPRESSION "LANTERN-SKIPPED:")
endfunction()

lantern_test(core lantern_core lantern_render)
lantern_test(scene lantern_render)
# stb_image (libstb-dev) decodes the JPEGs a second way for the texture tests.
target_include_directories(test_scene PRIVATE /usr/include/stb)
target_link_libraries(test_scene PRIVATE stb)
lantern_test(io lantern_io)
lantern_test(bvh lantern_bvh lantern_cpu lantern_experiments)
lantern_test(gpu lantern_test_render)
# Every integrator through make_integrator, written once and run on both backends.
lantern_test(integrator lantern_test_render)
lantern_test(cpu lantern_test_render lantern_experiments)
lantern_test(radiosity lantern_radiosity lantern_test_render)
lantern_test(cli lantern_scene lantern_io)
lantern_test(sdf lantern_sdf lantern_test_render)
lantern_test(geometry lantern_geometry lantern_render lantern_sdf)
# Lantern against Mitsuba 3 references (tests/reference/): Welch's t-test needs Student's t
# distribution, from GSL (libgsl-dev) rather than a hand-written incomplete beta function.
find_package(GSL REQUIRED)
lantern_test(reference lantern_test_render GSL::gsl)
if(TARGET test_cli)
  add_dependencies(test_cli lantern)
endif()

# A short benchmark run: asserts that every section validates (never speed).
add_test(NAME bench/quick COMMAND lantern bench --quick)
set_tests_properties(bench/quick PROPERTIES ENVIRONMENT "LANTERN_VALIDATION=1")
