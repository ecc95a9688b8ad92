# Dear ImGui and its GLFW / OpenGL3 backends, from Debian's libimgui-dev (1.86).
#
# Debian builds ImGui itself into libimgui.a (pkg-config `imgui`, which requires `stb`) but ships
# the backends only as example sources. We compile those sources in place, never copying them:
#
#   imgui                  ImGui core: headers, libimgui.a and libstb.
#   imgui_opengl3_backend  imgui_impl_opengl3.cpp. Declares GL 3.x prototypes but links no GL
#                          library: the executable links libGL (window, OpenGL::GL) or libOSMesa
#                          (headless offscreen target), never both.
#   imgui_glfw_backend     imgui_impl_glfw.cpp + glfw. Only with FARLAB_BUILD_APP.
#
# Both backends are third-party code: they get no farlab_defaults() (no project warnings, no
# sanitizers); they compile warning-free under -Wall -Wextra -Wpedantic with GCC 12 anyway.

find_package(PkgConfig REQUIRED)
pkg_check_modules(FARLAB_IMGUI REQUIRED IMPORTED_TARGET imgui>=1.86)
find_package(OpenGL REQUIRED)

set(FARLAB_IMGUI_BACKENDS_DIR /usr/share/doc/libimgui-dev/examples/backends
  CACHE PATH "Folder holding Dear ImGui's backend sources (imgui_impl_*.cpp)")
set(FARLAB_IMGUI_BACKEND_HEADERS_DIR /usr/include/imgui/backends
  CACHE PATH "Folder holding Dear ImGui's backend headers (imgui_impl_*.h)")
foreach(file ${FARLAB_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp
             ${FARLAB_IMGUI_BACKEND_HEADERS_DIR}/imgui_impl_opengl3.h)
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "Dear ImGui backend file ${file} not found: install libimgui-dev "
      "(scripts/install-deps.sh) or set FARLAB_IMGUI_BACKENDS_DIR / FARLAB_IMGUI_BACKEND_HEADERS_DIR")
  endif()
endforeach()

add_library(imgui INTERFACE)
target_link_libraries(imgui INTERFACE PkgConfig::FARLAB_IMGUI)
# imgui_internal.h's ImRsqrt is rsqrtss with SSE, an approximation whose bits differ between Intel
# and AMD processors; without SSE it is 1 / sqrtf, exactly rounded. The macro changes that inline
# function alone (and drops an #include <immintrin.h>): no type, no layout, so code built with it
# links safely against libimgui.a. No farlab source includes imgui_internal.h today; this keeps
# any that will exact. Debian compiled libimgui.a with SSE, and its own strokes and convex fills
# keep rsqrtss (AddPolyline, AddConvexPolyFilled, and every Add* and Path* drawn through them):
# farlab's pictures draw their lines, outlines and discs with render/portable_shapes.h instead.
target_compile_definitions(imgui INTERFACE IMGUI_DISABLE_SSE)
target_include_directories(imgui SYSTEM INTERFACE ${FARLAB_IMGUI_BACKEND_HEADERS_DIR})

# The OpenGL3 backend with IMGUI_IMPL_OPENGL_LOADER_CUSTOM: gl_prototypes.h is force-included
# into this one source to declare the GL functions (see that header for why).
add_library(imgui_opengl3_backend STATIC EXCLUDE_FROM_ALL
  ${FARLAB_IMGUI_BACKENDS_DIR}/imgui_impl_opengl3.cpp)
target_link_libraries(imgui_opengl3_backend PUBLIC imgui)
target_include_directories(imgui_opengl3_backend SYSTEM PRIVATE ${OPENGL_INCLUDE_DIR})
target_compile_definitions(imgui_opengl3_backend PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(imgui_opengl3_backend PRIVATE
  -include ${CMAKE_CURRENT_LIST_DIR}/gl_prototypes.h)

if(FARLAB_BUILD_APP)
  find_package(glfw3 3.3 REQUIRED)
  add_library(imgui_glfw_backend STATIC EXCLUDE_FROM_ALL
    ${FARLAB_IMGUI_BACKENDS_DIR}/imgui_impl_glfw.cpp)
  target_link_libraries(imgui_glfw_backend PUBLIC imgui glfw)
endif()
