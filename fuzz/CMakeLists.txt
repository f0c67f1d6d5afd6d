# libFuzzer harnesses (docs/reliability.md, "Fuzzing"): with -DMAGLEV_FUZZ=ON
# (clang) the fuzzers run by scripts/fuzz.sh; in a build with tests, each
# harness linked with replay_main.c instead replays the inputs its fuzzer
# ever found (tests/data/fuzz/<harness>/) as the test fuzz.replay_<harness>.
set(MAGLEV_FUZZ_HARNESSES fuzz_model fuzz_irregularity fuzz_geometry fuzz_table fuzz_expr)
foreach(h ${MAGLEV_FUZZ_HARNESSES})
  if(MAGLEV_FUZZ)
    add_executable(${h} ${h}.c)
    target_include_directories(${h} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/fuzz)
    target_compile_options(${h} PRIVATE ${MAGLEV_WARNINGS})
    target_link_options(${h} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${h} PRIVATE maglev)
  endif()
  if(MAGLEV_BUILD_TESTS AND NOT MAGLEV_FUZZ AND EXISTS ${CMAKE_SOURCE_DIR}/tests/data/fuzz/${h})
    add_executable(replay_${h} ${h}.c replay_main.c)
    target_include_directories(replay_${h} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/fuzz)
    target_compile_options(replay_${h} PRIVATE ${MAGLEV_WARNINGS})
    target_link_libraries(replay_${h} PRIVATE maglev)
    add_test(NAME fuzz.replay_${h} COMMAND replay_${h} ${CMAKE_SOURCE_DIR}/tests/data/fuzz/${h})
  endif()
endforeach()
