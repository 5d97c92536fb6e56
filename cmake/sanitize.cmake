# Sanitizer builds: -DRUMEX_SANITIZE=address (ASan + UBSan, g++ or clang),
# thread (TSan) or fuzzer (clang only: ASan + UBSan for the whole suite, plus
# libFuzzer's coverage where the harnesses of tests/fuzz/ look). Each is a
# build directory of its own; scripts/run-tests.sh builds fuzzer and thread
# after the Release suite. Every target of the tree is instrumented, except what
# RUMEX_SANITIZE_GENERATED leaves out; Ipopt, MUMPS and the other system
# libraries are not (Debian ships them uninstrumented), which
# tests/sanitizer_suppressions/ accounts for, entry by entry.
set(RUMEX_SANITIZE "" CACHE STRING
  "Sanitizer build: empty (none), address (ASan + UBSan), thread (TSan) or fuzzer (clang: ASan + UBSan, the suite and the libFuzzer harnesses)")
set_property(CACHE RUMEX_SANITIZE PROPERTY STRINGS "" address thread fuzzer)
option(RUMEX_SANITIZE_GENERATED
  "Instrument generated/*.c too (13-16k lines each: slow to compile instrumented, and they only do arithmetic on caller-sized arrays)"
  OFF)

# The environment every test of a sanitizer build runs with (NAME=VALUE
# items): stop at the first finding, with a stack, and read the suppressions
# of the uninstrumented libraries. RUMEX_SANITIZER_LAUNCHER is the command
# prefix that sets it (`cmake -E env ...`), empty in a normal build.
set(RUMEX_SANITIZER_ENVIRONMENT "")
set(RUMEX_SANITIZER_LAUNCHER "")
set(RUMEX_FUZZ_COVERAGE_FLAGS "")

# rumex_fuzz_coverage(TARGET...): in the fuzzer build, libFuzzer's coverage
# hooks on these targets only: the code the harnesses explore (the readers,
# the option parser). Everywhere else they only slowed the suite (the
# coupled search's comparisons 3x under trace-cmp); that code still runs
# under ASan + UBSan inside the harnesses, unguided.
function(rumex_fuzz_coverage)
  foreach(target IN LISTS ARGN)
    target_compile_options(${target} PRIVATE ${RUMEX_FUZZ_COVERAGE_FLAGS})
  endforeach()
endfunction()

if(RUMEX_SANITIZE STREQUAL "")
  return()
endif()

set(suppressions ${PROJECT_SOURCE_DIR}/tests/sanitizer_suppressions)
set(address_environment
  "ASAN_OPTIONS=detect_stack_use_after_return=1:strict_string_checks=1:check_initialization_order=1"
  "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1"
  "LSAN_OPTIONS=suppressions=${suppressions}/lsan.supp:print_suppressions=0")
if(RUMEX_SANITIZE STREQUAL "address")
  # float-cast-overflow is not part of gcc's "undefined" group; a double too
  # large for an int is exactly the bug class of user-given seconds and counts.
  set(RUMEX_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
  set(RUMEX_SANITIZER_ENVIRONMENT ${address_environment})
elseif(RUMEX_SANITIZE STREQUAL "thread")
  set(RUMEX_SANITIZER_FLAGS -fsanitize=thread)
  set(RUMEX_SANITIZER_ENVIRONMENT
    "TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=${suppressions}/tsan.supp:print_suppressions=0")
elseif(RUMEX_SANITIZE STREQUAL "fuzzer")
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RUMEX_SANITIZE=fuzzer needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
  endif()
  # One build for the whole suite under ASan + UBSan and for the fuzzers:
  # the libraries named with rumex_fuzz_coverage get coverage hooks
  # (fuzzer-no-link); only the harnesses link libFuzzer's main
  # (tests/fuzz/CMakeLists.txt).
  set(RUMEX_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
  set(RUMEX_FUZZ_COVERAGE_FLAGS -fsanitize=fuzzer-no-link)
  add_link_options(-fsanitize=fuzzer-no-link)
  set(RUMEX_SANITIZER_ENVIRONMENT ${address_environment})
else()
  message(FATAL_ERROR "RUMEX_SANITIZE must be empty, address, thread or fuzzer, not '${RUMEX_SANITIZE}'")
endif()

# -O1 after the build type's -O3: instrumented code that compiles and runs
# several times faster than at -O0. -g1 (line tables only) is all a finding's
# stack needs, functions and file:line, and compiles faster than -g (the CLI
# test, the heaviest file: 31 s instead of 45 s, half the object).
list(APPEND RUMEX_SANITIZER_FLAGS -O1 -g1 -fno-omit-frame-pointer)
set(RUMEX_SANITIZER_LAUNCHER ${CMAKE_COMMAND} -E env ${RUMEX_SANITIZER_ENVIRONMENT})
add_compile_options(${RUMEX_SANITIZER_FLAGS})
add_link_options(${RUMEX_SANITIZER_FLAGS})
message(STATUS "rumex: sanitizer build (${RUMEX_SANITIZE}), generated modules instrumented: ${RUMEX_SANITIZE_GENERATED}")
