file(GLOB FARLAB_HEADLESS_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(farlab-headless ${FARLAB_HEADLESS_SOURCES})
farlab_defaults(farlab-headless)
target_compile_definitions(farlab-headless PRIVATE FARLAB_VERSION="${FARLAB_VERSION}")
target_link_libraries(farlab-headless PRIVATE sim planners CLI11::CLI11 benchmark::benchmark)
# Pictures and videos without a display: render_offscreen brings OSMesa, so never libGL here.
target_link_libraries(farlab-headless PRIVATE render render_offscreen)
target_link_libraries(farlab-headless PRIVATE experiment)
