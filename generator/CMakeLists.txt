# The symbolic-expression generator: a library and (with models/) rumex-gen.
set(template_files
  ${PROJECT_SOURCE_DIR}/templates/rumex_nlp.h
  ${PROJECT_SOURCE_DIR}/templates/special_functions.c
  ${PROJECT_SOURCE_DIR}/templates/module.h.in
  ${PROJECT_SOURCE_DIR}/templates/module.c.in
  ${PROJECT_SOURCE_DIR}/templates/function.c.in
  ${PROJECT_SOURCE_DIR}/templates/function_declaration.h.in
  ${PROJECT_SOURCE_DIR}/templates/pattern_getters.c.in
  ${PROJECT_SOURCE_DIR}/templates/pattern_getters.h.in
  ${PROJECT_SOURCE_DIR}/templates/descriptor.c.in)
set(embedded ${CMAKE_CURRENT_BINARY_DIR}/templates_embedded.cpp)
add_custom_command(
  OUTPUT ${embedded}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded} "-DTEMPLATE_FILES=${template_files}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_templates.cmake
  DEPENDS ${template_files} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_templates.cmake
  COMMENT "Embedding templates/ into the generator"
  VERBATIM)

add_library(rumex_generator STATIC
  src/expr.cpp
  src/expr_functions.cpp
  src/ops.cpp
  src/special_functions.cpp
  src/derivatives.cpp
  src/function.cpp
  src/tape.cpp
  src/templates.cpp
  src/c_emitter.cpp
  src/nlp.cpp
  src/generator_cli.cpp
  src/c_loader.cpp
  ${embedded})
target_include_directories(rumex_generator PUBLIC include)
# special_functions.c is compiled into the interpreter from its template.
target_include_directories(rumex_generator PRIVATE ${PROJECT_SOURCE_DIR}/templates)
target_link_libraries(rumex_generator PUBLIC fmt::fmt PRIVATE ${CMAKE_DL_LIBS})
list(JOIN RUMEX_GENERATED_C_FLAGS " " generated_c_flags)
target_compile_definitions(rumex_generator PRIVATE
  "RUMEX_GENERATED_C_FLAGS=\"${generated_c_flags}\""
  "RUMEX_C_COMPILER=\"${CMAKE_C_COMPILER}\"")
add_library(rumex::generator ALIAS rumex_generator)
