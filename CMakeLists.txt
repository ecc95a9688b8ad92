cmake_minimum_required(VERSION 3.25)
project(farlab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FARLAB_BUILD_APP "Build the interactive window (farlab)" ON)
option(FARLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FARLAB_TSAN "Build with ThreadSanitizer (scripts/test --tsan)" OFF)
option(FARLAB_FUZZ "Instrument for libFuzzer and build the fuzz targets (clang; scripts/fuzz)" OFF)
option(FARLAB_MPI "Share experiment jobs among MPI processes" OFF)
option(FARLAB_BUILD_TESTS "Build the GoogleTest suite" ON)
# Unity builds compile each library's and program's sources 8 to a unit: a build from nothing
# (scripts/test, CI) takes about half the time. Off for builds a developer edits and rebuilds,
# where a change recompiles only its own file. The tests are never unity-built (each test file
# keeps its own small fixtures), nor is render (render/CMakeLists.txt says why).
option(FARLAB_UNITY "Unity builds of farlab's libraries and programs (scripts/test turns it on)" OFF)
if(FARLAB_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()
# The Python module (python/): on when Debian's pybind11 and NumPy are found. It is built for
# Debian's Python, whose packages (python3-numpy, python3-pytest) it uses, whatever python3 comes
# first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 2.6 CONFIG QUIET)
set(FARLAB_PYTHON_DEFAULT OFF)
# Not under the sanitizers: Python would have to load their runtimes before anything else.
if(Python3_FOUND AND pybind11_FOUND AND NOT FARLAB_SANITIZE)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE FARLAB_NUMPY_MISSING
    OUTPUT_QUIET ERROR_QUIET)
  if(NOT FARLAB_NUMPY_MISSING)
    set(FARLAB_PYTHON_DEFAULT ON)
  endif()
endif()
option(FARLAB_BUILD_PYTHON "Build the Python module farlab (needs pybind11 and NumPy)" ${FARLAB_PYTHON_DEFAULT})

include(cmake/farlab_defaults.cmake)

find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(benchmark REQUIRED)
find_package(absl REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
# SLEEF's deterministic elementary functions (sim/portable_math.h).
pkg_check_modules(FARLAB_SLEEF REQUIRED IMPORTED_TARGET sleef)
include(cmake/imgui_backends.cmake)

add_subdirectory(sim)
add_subdirectory(planners)
add_subdirectory(render)
add_subdirectory(experiment)
add_subdirectory(headless)
if(FARLAB_BUILD_APP AND EXISTS ${PROJECT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
if(FARLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# After enable_testing(): python/ registers its pytest suite with ctest.
if(FARLAB_BUILD_PYTHON)
  add_subdirectory(python)
endif()
