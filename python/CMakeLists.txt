# The Python module farlab (SPEC section 9): the C++ extension _farlab and the package around it,
# laid out in the build folder as python/farlab/ so that PYTHONPATH=<build>/python imports it.
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "FARLAB_BUILD_PYTHON needs Python 3 with its headers (python3-dev) and pybind11 "
    "(python3-pybind11): scripts/install-deps.sh installs them")
endif()
file(GLOB FARLAB_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no link-time optimisation, which would re-optimise all of sim, planners and render at
# every link of the module.
pybind11_add_module(_farlab NO_EXTRAS ${FARLAB_PYTHON_SOURCES})
farlab_defaults(_farlab)
target_link_libraries(_farlab PRIVATE sim planners render render_offscreen)
# The libraries it links go into a shared object: position-independent code.
set_target_properties(sim planners render render_offscreen imgui_opengl3_backend PROPERTIES
  POSITION_INDEPENDENT_CODE ON)
set_target_properties(_farlab PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/farlab)

file(GLOB FARLAB_PYTHON_PACKAGE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/farlab/*.py)
set(FARLAB_PYTHON_PACKAGE_COPIES)
foreach(source ${FARLAB_PYTHON_PACKAGE})
  get_filename_component(name ${source} NAME)
  set(copy ${CMAKE_CURRENT_BINARY_DIR}/farlab/${name})
  add_custom_command(OUTPUT ${copy} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${copy}
    DEPENDS ${source})
  list(APPEND FARLAB_PYTHON_PACKAGE_COPIES ${copy})
endforeach()
add_custom_target(farlab_python_package ALL DEPENDS ${FARLAB_PYTHON_PACKAGE_COPIES})
add_dependencies(_farlab farlab_python_package)

if(FARLAB_BUILD_TESTS)
  # The pytest suite, run by ctest (and so by scripts/test and CI) with Debian's Python. pytest
  # exits 5 when it collects no test: that fails here like any other non-zero status.
  add_test(NAME python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};FARLAB_HEADLESS=$<TARGET_FILE:farlab-headless>;PYTHONDONTWRITEBYTECODE=1")
endif()
