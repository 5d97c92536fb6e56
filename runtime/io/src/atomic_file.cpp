#include "rumex/io/atomic_file.hpp"

#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace rumex::io {

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  std::string name = ".";  // hidden, beside the target, so the rename stays on one file system
  name += path.filename().string();
  name += ".tmp";
  name += std::to_string(getpid());
  const auto temporary = path.parent_path() / name;
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out.flush()) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw std::runtime_error(path.string() + ": cannot write the file");
    }
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace rumex::io
