# Benchmarks are programs, built by the default build; figures go to RESULTS.md.
add_executable(generator_bench generator_bench.cpp)
target_link_libraries(generator_bench PRIVATE rumex::generator)
target_include_directories(generator_bench PRIVATE ${PROJECT_SOURCE_DIR}/generated)
