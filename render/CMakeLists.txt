# render: scenes, trajectories and charts drawn into Dear ImGui draw lists (sim + imgui, no
# window, no GL context), the PNG and video writers, and FrameRenderer, which draws ImGui frames
# into a FrameTarget with the OpenGL3 backend. render declares GL functions but links no GL: each
# executable resolves them against the GL it links (libGL for the window, libOSMesa headless).
# render_offscreen: the OSMesa offscreen target, and OffscreenRenderer over it. It links
# libOSMesa, which exports the GL functions: only executables without a window link it, never
# together with libGL.
set(FARLAB_RENDER_OFFSCREEN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/offscreen_target.cpp
                                    ${CMAKE_CURRENT_SOURCE_DIR}/offscreen_renderer.cpp)
file(GLOB FARLAB_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM FARLAB_RENDER_SOURCES ${FARLAB_RENDER_OFFSCREEN_SOURCES})

set(FARLAB_FONT_DIR /usr/share/fonts/truetype/dejavu
  CACHE PATH "Folder holding DejaVuSans.ttf and DejaVuSans-Bold.ttf (Debian fonts-dejavu-core)")

add_library(render STATIC ${FARLAB_RENDER_SOURCES})
# Never a unity build (FARLAB_UNITY): render declares GL but links none, and a program that draws
# scenes without GL (app_tests) must not pull the files that reach FrameRenderer, as a unit of
# several files would make it do.
set_target_properties(render PROPERTIES UNITY_BUILD OFF)
farlab_defaults(render)
target_link_libraries(render PUBLIC sim imgui PRIVATE imgui_opengl3_backend)
target_compile_definitions(render PRIVATE FARLAB_FONT_DIR="${FARLAB_FONT_DIR}")

pkg_check_modules(FARLAB_OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(render_offscreen STATIC ${FARLAB_RENDER_OFFSCREEN_SOURCES})
farlab_defaults(render_offscreen)
target_link_libraries(render_offscreen PUBLIC render PRIVATE PkgConfig::FARLAB_OSMESA)
