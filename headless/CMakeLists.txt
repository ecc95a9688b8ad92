# headless: the subcommands, a library so that tests can walk their flags; farlab-headless: main().
file(GLOB FARLAB_HEADLESS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM FARLAB_HEADLESS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(headless STATIC ${FARLAB_HEADLESS_SOURCES})
farlab_defaults(headless)
target_compile_definitions(headless PRIVATE FARLAB_VERSION="${FARLAB_VERSION}")
target_link_libraries(headless PUBLIC sim planners CLI11::CLI11 PRIVATE benchmark::benchmark)
# Pictures and videos without a display: render_offscreen brings OSMesa, so never libGL here.
target_link_libraries(headless PRIVATE render render_offscreen)
target_link_libraries(headless PRIVATE experiment)

add_executable(farlab-headless main.cpp)
farlab_defaults(farlab-headless)
target_link_libraries(farlab-headless PRIVATE headless)
