# fuzz/: one libFuzzer harness per reader (docs/fuzzing.md).
#
# Always: fuzz_regress_<harness>, the harness linked with regress_main.c
# instead of libFuzzer, run by CTest on fuzz/regressions/<harness>/ (every
# reproducer ever found) and fuzz/corpus/<harness>/ (the seeds), with
# whatever compiler builds the project.
# With -DWR_FUZZ=ON (clang only): fuzz_<harness>, the libFuzzer programs, with
# the library instrumented for coverage and built with ASan + UBSan.
set(WR_FUZZ_HARNESSES profile_plain profile_simpack profile_miniprof yaml_model)

if(WR_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "WR_FUZZ needs clang (libFuzzer): CC=clang cmake -S . -B build-fuzz -DWR_FUZZ=ON")
  endif()
  # The sanitizers: ASan + UBSan by default; "undefined" alone (no shadow
  # memory, no leak check) runs 4-5 times faster for long runs, whose corpus
  # is then replayed under ASan (docs/fuzzing.md).
  set(WR_FUZZ_SANITIZERS "address,undefined" CACHE STRING "sanitizers of the WR_FUZZ build")
  set(WR_FUZZ_SAN -fsanitize=${WR_FUZZ_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(wheelrail_objects PRIVATE -fsanitize=fuzzer-no-link ${WR_FUZZ_SAN})
  # Everything that links the instrumented library needs the sanitizer runtimes.
  target_link_options(wheelrail_objects INTERFACE -fsanitize=${WR_FUZZ_SANITIZERS})
endif()

foreach(h ${WR_FUZZ_HARNESSES})
  add_executable(fuzz_regress_${h} fuzz_${h}.c regress_main.c)
  target_compile_options(fuzz_regress_${h} PRIVATE ${WR_WARNINGS})
  target_compile_definitions(fuzz_regress_${h} PRIVATE _POSIX_C_SOURCE=200809L)
  target_include_directories(fuzz_regress_${h} PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(fuzz_regress_${h} PRIVATE wheelrail)
  add_test(NAME fuzz/${h} COMMAND fuzz_regress_${h} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h}
                                  ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h})
  set_tests_properties(fuzz/${h} PROPERTIES LABELS fuzz TIMEOUT 300)
  if(WR_FUZZ)
    add_executable(fuzz_${h} fuzz_${h}.c)
    target_compile_options(fuzz_${h} PRIVATE -fsanitize=fuzzer ${WR_FUZZ_SAN})
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer,${WR_FUZZ_SANITIZERS})
    target_compile_definitions(fuzz_${h} PRIVATE _POSIX_C_SOURCE=200809L)
    target_include_directories(fuzz_${h} PRIVATE ${CMAKE_SOURCE_DIR}/src)
    target_link_libraries(fuzz_${h} PRIVATE wheelrail)
  endif()
endforeach()
