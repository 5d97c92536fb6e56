// A command's output files, collected first and written together at the end,
// all or nothing: into a hidden temporary folder beside DIR, which then takes
// DIR's place in one rename (an exchange of the two), so that DIR holds either
// the previous run's files or every file of this run, never a mix, and a
// failure at any point leaves DIR as it was and no temporary behind. SVG
// figures are also rendered to PNG when rsvg-convert is on the PATH; one that
// takes longer than the timeout is killed (a warning, no PNG). A rumex killed
// before the swap leaves its hidden temporary folder behind; the next run
// into the same DIR removes it.
//
// Which folders rumex replaces: DIR may be absent (it is created), empty, or
// a rumex output folder: one holding the marker file `.rumex-output` (written
// into every output folder), or one holding only regular files with names
// rumex writes (folders from before the marker). Anything else is refused,
// so rumex never deletes files it did not write.
#pragma once

#include <filesystem>
#include <map>
#include <ostream>
#include <string>

namespace rumex::cli {

inline constexpr const char* kOutputMarker = ".rumex-output";

class OutputFolder {
 public:
  explicit OutputFolder(std::filesystem::path dir, double render_timeout_s = 30.0);

  // Throws io::InputError naming DIR if it exists and may not be replaced
  // (see above). Commands call it before any work; write_all again.
  void check_replaceable() const;

  void add(const std::string& name, std::string text) { files_[name] = std::move(text); }
  void set_render_timeout(double seconds) { render_timeout_s_ = seconds; }

  // Writes every file, the marker and the PNGs into the temporary folder and
  // swaps it into place; returns what was written, one path per line, for
  // the report. Throws (and leaves DIR untouched) if anything fails.
  std::string write_all(std::ostream& warnings) const;

 private:
  std::filesystem::path sibling(const std::string& tag) const;

  std::filesystem::path dir_;
  double render_timeout_s_;
  std::map<std::string, std::string> files_;
};

}  // namespace rumex::cli
