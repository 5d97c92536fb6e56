#!/usr/bin/env bash
# The README's test command: install what is missing, then build and run the
# tests, each step through ctest:
#   release  build/       Release, the whole suite, with a build-time module
#                         variant (unicycle_n10)
#   asan     build-asan/  AddressSanitizer + UBSan (clang-14), the whole suite
#                         and a short run of each libFuzzer harness: one
#                         instrumented build for both (a build of its own for
#                         the fuzzers took 4 of CI's 29 minutes)
#   tsan     build-tsan/  ThreadSanitizer (g++), every test that runs threads
# `bash scripts/run-tests.sh asan` runs only that step. Every step runs
# even when one before it failed; the exit code is non-zero if any failed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-debian.sh

steps=("$@")
((${#steps[@]})) || steps=(release asan tsan)

# build_and_test DIR TARGET CMAKE_ARGS...: configure, build TARGET, run ctest.
build_and_test() {
  local dir=$1 target=$2
  shift 2
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" &&
    cmake --build "$dir" -j 2 --target "$target" &&
    (cd "$dir" && ctest --output-on-failure -j 2)
}

failed=()
for step in "${steps[@]}"; do
  start=$SECONDS
  echo "=== run-tests: $step" >&2
  case $step in
    # A module generated at build time with its own horizon and dt, as a
    # user's "change N or dt" makes one (README), registered and tested.
    release) build_and_test build all "-DRUMEX_MODULE_VARIANTS=unicycle_n10=unicycle:10:0.2" ;;
    asan)
      # clang and its runtime (libFuzzer) only for this step.
      bash scripts/setup-debian.sh clang-14 libclang-rt-14-dev &&
        build_and_test build-asan all -DRUMEX_SANITIZE=fuzzer \
          -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 ;;
    tsan) build_and_test build-tsan rumex_test_executables -DRUMEX_SANITIZE=thread ;;
    *) echo "run-tests: unknown step '$step' (release, asan, tsan)" >&2; false ;;
  esac || failed+=("$step")
  echo "=== run-tests: $step took $((SECONDS - start)) s" >&2
done

if ((${#failed[@]})); then
  echo "run-tests: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "run-tests: all passed (${steps[*]})" >&2
