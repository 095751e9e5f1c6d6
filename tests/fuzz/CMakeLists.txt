# libFuzzer targets over the record readers and the JSON spec loader, built and run by
# scripts/fuzz.sh (which compiles the whole tree with -fsanitize=fuzzer-no-link,address,undefined
# so that the parsers are coverage-instrumented; only these executables link libFuzzer itself).
# Seed corpora: corpus/<target>/.
add_executable(fuzz_records fuzz_records.cpp)
target_link_libraries(fuzz_records PRIVATE plinth::objects plinth_warnings)

# cli's spec loader, from the cli library: it reads orientations (optimizer) and checks the
# memory of reading the motions (run_files) before it parses them.
add_executable(fuzz_spec fuzz_spec.cpp)
target_link_libraries(fuzz_spec PRIVATE plinth::cli plinth_warnings)
target_compile_definitions(fuzz_spec PRIVATE PLINTH_FUZZ_RECORDS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus/fuzz_records")

foreach(target fuzz_records fuzz_spec)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# The resume and merge readers of streamed sweep CSVs (cli/spec/src/sweep_run.cpp); links the
# JSON layer, whose sweep table they belong to.
add_executable(fuzz_resume fuzz_resume.cpp)
target_link_libraries(fuzz_resume PRIVATE plinth::spec plinth_warnings)
target_compile_options(fuzz_resume PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_resume PRIVATE -fsanitize=fuzzer)
