# Settings every farlab target shares: warnings, reproducible floating point, sanitizers.
set(FARLAB_VERSION "${PROJECT_VERSION}")

function(farlab_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
    # Same results on every x86-64 and ARM machine: no fused multiply-add contraction.
    -ffp-contract=off)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
  if(FARLAB_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
  if(FARLAB_TSAN)
    target_compile_options(${target} PRIVATE -fsanitize=thread -fno-omit-frame-pointer)
    target_link_options(${target} PUBLIC -fsanitize=thread)
  endif()
  if(FARLAB_FUZZ)
    # Coverage for libFuzzer to steer by; only the fuzz_* executables link its main.
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()
