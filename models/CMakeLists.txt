# Models written with the generator API, and the rumex-gen command over them.
# Every model's folder is found by itself: a new model is its folder and its
# line in catalog.cpp, nothing here.
file(GLOB model_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(rumex_models STATIC catalog.cpp ${model_sources})
target_include_directories(rumex_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/templates)
target_link_libraries(rumex_models PUBLIC rumex::generator)

add_executable(rumex-gen rumex_gen_main.cpp)
target_link_libraries(rumex-gen PRIVATE rumex_models)
