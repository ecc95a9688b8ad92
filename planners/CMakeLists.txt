file(GLOB_RECURSE FARLAB_PLANNER_SOURCES CONFIGURE_DEPENDS *.cpp)
add_library(planners STATIC ${FARLAB_PLANNER_SOURCES})
farlab_defaults(planners)
target_link_libraries(planners PUBLIC sim absl::flat_hash_map Eigen3::Eigen)
# Eigen's fast math computes a float sqrt as rsqrtps and a Newton step, an approximation whose
# bits differ between Intel and AMD processors (docs/reliability.md). Public: every file that
# compiles Eigen's inline code against the planners compiles it alike.
target_compile_definitions(planners PUBLIC EIGEN_FAST_MATH=0)
# The generalist's shipped model (planners/generalist/generalist_model.h) in the source tree, as
# the window finds its scenarios.
target_compile_definitions(planners PRIVATE FARLAB_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
