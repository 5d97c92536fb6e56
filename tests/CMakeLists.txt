# Tests mirror the tree: tests/generator for generator/, tests/runtime for runtime/.
find_package(Catch2 2.13 REQUIRED)
find_package(Threads REQUIRED)
include(Catch)

add_library(rumex_catch_main OBJECT catch_main.cpp)
target_link_libraries(rumex_catch_main PUBLIC Catch2::Catch2)
# Catch's runner is not what the tests measure: compiled unoptimised, its
# 18 000 lines took 24-33 s of each build instead of a few.
set_source_files_properties(catch_main.cpp PROPERTIES COMPILE_OPTIONS -O0)

# Catch2's single header, parsed once for all test files instead of in each
# (about 1.3 s a file, 54 files, three builds in CI): a precompiled header
# the test executables reuse. Its own target because catch_main must define
# CATCH_CONFIG_MAIN before the header; an executable (a runner without
# tests) because a header precompiled for a library (-fPIC) is refused by
# executables (-fPIE).
add_executable(rumex_catch_header catch_header.cpp $<TARGET_OBJECTS:rumex_catch_main>)
target_link_libraries(rumex_catch_header PRIVATE Catch2::Catch2)
target_precompile_headers(rumex_catch_header PRIVATE <catch2/catch.hpp>)

# Every test executable, so a build can ask for just them (the TSan step of
# scripts/run-tests.sh, which needs none of the tools).
add_custom_target(rumex_test_executables)

# One test executable per area; every TEST_CASE becomes its own ctest test.
# THREADS names the tests that run threads, for the ThreadSanitizer build
# (RUMEX_SANITIZE=thread), which runs exactly those: a Catch test spec such
# as "[threads]" or "~[long]", or "*" when every test may (each coupled plan
# searches on two threads). An executable without THREADS is single-threaded throughout.
function(rumex_add_test_executable name)
  cmake_parse_arguments(arg "" "THREADS" "SOURCES;LIBRARIES;DEFINITIONS;INCLUDE_DIRECTORIES" ${ARGN})
  set(spec "")
  if(RUMEX_SANITIZE STREQUAL "thread")
    if(NOT arg_THREADS)
      message(STATUS "rumex: ${name} runs no threads: not in the ThreadSanitizer build")
      return()
    endif()
    if(NOT arg_THREADS STREQUAL "*")
      set(spec TEST_SPEC ${arg_THREADS})
    endif()
    message(STATUS "rumex: ThreadSanitizer runs ${name} tests matching ${arg_THREADS}")
  endif()
  add_executable(${name} ${arg_SOURCES} $<TARGET_OBJECTS:rumex_catch_main>)
  target_link_libraries(${name} PRIVATE Catch2::Catch2 ${arg_LIBRARIES})
  target_precompile_headers(${name} REUSE_FROM rumex_catch_header)
  target_compile_definitions(${name} PRIVATE ${arg_DEFINITIONS})
  target_include_directories(${name} PRIVATE ${arg_INCLUDE_DIRECTORIES})
  add_dependencies(rumex_test_executables ${name})
  # Catch discovers and ctest runs the tests through this prefix: in a
  # sanitizer build it sets the sanitizers' options (cmake/sanitize.cmake).
  set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR "${RUMEX_SANITIZER_LAUNCHER}")
  catch_discover_tests(${name} TEST_PREFIX "${name}: " ${spec})
endfunction()

rumex_add_test_executable(generator_tests
  SOURCES
    generator/expression_graph_test.cpp
    generator/derivatives_test.cpp
    generator/c_emission_test.cpp
    generator/generated_files_test.cpp
    generator/generator_cli_test.cpp
    generator/nlp_problem_test.cpp
    generator/shooting_model_test.cpp
  LIBRARIES rumex::generator rumex_models
  DEFINITIONS "RUMEX_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")

rumex_add_test_executable(runtime_linsolve_tests
  SOURCES runtime/linsolve/sparse_ldlt_test.cpp
  THREADS "[threads]"
  LIBRARIES rumex::linsolve Eigen3::Eigen Threads::Threads)

rumex_add_test_executable(runtime_nlp_tests
  SOURCES runtime/nlp/ipopt_solver_test.cpp runtime/nlp/linear_solver_test.cpp
  THREADS "[threads]"
  LIBRARIES rumex::nlp rumex_generated_hs071 Threads::Threads)

rumex_add_test_executable(runtime_dubins_tests
  SOURCES runtime/dubins/dubins_test.cpp
  LIBRARIES rumex::dubins
  DEFINITIONS "RUMEX_TEST_DATA_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/data\"")

rumex_add_test_executable(runtime_freespace_tests
  SOURCES
    runtime/freespace/free_space_test.cpp
    runtime/freespace/free_space_property_test.cpp
    runtime/freespace/exact_geometry_test.cpp
  THREADS "[threads]"
  LIBRARIES rumex::freespace Eigen3::Eigen Threads::Threads
  # The exact geometry is tested on its own, through the library's internal headers.
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/runtime/freespace/src)

rumex_add_test_executable(runtime_detour_tests
  SOURCES runtime/detour/detour_test.cpp runtime/detour/detour_property_test.cpp
  THREADS "[threads]"
  LIBRARIES rumex::detour Threads::Threads)

# The build's variants (RUMEX_MODULE_VARIANTS), comma-separated, so the
# registry test can check each is there with its settings.
list(JOIN RUMEX_MODULE_VARIANTS "," variants_text)
rumex_add_test_executable(runtime_modules_tests
  SOURCES runtime/modules/registry_test.cpp
  LIBRARIES rumex::modules rumex::nmpc
  DEFINITIONS "RUMEX_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"" "RUMEX_MODULE_VARIANTS=\"${variants_text}\"")

