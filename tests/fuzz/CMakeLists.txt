# One fuzz target per reader (tests/fuzz/NAME_fuzz.cpp, docs/reliability.md). Every build
# replays the inputs kept under regressions/NAME/ through a plain main (fuzz_replay_NAME, ctest
# fuzz.NAME), g++ included; a FARLAB_FUZZ build (clang, scripts/fuzz) adds the libFuzzer binary
# fuzz_NAME.
set(FARLAB_FUZZ_TARGETS scenario=sim trajectory=sim planner=planners curves=render results=experiment
  map_text=sim map_png=render)
if(TARGET app)
  list(APPEND FARLAB_FUZZ_TARGETS settings=app)
endif()

foreach(entry ${FARLAB_FUZZ_TARGETS})
  string(REPLACE "=" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 library)

  add_executable(fuzz_replay_${name} ${name}_fuzz.cpp replay_main.cpp)
  farlab_defaults(fuzz_replay_${name})
  target_link_libraries(fuzz_replay_${name} PRIVATE ${library})
  add_test(NAME fuzz.${name} COMMAND fuzz_replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})

  if(FARLAB_FUZZ)
    add_executable(fuzz_${name} ${name}_fuzz.cpp)
    farlab_defaults(fuzz_${name})
    target_link_libraries(fuzz_${name} PRIVATE ${library})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
