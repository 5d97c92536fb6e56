# The runtime: Ipopt and robots, never symbols. One library per pipeline stage.
add_library(rumex_nlp STATIC
  nlp/src/ipopt_solver.cpp
  nlp/src/generated_tnlp.cpp)
target_include_directories(rumex_nlp PUBLIC nlp/include ${PROJECT_SOURCE_DIR}/generated)
target_link_libraries(rumex_nlp PUBLIC PkgConfig::IPOPT)
add_library(rumex::nlp ALIAS rumex_nlp)

# Dubins geometry: shared by the planner (tour lengths) and the controller (segments).
add_library(rumex_dubins STATIC dubins/src/dubins.cpp)
target_include_directories(rumex_dubins PUBLIC dubins/include)
add_library(rumex::dubins ALIAS rumex_dubins)
