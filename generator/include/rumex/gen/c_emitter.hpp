// C99 emission: a Function's tape becomes one straight-line C function, and a
// list of Functions becomes one .c/.h pair that includes only <math.h> and the
// ABI header. Output is deterministic: same Functions, same bytes.
#pragma once

#include <string>
#include <vector>

#include "rumex/gen/function.hpp"

namespace rumex::gen {

struct EmittedFile {
  std::string name;  // file name without directory, e.g. "hs071_nlp.c"
  std::string text;
};

// What a module holds besides its functions.
struct CModuleSpec {
  std::string stem;    // file names: <stem>.h and <stem>.c; also the C prefix
  std::string banner;  // one line for the top of both files (no comment markers)
  std::vector<Function> functions;
  std::string data;        // extra C definitions placed before the functions
  std::string descriptor;  // extra C definitions placed after them
  std::string extra_declarations;  // extra header declarations
};

struct EmittedModule {
  EmittedFile header;
  EmittedFile source;
  std::size_t work_size = 0;     // max over the functions
  std::size_t lines_of_code = 0;  // lines of the .c file
};

EmittedModule emit_c_module(const CModuleSpec& spec);

// The upper-case spelling used for a module's macros: "hs071_nlp" -> "HS071_NLP".
std::string c_macro_name(std::string name);

// A double as C source that reads back exactly (17 significant digits).
std::string c_double_literal(double value);

// `static const TYPE NAME[len] = {...};`, or nothing for an empty array.
std::string c_array(const std::string& type, const std::string& name, const std::vector<double>& values);
std::string c_array(const std::string& type, const std::string& name, const std::vector<int>& values);

}  // namespace rumex::gen
