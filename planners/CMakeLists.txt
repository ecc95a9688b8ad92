file(GLOB_RECURSE FARLAB_PLANNER_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(planners STATIC ${FARLAB_PLANNER_SOURCES})
farlab_defaults(planners)
target_link_libraries(planners PUBLIC sim absl::flat_hash_map Eigen3::Eigen)
