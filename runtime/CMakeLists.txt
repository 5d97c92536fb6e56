# The runtime: Ipopt and robots, never symbols. One library per pipeline stage.

# The build's generated modules by name (rumex/modules/registry.hpp): the
# table is written from RUMEX_NLP_MODULES (the top-level CMakeLists.txt).
set(RUMEX_MODULE_INCLUDES "")
set(RUMEX_MODULE_ENTRIES "")
foreach(module IN LISTS RUMEX_NLP_MODULES)
  string(APPEND RUMEX_MODULE_INCLUDES "#include \"${module}_nlp.h\"\n")
  string(APPEND RUMEX_MODULE_ENTRIES "    {\"${module}\", &${module}_nlp},\n")
endforeach()
configure_file(modules/src/module_table.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/modules/module_table.cpp @ONLY)
add_library(rumex_modules STATIC modules/src/registry.cpp ${CMAKE_CURRENT_BINARY_DIR}/modules/module_table.cpp)
target_include_directories(rumex_modules PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/modules/include> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/generated>
  $<INSTALL_INTERFACE:include> $<INSTALL_INTERFACE:include/rumex/generated>)
list(TRANSFORM RUMEX_NLP_MODULES PREPEND rumex_generated_ OUTPUT_VARIABLE RUMEX_NLP_MODULE_TARGETS)
target_link_libraries(rumex_modules PUBLIC ${RUMEX_NLP_MODULE_TARGETS})
add_library(rumex::modules ALIAS rumex_modules)

