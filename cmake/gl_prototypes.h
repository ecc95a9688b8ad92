// Force-included (-include) into Debian's imgui_impl_opengl3.cpp only; see cmake/imgui_backends.cmake.
//
// With IMGUI_IMPL_OPENGL_LOADER_CUSTOM the backend includes no GL header and expects the GL 3.x
// prototypes to be declared already. We declare them from the system headers and resolve them at
// link time, against libGL for the window or libOSMesa for offscreen rendering, instead of the
// bundled imgl3w loader, which dlopen()s libGL.so.1 at run time and cannot reach an OSMesa context.
#ifndef FARLAB_CMAKE_GL_PROTOTYPES_H_
#define FARLAB_CMAKE_GL_PROTOTYPES_H_

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#endif  // FARLAB_CMAKE_GL_PROTOTYPES_H_
