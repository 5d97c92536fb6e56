// Writing output files so that a reader never sees half of one: the text goes
// to a temporary file beside the target, which is then renamed over it.
#pragma once

#include <filesystem>
#include <string>

namespace rumex::io {

// Throws std::runtime_error naming the file when it cannot be written.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace rumex::io
