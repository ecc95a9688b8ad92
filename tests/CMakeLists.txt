find_package(GTest REQUIRED)
# Each test file is its own unit, unity build or not (FARLAB_UNITY): its fixtures are its own.
set(CMAKE_UNITY_BUILD OFF)
include(GoogleTest)

file(GLOB_RECURSE FARLAB_SIM_TESTS CONFIGURE_DEPENDS sim/*_test.cpp)
add_executable(sim_tests ${FARLAB_SIM_TESTS})
farlab_defaults(sim_tests)
target_link_libraries(sim_tests PRIVATE sim GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE FARLAB_SIM_VECTORS="${CMAKE_CURRENT_SOURCE_DIR}/sim/vectors")
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)

file(GLOB FARLAB_HEADLESS_TESTS CONFIGURE_DEPENDS headless/*_test.cpp)
add_executable(headless_tests ${FARLAB_HEADLESS_TESTS})
farlab_defaults(headless_tests)
# headless: the subcommands themselves, whose flags the tests walk.
target_link_libraries(headless_tests PRIVATE headless sim planners GTest::gtest_main)
target_compile_definitions(headless_tests PRIVATE FARLAB_HEADLESS="$<TARGET_FILE:farlab-headless>")
add_dependencies(headless_tests farlab-headless)
gtest_discover_tests(headless_tests DISCOVERY_TIMEOUT 60)

file(GLOB_RECURSE FARLAB_PLANNER_TESTS CONFIGURE_DEPENDS planners/*_test.cpp)
add_executable(planner_tests ${FARLAB_PLANNER_TESTS})
farlab_defaults(planner_tests)
target_link_libraries(planner_tests PRIVATE planners GTest::gtest_main)
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 60)
# The learners on spreading fire, measured as docs/planners.md prints them (not a test: run it by hand).
add_executable(dynamic_learners_measure planners/dynamic_learners_measure.cpp)
farlab_defaults(dynamic_learners_measure)
target_link_libraries(dynamic_learners_measure PRIVATE planners CLI11::CLI11)

# app: the lab's plain classes (editor, player, training session, settings), without a window.
if(TARGET app)
  file(GLOB FARLAB_APP_TESTS CONFIGURE_DEPENDS app/*_test.cpp)
  add_executable(app_tests ${FARLAB_APP_TESTS})
  farlab_defaults(app_tests)
  target_link_libraries(app_tests PRIVATE app GTest::gtest_main)
  gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60)
endif()

if(TARGET farlab)
  add_test(NAME app.window_smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/window_smoke.sh $<TARGET_FILE:farlab>)
  set_tests_properties(app.window_smoke PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  add_test(NAME app.window_paint COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/window_paint.sh $<TARGET_FILE:farlab>)
  set_tests_properties(app.window_paint PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
  add_test(NAME app.window_train COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/window_train.sh $<TARGET_FILE:farlab>)
  set_tests_properties(app.window_train PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  add_test(NAME app.window_forecast COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/app/window_forecast.sh $<TARGET_FILE:farlab>)
  set_tests_properties(app.window_forecast PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# render: pixel checks on PNGs read back with stb_image, charts, videos, and the render, video and
# plot commands. render_bench times them (not a test: run it by hand).
file(GLOB FARLAB_RENDER_TESTS CONFIGURE_DEPENDS render/*_test.cpp)
add_executable(render_tests ${FARLAB_RENDER_TESTS})
farlab_defaults(render_tests)
target_link_libraries(render_tests PRIVATE render render_offscreen planners GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE FARLAB_HEADLESS="$<TARGET_FILE:farlab-headless>"
  FARLAB_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions")
add_dependencies(render_tests farlab-headless)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)
# The golden pictures under gdb: they never call libimgui.a's rsqrtss strokes and convex fills.
add_test(NAME Render.ImGuiStrokesUnused COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/imgui_strokes_unused.sh
                                                $<TARGET_FILE:render_tests> --gtest_filter=RenderGolden.*)
set_tests_properties(Render.ImGuiStrokesUnused PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

add_executable(render_bench render/render_bench.cpp)
farlab_defaults(render_bench)
target_link_libraries(render_bench PRIVATE render render_offscreen planners benchmark::benchmark)
target_compile_definitions(render_bench PRIVATE FARLAB_HEADLESS="$<TARGET_FILE:farlab-headless>")
add_dependencies(render_bench farlab-headless)

# experiment: the runner's parts (budgets, plans, results.jsonl, Table IV) and the whole of it
# through farlab-headless: a tiny run, one worker against two, a kill -9 and a resume, a line cut
# short, and two MPI processes (skipped in a build without MPI).
file(GLOB FARLAB_EXPERIMENT_TESTS CONFIGURE_DEPENDS experiment/*_test.cpp)
add_executable(experiment_tests ${FARLAB_EXPERIMENT_TESTS})
farlab_defaults(experiment_tests)
target_link_libraries(experiment_tests PRIVATE experiment GTest::gtest_main)
target_compile_definitions(experiment_tests PRIVATE FARLAB_HEADLESS="$<TARGET_FILE:farlab-headless>"
  FARLAB_MPIEXEC="$<$<BOOL:${FARLAB_MPI}>:${MPIEXEC_EXECUTABLE}>")
add_dependencies(experiment_tests farlab-headless)
gtest_discover_tests(experiment_tests DISCOVERY_TIMEOUT 60)
add_subdirectory(fuzz)

# No approximate floating-point instruction in farlab's own code (rcp/rsqrt estimates differ between
# processors: docs/reliability.md). Programs hold Debian's prebuilt Dear ImGui too, whose functions
# are not farlab's; the fixture proves that the check finds one where there is one.
set(FARLAB_OWN_BINARIES $<TARGET_FILE:sim> $<TARGET_FILE:planners> $<TARGET_FILE:render>
  $<TARGET_FILE:render_offscreen> $<TARGET_FILE:experiment> $<TARGET_FILE:farlab-headless>)
if(TARGET app)
  list(APPEND FARLAB_OWN_BINARIES $<TARGET_FILE:app>)
endif()
if(TARGET farlab)
  list(APPEND FARLAB_OWN_BINARIES $<TARGET_FILE:farlab>)
endif()
if(FARLAB_BUILD_PYTHON)
  list(APPEND FARLAB_OWN_BINARIES $<TARGET_FILE:_farlab>)
endif()
set(FARLAB_NOT_OURS)
foreach(library ${FARLAB_IMGUI_LINK_LIBRARIES})
  if(library MATCHES "\\.a$")
    list(APPEND FARLAB_NOT_OURS --not-ours ${library})
  endif()
endforeach()
add_test(NAME instructions.approximate COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/approximate_instructions.sh
  ${FARLAB_NOT_OURS} ${FARLAB_OWN_BINARIES})
add_library(approximate_fixture OBJECT approximate_fixture.cpp)
add_test(NAME instructions.approximate_found COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/approximate_instructions.sh
  $<TARGET_OBJECTS:approximate_fixture>)
set_tests_properties(instructions.approximate_found PROPERTIES
  PASS_REGULAR_EXPRESSION "approximate_fixture_reciprocal_sqrt\\(float\\): rsqrtss")
add_test(NAME instructions.processor_dispatched_calls
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/processor_dispatched_calls.sh $<TARGET_FILE:sim> $<TARGET_FILE:planners>
  $<TARGET_FILE:experiment> $<TARGET_FILE:render> $<TARGET_FILE:render_offscreen>)
