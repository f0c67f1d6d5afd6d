# libFuzzer harnesses (docs/reliability.md, "Fuzzing"); built with
# -DMAGLEV_FUZZ=ON by clang, run by scripts/fuzz.sh.
foreach(h fuzz_model fuzz_irregularity fuzz_geometry fuzz_table fuzz_expr)
  add_executable(${h} ${h}.c)
  target_include_directories(${h} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/fuzz)
  target_compile_options(${h} PRIVATE ${MAGLEV_WARNINGS})
  target_link_options(${h} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${h} PRIVATE maglev)
endforeach()
