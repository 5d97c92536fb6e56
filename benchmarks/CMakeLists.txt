# Benchmarks are programs, built by the default build; figures go to RESULTS.md.
add_executable(generator_bench generator_bench.cpp)
target_link_libraries(generator_bench PRIVATE rumex::generator rumex_models)
target_include_directories(generator_bench PRIVATE ${PROJECT_SOURCE_DIR}/generated)

add_executable(nmpc_bench nmpc_bench.cpp)
target_link_libraries(nmpc_bench PRIVATE rumex::sim rumex::modules rumex::mission fmt::fmt)

add_executable(dtsp_bench dtsp_bench.cpp)
target_link_libraries(dtsp_bench PRIVATE rumex::dtsp fmt::fmt)

add_executable(dtsp_exact_bench dtsp_exact_bench.cpp)
target_link_libraries(dtsp_exact_bench PRIVATE rumex::dtsp fmt::fmt)

# The closed loop under slip and localisation noise, as `rumex run` sets it up.
add_executable(noise_sweep noise_sweep.cpp)
target_link_libraries(noise_sweep PRIVATE rumex_cli Threads::Threads)

# Exact free-space checks of Dubins paths on a field with a fence and obstacles.
add_executable(freespace_bench freespace_bench.cpp)
target_link_libraries(freespace_bench PRIVATE rumex::freespace fmt::fmt)

# Detours around obstacles against an independent fine-lattice reference.
add_executable(detour_bench detour_bench.cpp)
target_link_libraries(detour_bench PRIVATE rumex::detour fmt::fmt)

# The coupled planner with a fence and obstacles: blind and with free space.
add_executable(dtsp_obstacles_bench dtsp_obstacles_bench.cpp)
target_link_libraries(dtsp_obstacles_bench PRIVATE rumex::dtsp fmt::fmt)

# `rumex plan` end to end on thousands of weeds: wall time against
# --time-limit, peak memory, seconds per phase (issue 15).
add_executable(plan_scale_bench plan_scale_bench.cpp)
target_link_libraries(plan_scale_bench PRIVATE rumex::dtsp fmt::fmt nlohmann_json::nlohmann_json)
add_dependencies(plan_scale_bench rumex)

add_executable(bound_bench bound_bench.cpp)
target_link_libraries(bound_bench PRIVATE rumex::dtsp fmt::fmt)

add_executable(dense_search_bench dense_search_bench.cpp)
target_link_libraries(dense_search_bench PRIVATE rumex::dtsp fmt::fmt)

# What a weed found on the way costs: LiveTour insertions and removals (issue 16).
add_executable(live_tour_bench live_tour_bench.cpp)
target_link_libraries(live_tour_bench PRIVATE rumex::dtsp rumex::mission fmt::fmt)
