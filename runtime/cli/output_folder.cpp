#include "output_folder.hpp"

#include <unistd.h>

#include <cstdlib>
#include <sys/wait.h>

#include "rumex/io/atomic_file.hpp"

namespace rumex::cli {
namespace {

bool on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string dirs(path);
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::filesystem::path candidate = std::filesystem::path(dirs.substr(start, end - start)) / program;
    if (access(candidate.c_str(), X_OK) == 0) return true;
    start = end + 1;
  }
  return false;
}

// rsvg-convert into a temporary file, renamed into place when it succeeded.
bool render_png(const std::filesystem::path& svg, const std::filesystem::path& png) {
  const std::filesystem::path tmp = png.string() + ".tmp";
  const pid_t pid = fork();
  if (pid == 0) {
    execlp("rsvg-convert", "rsvg-convert", "-o", tmp.c_str(), svg.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    return false;
  }
  std::filesystem::rename(tmp, png);
  return true;
}

}  // namespace

std::string OutputFolder::write_all(std::ostream& warnings) const {
  std::filesystem::create_directories(dir_);
  std::string written;
  for (const auto& [name, text] : files_) {
    io::write_file_atomically(dir_ / name, text);
    written += (dir_ / name).string() + "\n";
  }
  const bool can_render = on_path("rsvg-convert");
  for (const auto& [name, text] : files_) {
    const std::filesystem::path file = dir_ / name;
    if (file.extension() != ".svg" || !can_render) continue;
    std::filesystem::path png = file;
    png.replace_extension(".png");
    if (render_png(file, png)) written += png.string() + "\n";
    else warnings << "rumex: warning: rsvg-convert could not render " << file.string() << "\n";
  }
  return written;
}

}  // namespace rumex::cli
