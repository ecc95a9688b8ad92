# app: the lab's editing, training control, playback and settings as plain classes (no ImGui
# widgets, no GL; render only for its plain curve table), unit-tested.
# farlab: the Dear ImGui + GLFW window over them (app/window).
file(GLOB FARLAB_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM FARLAB_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(app STATIC ${FARLAB_APP_SOURCES})
farlab_defaults(app)
find_package(Threads REQUIRED)
target_link_libraries(app PUBLIC sim planners render Threads::Threads)

file(GLOB FARLAB_WINDOW_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/window/*.cpp)
add_executable(farlab main.cpp ${FARLAB_WINDOW_SOURCES})
# It declares the framebuffer functions by including GL/glext.h first with GL_GLEXT_PROTOTYPES;
# in a unit after GLFW's GL/gl.h that include would come too late.
set_source_files_properties(window/framebuffer_target.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
farlab_defaults(farlab)
target_compile_definitions(farlab PRIVATE FARLAB_VERSION="${FARLAB_VERSION}"
  FARLAB_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
# The OpenGL3 backend declares GL prototypes only; the window resolves them against libGL.
target_link_libraries(farlab PRIVATE app render imgui_glfw_backend imgui_opengl3_backend OpenGL::GL CLI11::CLI11)