# Sparse LDL^T on SuiteSparse (AMD + LDL), speaking MA27's contract; knows no Ipopt.
find_path(SUITESPARSE_INCLUDE_DIR ldl.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(SUITESPARSE_LDL_LIBRARY ldl REQUIRED)
find_library(SUITESPARSE_AMD_LIBRARY amd REQUIRED)
find_library(SUITESPARSE_CONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(rumex_linsolve STATIC
  linsolve/src/symbolic.cpp linsolve/src/ma27_contract.cpp linsolve/src/sparse_ldlt.cpp)
target_include_directories(rumex_linsolve PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/linsolve/include> $<INSTALL_INTERFACE:include> PRIVATE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(rumex_linsolve PRIVATE
  ${SUITESPARSE_LDL_LIBRARY} ${SUITESPARSE_AMD_LIBRARY} ${SUITESPARSE_CONFIG_LIBRARY})
add_library(rumex::linsolve ALIAS rumex_linsolve)

# Ipopt's clock functions, redefined (see ipopt_timers.hpp). Shared, and linked
# ahead of Ipopt, so that its definitions are the ones the process uses.
add_library(rumex_ipopt_timers SHARED ipopt_timers/src/ipopt_timers.cpp)
target_include_directories(rumex_ipopt_timers PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/ipopt_timers/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(rumex_ipopt_timers PRIVATE ${CMAKE_DL_LIBS})
add_library(rumex::ipopt_timers ALIAS rumex_ipopt_timers)

add_library(rumex_nlp STATIC
  nlp/src/ipopt_solver.cpp
  nlp/src/generated_tnlp.cpp
  nlp/src/ode_stepper.cpp
  nlp/src/suitesparse_registration.cpp)
target_include_directories(rumex_nlp PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/nlp/include> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/generated>
  $<INSTALL_INTERFACE:include> $<INSTALL_INTERFACE:include/rumex/generated>)
target_link_libraries(rumex_nlp PUBLIC rumex::ipopt_timers PkgConfig::IPOPT PRIVATE rumex::linsolve)
add_library(rumex::nlp ALIAS rumex_nlp)

# Dubins geometry: shared by the planner (tour lengths) and the controller (segments).
add_library(rumex_dubins STATIC dubins/src/dubins.cpp)
target_include_directories(rumex_dubins PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/dubins/include> $<INSTALL_INTERFACE:include>)
add_library(rumex::dubins ALIAS rumex_dubins)

# Free space: exact collision checks of Dubins paths against the fence and the
# obstacles, through a grid built once. Knows Dubins, not fields or missions.
add_library(rumex_freespace STATIC
  freespace/src/planar.cpp
  freespace/src/piece_shape.cpp
  freespace/src/entry_spans.cpp
  freespace/src/piece_distance.cpp
  freespace/src/grid_index.cpp
  freespace/src/input_checks.cpp
  freespace/src/free_space.cpp
  freespace/src/contact_queries.cpp
  freespace/src/clearance.cpp)
target_include_directories(rumex_freespace PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/freespace/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(rumex_freespace PUBLIC rumex::dubins PRIVATE Eigen3::Eigen)
add_library(rumex::freespace ALIAS rumex_freespace)

# Detours: short free, curvature-bounded chains of Dubins paths around what
# blocks a plain Dubins path. Knows free space, not tours.
add_library(rumex_detour STATIC
  detour/src/free_link.cpp
  detour/src/lattice_search.cpp
  detour/src/refine_chain.cpp
  detour/src/detour.cpp)
target_include_directories(rumex_detour PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/detour/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(rumex_detour PUBLIC rumex::freespace rumex::dubins)
add_library(rumex::detour ALIAS rumex_detour)

# The controller: NMPC on generated OCPs, and the segment-by-segment tour logic.
add_library(rumex_nmpc STATIC
  nmpc/src/ocp_layout.cpp
  nmpc/src/nmpc_controller.cpp
  nmpc/src/tour_follower.cpp)
target_include_directories(rumex_nmpc PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/nmpc/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(rumex_nmpc PUBLIC rumex::nlp rumex::dubins rumex::freespace PRIVATE rumex::detour)
add_library(rumex::nmpc ALIAS rumex_nmpc)

# What the controller believes: a Kalman filter over the generated model's ODE.
add_library(rumex_estimation STATIC estimation/src/state_estimator.cpp)
target_include_directories(rumex_estimation PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/estimation/include> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/generated>
  $<INSTALL_INTERFACE:include> $<INSTALL_INTERFACE:include/rumex/generated>)
target_link_libraries(rumex_estimation PUBLIC Eigen3::Eigen)
add_library(rumex::estimation ALIAS rumex_estimation)

# Closed-loop simulation of a tour: plant, sensors, faults, estimator, follower.
add_library(rumex_sim STATIC sim/src/closed_loop.cpp)
target_include_directories(rumex_sim PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sim/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(rumex_sim PUBLIC rumex::nmpc rumex::estimation)
add_library(rumex::sim ALIAS rumex_sim)

# The global planner: Dubins TSP (coupled, decoupled), Euclidean tour, bound.
add_library(rumex_dtsp STATIC
  dtsp/src/field_checks.cpp
  dtsp/src/euclidean.cpp
  dtsp/src/held_karp.cpp
  dtsp/src/turning_bound.cpp
  dtsp/src/turning_charges.cpp
  dtsp/src/split_tree.cpp
  dtsp/src/dubins_costs.cpp
  dtsp/src/coupled.cpp
  dtsp/src/exact.cpp
  dtsp/src/tour.cpp
  dtsp/src/local_search.cpp
  dtsp/src/kicks.cpp
  dtsp/src/population.cpp
  dtsp/src/remove_reinsert.cpp
  dtsp/src/window_reorder.cpp
  dtsp/src/refine.cpp
  dtsp/src/synthetic_fields.cpp
  dtsp/src/neighbours.cpp
  dtsp/src/free_space_lengths.cpp
  dtsp/src/live_tour.cpp
  dtsp/src/one_core_scope.cpp)
target_include_directories(rumex_dtsp PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/dtsp/include> $<INSTALL_INTERFACE:include>)
# Blocked edges cost their detours when a plan is given free space (PlanOptions::free_space).
target_link_libraries(rumex_dtsp PUBLIC rumex::dubins rumex::detour PRIVATE Threads::Threads)
add_library(rumex::dtsp ALIAS rumex_dtsp)

# The whole mission for a field: plan, drive, check, measure.
add_library(rumex_mission STATIC
  mission/src/geometry.cpp
  mission/src/plan.cpp
  mission/src/reachability.cpp
  mission/src/drive.cpp
  mission/src/live_mission.cpp
  mission/src/live_drive.cpp
  mission/src/coverage.cpp
  mission/src/exploration.cpp
  mission/src/half_planes.cpp
  mission/src/throughput.cpp
  mission/src/metrics.cpp)
target_include_directories(rumex_mission PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/mission/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(rumex_mission PUBLIC rumex::dtsp rumex::sim rumex::freespace PRIVATE fmt::fmt)
add_library(rumex::mission ALIAS rumex_mission)

# WGS84 <-> local metres (UTM via PROJ): the only place that knows PROJ.
pkg_check_modules(PROJ REQUIRED IMPORTED_TARGET proj)
add_library(rumex_geo STATIC geo/src/local_frame.cpp)
target_include_directories(rumex_geo PUBLIC geo/include)
target_link_libraries(rumex_geo PRIVATE PkgConfig::PROJ fmt::fmt)
add_library(rumex::geo ALIAS rumex_geo)

# Pictures of a plan and a run, as SVG.
add_library(rumex_report STATIC report/src/svg.cpp report/src/figures.cpp)
target_include_directories(rumex_report PUBLIC report/include)
target_link_libraries(rumex_report PUBLIC rumex::mission PRIVATE fmt::fmt)
add_library(rumex::report ALIAS rumex_report)

# Files in and out.
add_library(rumex_io STATIC
  io/src/csv_table.cpp
  io/src/field_csv.cpp
  io/src/field_geojson.cpp
  io/src/field_file.cpp
  io/src/json_error_position.cpp
  io/src/polygon_checks.cpp
  io/src/outputs.cpp
  io/src/atomic_file.cpp)
target_include_directories(rumex_io PUBLIC io/include)
target_link_libraries(rumex_io PUBLIC rumex::dtsp rumex::mission rumex::geo PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
add_library(rumex::io ALIAS rumex_io)

# The rumex command line.
add_library(rumex_cli STATIC
  cli/rumex_cli.cpp
  cli/arguments.cpp
  cli/options.cpp
  cli/fault_option.cpp
  cli/progress.cpp
  cli/output_folder.cpp
  cli/external_tool.cpp
  cli/start_pose.cpp
  cli/reachable_weeds.cpp
  cli/loop_report.cpp
  cli/stages.cpp
  cli/live_stage.cpp
  cli/plan_command.cpp
  cli/simulate_command.cpp
  cli/run_command.cpp)
target_include_directories(rumex_cli PUBLIC cli)
target_link_libraries(rumex_cli
  PUBLIC rumex::io rumex::mission rumex::report CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE rumex::modules)
add_executable(rumex cli/rumex_main.cpp)
target_link_libraries(rumex PRIVATE rumex_cli)

# What `cmake --install` puts in place for robot software: the controller and
# the planner with what they need, the generated paper model, and the tools.
include(GNUInstallDirs)
foreach(lib linsolve ipopt_timers nlp dubins freespace detour nmpc estimation sim dtsp modules mission)
  set_target_properties(rumex_${lib} PROPERTIES EXPORT_NAME ${lib})
  install(DIRECTORY ${lib}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(TARGETS rumex_linsolve rumex_ipopt_timers rumex_nlp rumex_dubins rumex_freespace rumex_detour rumex_nmpc rumex_estimation rumex_sim rumex_dtsp rumex_modules rumex_mission
  EXPORT rumexTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS rumex RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# What the fuzzers explore (tests/fuzz): coverage-guided in the fuzzer build.
rumex_fuzz_coverage(rumex_io rumex_geo rumex_cli)
