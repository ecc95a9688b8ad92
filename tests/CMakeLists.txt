find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE FARLAB_SIM_TESTS CONFIGURE_DEPENDS sim/*_test.cpp)
add_executable(sim_tests ${FARLAB_SIM_TESTS})
farlab_defaults(sim_tests)
target_link_libraries(sim_tests PRIVATE sim GTest::gtest_main)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)
