# experiment: the runner of Table IV and Figures 7-9 (jobs on worker threads, results.jsonl,
# resume, the report). MPI lives in mpi_process_group.cpp alone; a build without it compiles
# no_mpi_process_group.cpp in its place and has no MPI at all.
file(GLOB FARLAB_EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(FARLAB_MPI)
  list(REMOVE_ITEM FARLAB_EXPERIMENT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/no_mpi_process_group.cpp)
else()
  list(REMOVE_ITEM FARLAB_EXPERIMENT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/mpi_process_group.cpp)
endif()

add_library(experiment STATIC ${FARLAB_EXPERIMENT_SOURCES})
farlab_defaults(experiment)
# The figures are data for render's results figure; the program that runs an experiment draws
# them through its FigurePainter, so this library needs only render's draw-list code.
target_link_libraries(experiment PUBLIC sim planners render)
if(FARLAB_MPI)
  # Only the C API is used (the C++ bindings are gone from MPI 3).
  find_package(MPI REQUIRED COMPONENTS C)
  target_link_libraries(experiment PRIVATE MPI::MPI_C)
endif()