rumex_add_test_executable(runtime_nmpc_tests
  SOURCES
    runtime/nmpc/dubins_reference_test.cpp
    runtime/nmpc/unicycle_ocp_test.cpp
    runtime/nmpc/generated_reentrancy_test.cpp
    runtime/nmpc/nmpc_controller_test.cpp
    runtime/nmpc/tour_follower_test.cpp
    runtime/nmpc/tour_follower_dwell_test.cpp
    runtime/nmpc/tour_follower_approach_test.cpp
    runtime/nmpc/tour_follower_retry_test.cpp
    runtime/nmpc/module_contract_test.cpp
  THREADS "[threads]"
  LIBRARIES rumex::nlp rumex::nmpc rumex::dubins rumex::freespace rumex::modules rumex_generated_dubins_segment
    rumex_generated_unicycle Threads::Threads)

rumex_add_test_executable(runtime_estimation_tests
  SOURCES runtime/estimation/state_estimator_test.cpp
  LIBRARIES rumex::estimation rumex::sim rumex_generated_unicycle)

rumex_add_test_executable(runtime_sim_tests
  SOURCES runtime/sim/closed_loop_test.cpp runtime/sim/faults_test.cpp runtime/sim/cost_shape_test.cpp
  LIBRARIES rumex::sim rumex_generated_unicycle rumex_generated_unicycle_accel)

rumex_add_test_executable(runtime_dtsp_tests
  SOURCES runtime/dtsp/planner_test.cpp runtime/dtsp/search_parts_test.cpp runtime/dtsp/exact_test.cpp
    runtime/dtsp/free_space_plan_test.cpp runtime/dtsp/turning_bound_test.cpp
    runtime/dtsp/live_tour_test.cpp
  # [long]: the exact-optimum and bound comparisons over many fields. The
  # bounds run no threads, and the coupled search they repeat is the one the
  # shorter tests run under ThreadSanitizer; there they took 717 of the
  # suite's 1068 s of test time (session 15). [one-thread]: a search told
  # to run on one.
  THREADS "~[long]~[one-thread]"
  LIBRARIES rumex::dtsp
  # The search parts are tested on their own, through the library's internal headers.
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/runtime/dtsp/src)

rumex_add_test_executable(runtime_mission_tests
  SOURCES runtime/mission/drive_test.cpp runtime/mission/plan_test.cpp runtime/mission/reachability_test.cpp
    runtime/mission/half_planes_test.cpp
    runtime/mission/geometry_test.cpp runtime/mission/throughput_test.cpp runtime/mission/constraint_check_test.cpp
    runtime/mission/bicycle_model_test.cpp runtime/mission/live_mission_test.cpp runtime/mission/coverage_test.cpp
    runtime/mission/exploration_test.cpp
  THREADS "~[bicycle]"  # the bicycle's tests plan nothing: one thread
  LIBRARIES rumex::mission rumex_generated_unicycle rumex_generated_unicycle_accel rumex_generated_bicycle)

rumex_add_test_executable(runtime_geo_tests
  SOURCES runtime/geo/local_frame_test.cpp
  LIBRARIES rumex::geo)

rumex_add_test_executable(runtime_io_tests
  SOURCES runtime/io/field_file_test.cpp runtime/io/log_csv_test.cpp
  LIBRARIES rumex::io rumex_generated_unicycle rumex_generated_unicycle_accel
  # The polygon checks are tested on their own, through the library's internal header.
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/runtime/io/src
  DEFINITIONS "RUMEX_BUNDLED_DATA_DIR=\"${PROJECT_SOURCE_DIR}/data\"")

rumex_add_test_executable(runtime_cli_tests
  SOURCES runtime/cli/plan_command_test.cpp runtime/cli/run_command_test.cpp runtime/cli/run_discovery_test.cpp runtime/cli/bad_input_test.cpp
    runtime/cli/output_folder_test.cpp runtime/cli/skip_unreachable_test.cpp runtime/cli/drive_settings_test.cpp
  THREADS "*"
  LIBRARIES rumex_cli rumex::geo
  DEFINITIONS "RUMEX_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")

# The two tests below run no threads of their own (TSan builds skip them); in
# the ASan build they run through the sanitizer launcher, and the embedding
# project builds with the same compilers and sanitizer flags as the installed
# libraries.
if(RUMEX_SANITIZE STREQUAL "thread")
  return()
endif()

# data/ must be what scripts/make_bundled_fields writes, byte for byte.
add_test(NAME "bundled data: data/ equals what scripts/make_bundled_fields writes"
  COMMAND ${RUMEX_SANITIZER_LAUNCHER} ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:make_bundled_fields> -DDATA=${PROJECT_SOURCE_DIR}/data
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bundled_data -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bundled_data.cmake)

# Embedding: install, find_package(rumex) from a separate project, run its robot loop.
list(JOIN RUMEX_SANITIZER_FLAGS " " embedding_flags)
add_test(NAME "embedding: a separate CMake project finds the installed rumex and drives a robot loop, also with weeds found on the way"
  COMMAND ${RUMEX_SANITIZER_LAUNCHER} ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/embedding/robot_loop
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/embedding "-DFLAGS=${embedding_flags}"
          -DCXX_COMPILER=${CMAKE_CXX_COMPILER} -DC_COMPILER=${CMAKE_C_COMPILER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embedding/check_embedding.cmake)
