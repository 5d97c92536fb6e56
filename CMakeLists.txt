cmake_minimum_required(VERSION 3.25)
project(rumex VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Plans and drives a weeding robot: Dubins TSP + NMPC with generated derivatives")

# Three worlds that never include each other's headers:
#   generator/  symbols -> C text (knows nothing of robots or Ipopt)
#   generated/  plain C99 that knows only rumex_nlp.h
#   runtime/    Ipopt and robots (knows nothing of symbols)
# models/ is where the first meets a problem: it defines models with the
# generator API, and rumex-gen turns them into generated/.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Installed programs find librumex_ipopt_timers.so next to them.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../lib")
add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:-Wall;-Wextra;-Wpedantic>")

include(cmake/sanitize.cmake)

find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(fmt 9 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# The compile flags generated C must pass: the contract that it is clean C99.
set(RUMEX_GENERATED_C_FLAGS -std=c99 -Wall -Wextra -pedantic -Werror -O2)

# A library from one generated module, <folder>/<stem>.c: generated/ for the
# checked-in ones, the build tree for variants (below).
function(rumex_add_generated_module target folder stem)
  add_library(${target} STATIC ${folder}/${stem}.c)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/generated>
                                              $<BUILD_INTERFACE:${folder}>
                                              $<INSTALL_INTERFACE:include/rumex/generated>)
  target_compile_options(${target} PRIVATE ${RUMEX_GENERATED_C_FLAGS})
  if(RUMEX_SANITIZE AND NOT RUMEX_SANITIZE_GENERATED)
    target_compile_options(${target} PRIVATE -fno-sanitize=all)  # see cmake/sanitize.cmake
  endif()
  target_link_libraries(${target} PUBLIC m)
endfunction()

add_subdirectory(generator)
add_subdirectory(models)
# One library per checked-in module, rumex_generated_<name> for
# generated/<name>_nlp.c (and generated/dubins_segment.c): a model added to
# models/ and regenerated needs no line here. RUMEX_NLP_MODULES lists the
# NLP modules, in name order, for the runtime's registry and the install.
file(GLOB RUMEX_GENERATED_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/generated/*.c)
set(RUMEX_NLP_MODULES "")
foreach(source IN LISTS RUMEX_GENERATED_SOURCES)
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "_nlp$" "" name ${stem})
  rumex_add_generated_module(rumex_generated_${name} ${PROJECT_SOURCE_DIR}/generated ${stem})
  set(RUMEX_MODULE_HEADER_${name} ${PROJECT_SOURCE_DIR}/generated/${stem}.h)
  if(NOT stem STREQUAL name)
    list(APPEND RUMEX_NLP_MODULES ${name})
  endif()
endforeach()

# Variants of the catalog's optimal-control models with other generation
# settings, made by rumex-gen into the build tree at build time and then
# registered, installed and driven like the checked-in modules (rumex run
# --model NAME, nmpc_bench --model NAME). generated/ keeps the catalog.
set(RUMEX_MODULE_VARIANTS "" CACHE STRING
    "Modules to generate at build time, NAME=MODEL:HORIZON:DT;..., e.g. unicycle_n40=unicycle:40:0.05")
set(RUMEX_VARIANT_DIR ${CMAKE_BINARY_DIR}/generated_variants)
foreach(variant IN LISTS RUMEX_MODULE_VARIANTS)
  if(NOT variant MATCHES "^([A-Za-z_][A-Za-z0-9_]*)=([A-Za-z_][A-Za-z0-9_]*):([0-9]+):([0-9.eE+-]+)$")
    message(FATAL_ERROR "RUMEX_MODULE_VARIANTS: '${variant}' is not NAME=MODEL:HORIZON:DT "
                        "(e.g. unicycle_n40=unicycle:40:0.05)")
  endif()
  set(name ${CMAKE_MATCH_1})
  if(TARGET rumex_generated_${name} OR name STREQUAL "rumex")
    message(FATAL_ERROR "RUMEX_MODULE_VARIANTS: a module named ${name} exists already (or is the ABI's rumex_nlp.h)")
  endif()
  # rumex-gen writes its copy of the ABI header too: the same text as
  # generated/rumex_nlp.h (a test checks that one against the generator),
  # which comes first on every include path.
  add_custom_command(
    OUTPUT ${RUMEX_VARIANT_DIR}/${name}_nlp.c ${RUMEX_VARIANT_DIR}/${name}_nlp.h
    BYPRODUCTS ${RUMEX_VARIANT_DIR}/rumex_nlp.h
    COMMAND rumex-gen ${CMAKE_MATCH_2} --horizon ${CMAKE_MATCH_3} --dt ${CMAKE_MATCH_4} --name ${name}
            --out ${RUMEX_VARIANT_DIR}
    DEPENDS rumex-gen
    COMMENT "Generating variant ${name} of ${CMAKE_MATCH_2} (N = ${CMAKE_MATCH_3}, dt = ${CMAKE_MATCH_4} s)"
    VERBATIM)
  rumex_add_generated_module(rumex_generated_${name} ${RUMEX_VARIANT_DIR} ${name}_nlp)
  set(RUMEX_MODULE_HEADER_${name} ${RUMEX_VARIANT_DIR}/${name}_nlp.h)
  list(APPEND RUMEX_NLP_MODULES ${name})
endforeach()
list(SORT RUMEX_NLP_MODULES)
add_subdirectory(runtime)
add_subdirectory(scripts)

# Rewrites generated/ from models/. Commit the result; a test checks it is current.
add_custom_target(regenerate
  COMMAND rumex-gen --all --out ${PROJECT_SOURCE_DIR}/generated
  DEPENDS rumex-gen
  COMMENT "Regenerating generated/ from models/"
  VERBATIM)

# Every generated NLP module, which a robot program links (e.g. the paper's
# model, rumex::generated_unicycle), and the package other CMake projects find.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
foreach(module IN LISTS RUMEX_NLP_MODULES)
  set_target_properties(rumex_generated_${module} PROPERTIES EXPORT_NAME generated_${module})
  install(TARGETS rumex_generated_${module} EXPORT rumexTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(FILES ${RUMEX_MODULE_HEADER_${module}} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rumex/generated)
endforeach()
install(FILES generated/rumex_nlp.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rumex/generated)
install(EXPORT rumexTargets NAMESPACE rumex:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rumex)
configure_package_config_file(runtime/cmake/rumexConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/rumexConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rumex)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rumexConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rumexConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/rumexConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rumex)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(RUMEX_SANITIZE STREQUAL "fuzzer")
  add_subdirectory(tests/fuzz)  # the fuzzer build also runs the suite, under clang's ASan + UBSan
endif()
# Benchmarks measure speed, which an instrumented build does not have.
if(NOT RUMEX_SANITIZE)
  add_subdirectory(benchmarks)
endif()
