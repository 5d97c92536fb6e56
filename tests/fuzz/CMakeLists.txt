# libFuzzer harnesses (configure with RUMEX_SANITIZE=fuzzer and clang, see
# cmake/sanitize.cmake). Build them with the target rumex_fuzzers; each one's
# short run is a ctest test, bounded by a count of inputs (the same work on
# any machine) with a wall-time cap as a safety net only.
set(RUMEX_FUZZ_RUNS 3000 CACHE STRING "Inputs per fuzzer in its ctest run (-runs=)")
set(RUMEX_FUZZ_MAX_TOTAL_TIME_S 240 CACHE STRING "Wall-time cap of one fuzzer's ctest run, seconds (-max_total_time=)")

add_custom_target(rumex_fuzzers)

# name: the harness <name>_fuzz.cpp, its seed corpus corpus/<name>/.
# MAX_LEN: the longest input libFuzzer makes, bytes.
function(rumex_add_fuzzer name)
  cmake_parse_arguments(arg "" "MAX_LEN" "LIBRARIES" ${ARGN})
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${arg_LIBRARIES})
  rumex_fuzz_coverage(${name}_fuzz)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  add_dependencies(rumex_fuzzers ${name}_fuzz)
  add_test(NAME "fuzz ${name}: ${RUMEX_FUZZ_RUNS} inputs grown from tests/fuzz/corpus/${name}, no finding"
    COMMAND ${RUMEX_SANITIZER_LAUNCHER} ${CMAKE_COMMAND}
            -DFUZZER=$<TARGET_FILE:${name}_fuzz> -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${name}
            "-DOPTIONS=-runs=${RUMEX_FUZZ_RUNS};-max_total_time=${RUMEX_FUZZ_MAX_TOTAL_TIME_S};-max_len=${arg_MAX_LEN};-timeout=20;-seed=1"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
endfunction()

rumex_add_fuzzer(field_csv MAX_LEN 4096 LIBRARIES rumex::io)
rumex_add_fuzzer(field_geojson MAX_LEN 4096 LIBRARIES rumex::io)
rumex_add_fuzzer(tour_csv MAX_LEN 4096 LIBRARIES rumex::io)
rumex_add_fuzzer(cli MAX_LEN 512 LIBRARIES rumex_cli)
