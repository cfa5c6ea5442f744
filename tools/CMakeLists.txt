file(GLOB lantern_cli_srcs CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/lantern/*.cpp")
add_executable(lantern ${lantern_cli_srcs})
target_link_libraries(lantern PRIVATE lantern_gpu lantern_cpu lantern_io CLI11::CLI11)
install(TARGETS lantern RUNTIME DESTINATION bin)
