#include "output_folder.hpp"

#include <fmt/format.h>
#include <stdio.h>  // renameat2 (glibc 2.28)
#include <fcntl.h>  // AT_FDCWD
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <set>
#include <system_error>

#include "external_tool.hpp"
#include "rumex/io/atomic_file.hpp"
#include "rumex/io/field_csv.hpp"

namespace rumex::cli {
namespace fs = std::filesystem;
namespace {

// The files rumex has written into output folders, marker or not.
bool written_by_rumex(const std::string& name) {
  static const std::set<std::string> names{
      kOutputMarker, "tour.csv",   "plan.json",   "path.csv",       "plan.geojson",   "drive_path.csv",
      "log.csv",     "metrics.json", "map.svg",   "map.png",        "planners.svg",   "planners.png",
      "timeseries.svg", "timeseries.png", "trajectory.geojson"};
  if (names.count(name)) return true;
  const bool other_tour = name.rfind("tour_", 0) == 0 && name.size() > 9 && name.substr(name.size() - 4) == ".csv";
  return other_tour;
}

// Swaps two paths in one step where the file system can (Linux renameat2);
// otherwise moves `to` aside first, which leaves a moment without it.
void swap_into_place(const fs::path& from, const fs::path& to, const fs::path& aside) {
  if (renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(from);  // now the previous folder
    return;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
    throw std::system_error(errno, std::generic_category(), to.string() + ": cannot replace the folder");
  fs::rename(to, aside);
  fs::rename(from, to);
  fs::remove_all(aside);
}

void write_png(const fs::path& folder, const std::string& svg_name, double timeout_s, std::string& written,
               std::ostream& warnings, const fs::path& final_dir) {
  fs::path png_name = svg_name;
  png_name.replace_extension(".png");
  const fs::path tmp = folder / (png_name.string() + ".tmp");
  const ToolOutcome outcome =
      run_with_timeout({"rsvg-convert", "-o", tmp.string(), (folder / svg_name).string()}, timeout_s);
  std::error_code ignored;
  if (outcome == ToolOutcome::kSucceeded) {
    fs::rename(tmp, folder / png_name);
    written += (final_dir / png_name).string() + "\n";
    return;
  }
  fs::remove(tmp, ignored);
  warnings << "rumex: warning: rsvg-convert "
           << (outcome == ToolOutcome::kTimedOut ? fmt::format("took longer than {:g} s and was stopped", timeout_s)
                                                 : std::string("failed"))
           << " on " << (final_dir / svg_name).string() << ": no PNG\n";
}

// The temporary folders of earlier rumex processes that were killed before
// their swap: ".NAME.rumex-new-PID" (or -old-) beside `dir`, PID not running.
void remove_stale_siblings(const fs::path& dir) {
  const fs::path parent = dir.has_parent_path() ? dir.parent_path() : fs::path(".");
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(parent, error)) {
    const std::string name = entry.path().filename().string();
    for (const char* tag : {".rumex-new-", ".rumex-old-"}) {
      std::string prefix = ".";  // appended, not "." + ...: g++ 12 warns falsely (-Wrestrict) on that
      prefix += dir.filename().string();
      prefix += tag;
      if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size()) continue;
      const std::string pid_text = name.substr(prefix.size());
      if (pid_text.find_first_not_of("0123456789") != std::string::npos || pid_text.size() > 9) continue;
      const long pid = std::stol(pid_text);
      if (kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) fs::remove_all(entry.path(), error);
    }
  }
}

}  // namespace

OutputFolder::OutputFolder(fs::path dir, double render_timeout_s) : render_timeout_s_(render_timeout_s) {
  dir = dir.lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();  // "out/" is "out"
  dir_ = dir;
}

fs::path OutputFolder::sibling(const std::string& tag) const {
  const fs::path parent = dir_.has_parent_path() ? dir_.parent_path() : fs::path(".");
  return parent / fmt::format(".{}.rumex-{}-{}", dir_.filename().string(), tag, getpid());
}

void OutputFolder::check_replaceable() const {
  const std::string dir = dir_.string();
  if (dir_.empty()) throw io::InputError("--out: an output folder is needed");
  // Checked before the work rather than found after it: the folder is
  // written beside itself and renamed into place, so it must not hold the
  // folder rumex runs in, and the nearest folder above it that exists must
  // take a new folder (tried with one, removed at once).
  const fs::path target = fs::weakly_canonical(fs::absolute(dir_));
  if (const fs::path inside = fs::current_path().lexically_relative(target);
      !inside.empty() && *inside.begin() != "..")
    throw io::InputError(dir + ": --out is the current folder or holds it; give a folder of its own");
  fs::path above = target.parent_path();
  while (!fs::exists(above) && above.has_parent_path() && above != above.parent_path()) above = above.parent_path();
  if (!fs::is_directory(above))
    throw io::InputError(fmt::format("{}: --out cannot be made: {} is not a folder", dir, above.string()));
  const fs::path trial = above / fmt::format(".rumex-trial-{}", getpid());
  std::error_code error;
  if (!fs::create_directory(trial, error) || error)
    throw io::InputError(fmt::format("{}: --out cannot be written: no folder can be made in {} ({})", dir,
                                     above.string(), error ? error.message() : "it exists"));
  fs::remove(trial, error);
  const fs::file_status status = fs::symlink_status(dir_);
  if (!fs::exists(status)) return;
  if (fs::is_symlink(status))
    throw io::InputError(dir + ": --out is a symbolic link; give the folder itself (rumex replaces it whole)");
  if (!fs::is_directory(status)) throw io::InputError(dir + ": --out exists and is not a folder");
  if (fs::exists(dir_ / kOutputMarker)) return;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir_)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || entry.is_symlink() || !written_by_rumex(name))
      throw io::InputError(fmt::format("{}: --out is not a rumex output folder (no {}, and it holds '{}', which rumex "
                                       "does not write); rumex replaces its output folder whole, so give a new or "
                                       "empty one",
                                       dir, kOutputMarker, name.size() > 40 ? name.substr(0, 40) + "..." : name));
  }
}

std::string OutputFolder::write_all(std::ostream& warnings) const {
  check_replaceable();
  const fs::path fresh = sibling("new");
  std::string written;
  try {
    if (dir_.has_parent_path()) fs::create_directories(dir_.parent_path());
    remove_stale_siblings(dir_);
    fs::remove_all(fresh);  // a leftover of a killed process with our pid
    fs::create_directory(fresh);
    io::write_file_atomically(fresh / kOutputMarker,
                              "This folder was written by rumex, which replaces it whole on its next run into it.\n");
    for (const auto& [name, text] : files_) {
      try {
        io::write_file_atomically(fresh / name, text);
      } catch (const std::exception&) {  // its message names the temporary folder
        throw std::runtime_error((dir_ / name).string() + ": cannot write the file; " + dir_.string() +
                                 " is left as it was");
      }
      written += (dir_ / name).string() + "\n";
    }
    if (on_path("rsvg-convert"))
      for (const auto& [name, text] : files_)
        if (fs::path(name).extension() == ".svg") write_png(fresh, name, render_timeout_s_, written, warnings, dir_);
    if (fs::exists(fs::symlink_status(dir_)))
      swap_into_place(fresh, dir_, sibling("old"));
    else
      fs::rename(fresh, dir_);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(fresh, ignored);
    throw;
  }
  return written;
}

}  // namespace rumex::cli
