// Compile-and-dlopen of emitted C for tests and benchmarks.
#include "rumex/gen/c_loader.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rumex::gen {
namespace {

std::string run_and_capture(const std::string& command, int& status) {
  std::string output;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("cannot run: " + command);
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  status = pclose(pipe);
  return output;
}

}  // namespace

LoadedCModule::LoadedCModule(const std::vector<EmittedFile>& files) {
  std::string pattern = (std::filesystem::temp_directory_path() / "rumex-c-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot create a temporary folder");
  folder_ = pattern;

  std::string sources;
  for (const EmittedFile& f : files) {
    std::ofstream(folder_ / f.name, std::ios::binary) << f.text;
    if (f.name.ends_with(".c")) sources += " '" + (folder_ / f.name).string() + "'";
  }
  const auto library = folder_ / "module.so";
  const std::string command = fmt::format("'{}' {} -shared -fPIC -o '{}'{} -lm", RUMEX_C_COMPILER,
                                          RUMEX_GENERATED_C_FLAGS, library.string(), sources);
  int status = 0;
  const std::string output = run_and_capture(command, status);
  if (status != 0) throw std::runtime_error("compiling generated C failed:\n" + command + "\n" + output);
  if (!output.empty()) throw std::runtime_error("compiler printed diagnostics for generated C:\n" + output);

  handle_ = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) throw std::runtime_error(std::string("dlopen failed: ") + dlerror());
}

LoadedCModule::~LoadedCModule() {
  if (handle_ != nullptr) dlclose(handle_);
  std::error_code ignored;
  std::filesystem::remove_all(folder_, ignored);
}

void* LoadedCModule::symbol(const std::string& name) const {
  void* address = dlsym(handle_, name.c_str());
  if (address == nullptr) throw std::runtime_error("generated module has no symbol " + name);
  return address;
}

}  // namespace rumex::gen
