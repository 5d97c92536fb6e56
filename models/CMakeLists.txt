# Models written with the generator API, and the rumex-gen command over them.
add_library(rumex_models STATIC
  catalog.cpp
  bicycle/bicycle.cpp
  hs071/hs071.cpp
  ocp/dubins_reference.cpp
  ocp/multiple_shooting.cpp
  dubins_segment/dubins_segment.cpp
  unicycle/unicycle.cpp
  unicycle_accel/unicycle_accel.cpp)
target_include_directories(rumex_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rumex_models PUBLIC rumex::generator)

add_executable(rumex-gen rumex_gen_main.cpp)
target_link_libraries(rumex-gen PRIVATE rumex_models)
