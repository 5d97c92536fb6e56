# Writes OUTPUT, a C++ source holding every file in TEMPLATE_FILES as a string,
# so that rumex-gen carries its templates and needs no source tree at run time.
# Run as: cmake -DOUTPUT=... -DTEMPLATE_FILES="a;b" -P embed_templates.cmake
set(body "")
foreach(path IN LISTS TEMPLATE_FILES)
  get_filename_component(name "${path}" NAME)
  file(READ "${path}" text)
  string(APPEND body "    {\"${name}\", R\"rumex_template(${text})rumex_template\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp"
"// Generated at build time from templates/ by embed_templates.cmake.\n"
"#include \"rumex/gen/templates.hpp\"\n\n"
"namespace rumex::gen::detail {\n"
"const std::vector<EmbeddedTemplate>& embedded_templates() {\n"
"  static const std::vector<EmbeddedTemplate> templates = {\n${body}  };\n"
"  return templates;\n"
"}\n"
"}  // namespace rumex::gen::detail\n")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
