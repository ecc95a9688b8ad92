add_executable(farlab main.cpp)
farlab_defaults(farlab)
target_compile_definitions(farlab PRIVATE FARLAB_VERSION="${FARLAB_VERSION}")
# The OpenGL3 backend declares GL prototypes only; the window resolves them against libGL.
target_link_libraries(farlab PRIVATE imgui_glfw_backend imgui_opengl3_backend OpenGL::GL CLI11::CLI11)
