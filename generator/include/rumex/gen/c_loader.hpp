// Compiles freshly emitted C with the project's generated-C flags into a shared
// object and loads it, so tests and benchmarks can call code emitted moments
// earlier. A development tool: robots link the checked-in generated/ instead.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "rumex/gen/c_emitter.hpp"

namespace rumex::gen {

class LoadedCModule {
 public:
  // Writes `files` into a fresh temporary folder, compiles every .c among them
  // with `-std=c99 -Wall -Wextra -pedantic -Werror -O2 -shared -fPIC` and loads
  // the result. Throws std::runtime_error with the compiler's output on failure.
  explicit LoadedCModule(const std::vector<EmittedFile>& files);
  ~LoadedCModule();
  LoadedCModule(const LoadedCModule&) = delete;
  LoadedCModule& operator=(const LoadedCModule&) = delete;

  // The address of an exported symbol; throws if it is missing.
  void* symbol(const std::string& name) const;
  template <class T>
  T function(const std::string& name) const {
    return reinterpret_cast<T>(symbol(name));
  }

  const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path folder_;
  void* handle_ = nullptr;
};

}  // namespace rumex::gen
