// What every rumex fuzz harness shares: a fresh temporary folder per input
// (the readers take paths), and the rule for exceptions. Our documented
// errors (rumex::io::InputError, std::invalid_argument) with a message are the
// expected answer to bad input; any other exception, an empty message, a
// crash or a sanitizer report is a finding, and abort() makes libFuzzer keep
// the input.
#pragma once

#include <stdlib.h>

#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "rumex/io/field_csv.hpp"

namespace rumex::fuzz {

// A folder under $TMPDIR, removed with everything in it when the object goes.
class TempFolder {
 public:
  TempFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "rumex-fuzz-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) abort();  // the machine, not the input: stop
    path_ = pattern;
  }
  ~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

  std::filesystem::path write(const std::string& name, std::string_view bytes) const {
    const auto file = path_ / name;
    std::ofstream(file, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return file;
  }

 private:
  std::filesystem::path path_;
};

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "rumex fuzz finding: %s\n", what.c_str());
  abort();
}

// Runs `body`; returns normally for success or a documented error whose
// message passes `message_ok`, and aborts for anything else.
template <typename Body, typename MessageOk>
void expect_documented_errors(Body&& body, MessageOk&& message_ok) {
  try {
    body();
  } catch (const io::InputError& e) {
    if (!message_ok(std::string(e.what()))) finding(std::string("InputError with a bad message: ") + e.what());
  } catch (const std::invalid_argument& e) {
    if (!message_ok(std::string(e.what()))) finding(std::string("invalid_argument with a bad message: ") + e.what());
  } catch (const std::exception& e) {
    finding(std::string("undocumented exception: ") + e.what());
  } catch (...) {
    finding("an exception that is not a std::exception");
  }
}

}  // namespace rumex::fuzz
