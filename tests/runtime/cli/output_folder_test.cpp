// The output folder: all of a run's files or none, a reused folder holds only
// the new run's files, folders rumex did not write are never replaced, and a
// figure converter that hangs is stopped.
#include <catch2/catch.hpp>
#include <stdlib.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "../../support/cli_runner.hpp"
#include "output_folder.hpp"

namespace fs = std::filesystem;
using namespace rumex::test;
using rumex::cli::OutputFolder;

namespace {

std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) files[entry.path().filename().string()] = read(entry.path());
  return files;
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// $PATH with `dir` first, for the lifetime of the object.
struct PathPrefix {
  std::string old;
  explicit PathPrefix(const fs::path& dir) : old(getenv("PATH") ? getenv("PATH") : "") {
    setenv("PATH", (dir.string() + ":" + old).c_str(), 1);
  }
  ~PathPrefix() { setenv("PATH", old.c_str(), 1); }
};

}  // namespace

TEST_CASE("a failure while writing leaves the earlier folder as it was and no temporary beside it", "[cli][output]") {
  const fs::path dir = fresh_folder();
  OutputFolder first(dir / "out");
  first.add("plan.json", "{\"run\": 1}\n");
  first.add("tour.csv", "index,x,y,heading\n");
  std::ostringstream warnings;
  first.write_all(warnings);
  const auto before = contents(dir / "out");

  OutputFolder second(dir / "out");
  second.add("plan.json", "{\"run\": 2}\n");          // written first (names in order) ...
  const std::string too_long = std::string(300, 'z').append(".csv");
  second.add(too_long, "x\n");  // ... then a name no file system takes
  CHECK_THROWS_WITH(second.write_all(warnings), Catch::Contains("cannot write the file") &&
                                                    Catch::Contains("is left as it was"));
  CHECK(contents(dir / "out") == before);
  CHECK(entries(dir) == 1);  // only out/
  fs::remove_all(dir);
}

TEST_CASE("a plan written into an earlier run's folder does not keep that run's metrics and log", "[cli][output]") {
  const fs::path dir = fresh_folder();
  const fs::path out = dir / "out";
  OutputFolder run(out);
  for (const char* name : {"plan.json", "tour.csv", "metrics.json", "log.csv", "timeseries.svg"}) run.add(name, "run\n");
  std::ostringstream warnings;
  run.write_all(warnings);
  const auto field = write(dir, "field.csv", "x,y\n0,0\n3,1\n1,3\n");
  const CommandRun r = run_rumex_command({"plan", field.string(), "--out", out.string(), "--quiet"});
  INFO(r.err);
  REQUIRE(r.code == 0);
  CHECK(fs::exists(out / "tour.csv"));
  CHECK(read(out / "tour.csv") != "run\n");
  CHECK_FALSE(fs::exists(out / "metrics.json"));
  CHECK_FALSE(fs::exists(out / "log.csv"));
  CHECK_FALSE(fs::exists(out / "timeseries.svg"));
  CHECK(fs::exists(out / rumex::cli::kOutputMarker));
  CHECK(entries(dir) == 2);  // field.csv and out/
  fs::remove_all(dir);
}

TEST_CASE("a file in the way of an output file no longer blocks the run", "[cli][output]") {
  // tour.csv as a folder inside an earlier output folder: once a late failure
  // that had already replaced plan.json; now the whole folder is replaced.
  const fs::path dir = fresh_folder();
  const fs::path out = dir / "out";
  fs::create_directories(out / "tour.csv");
  write(out, rumex::cli::kOutputMarker, "");
  OutputFolder folder(out);
  folder.add("plan.json", "{}\n");
  folder.add("tour.csv", "index,x,y,heading\n");
  std::ostringstream warnings;
  folder.write_all(warnings);
  CHECK(fs::is_regular_file(out / "tour.csv"));
  CHECK(entries(dir) == 1);
  fs::remove_all(dir);
}

TEST_CASE("folders rumex did not write are refused, and those it wrote before the marker are replaced", "[cli][output]") {
  const fs::path dir = fresh_folder();
  fs::create_directories(dir / "photos");
  write(dir / "photos", "holiday.jpg", "jpeg");
  CHECK_THROWS_WITH(OutputFolder(dir / "photos").check_replaceable(),
                    Catch::Contains("is not a rumex output folder") && Catch::Contains("'holiday.jpg'"));
  CHECK(read(dir / "photos" / "holiday.jpg") == "jpeg");
  write(dir, "notes.txt", "mine");
  CHECK_THROWS_WITH(OutputFolder(dir / "notes.txt").check_replaceable(), Catch::Contains("is not a folder"));

  fs::create_directories(dir / "old_run");  // from a rumex without the marker
  for (const char* name : {"plan.json", "tour_decoupled.csv", "map.png", "metrics.json"}) write(dir / "old_run", name, "x");
  CHECK_NOTHROW(OutputFolder(dir / "old_run").check_replaceable());
  fs::create_directories(dir / "empty");
  CHECK_NOTHROW(OutputFolder(dir / "empty").check_replaceable());
  CHECK_NOTHROW(OutputFolder(dir / "not_yet").check_replaceable());
  fs::remove_all(dir);
}

TEST_CASE("an rsvg-convert that never ends is stopped: a warning, no PNG, no temporary", "[cli][output][render]") {
  const fs::path dir = fresh_folder();
  fs::create_directories(dir / "bin");
  const fs::path fake = write(dir / "bin", "rsvg-convert", "#!/bin/sh\nsleep 600\n");
  fs::permissions(fake, fs::perms::owner_all);
  const PathPrefix path(dir / "bin");
  OutputFolder folder(dir / "out", 0.2);
  folder.add("map.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"/>\n");
  std::ostringstream warnings;
  const std::string written = folder.write_all(warnings);
  CHECK_THAT(warnings.str(), Catch::Contains("rsvg-convert took longer than 0.2 s and was stopped"));
  CHECK_THAT(written, !Catch::Contains("map.png"));
  CHECK(fs::exists(dir / "out" / "map.svg"));
  CHECK(contents(dir / "out").size() == 2);  // map.svg and the marker: no map.png, no map.png.tmp
  fs::remove_all(dir);
}

TEST_CASE("a failing rsvg-convert costs the PNG only", "[cli][output][render]") {
  const fs::path dir = fresh_folder();
  fs::create_directories(dir / "bin");
  const fs::path fake = write(dir / "bin", "rsvg-convert", "#!/bin/sh\necho partial > \"$2\"\nexit 1\n");
  fs::permissions(fake, fs::perms::owner_all);
  const PathPrefix path(dir / "bin");
  OutputFolder folder(dir / "out");
  folder.add("map.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\"/>\n");
  std::ostringstream warnings;
  folder.write_all(warnings);
  CHECK_THAT(warnings.str(), Catch::Contains("rsvg-convert failed"));
  CHECK(contents(dir / "out").size() == 2);
  fs::remove_all(dir);
}

TEST_CASE("the temporary folder of a rumex killed before its swap is removed by the next run", "[cli][output]") {
  const fs::path dir = fresh_folder();
  // PIDs stay below 2^22 on Linux: this one is no running process.
  const fs::path stale = dir / ".out.rumex-new-99999999";
  fs::create_directories(stale);
  write(stale, "plan.json", "half\n");
  fs::create_directories(dir / ".other.rumex-new-99999999");  // another folder's: not ours to judge
  OutputFolder folder(dir / "out");
  folder.add("plan.json", "{}\n");
  std::ostringstream warnings;
  folder.write_all(warnings);
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(dir / ".other.rumex-new-99999999"));
  CHECK(fs::exists(dir / "out" / "plan.json"));
  fs::remove_all(dir);
}

TEST_CASE("an output folder that cannot be made is refused before any work and the message names --out", "[cli][output][errors]") {
  const fs::path dir = fresh_folder();
  const fs::path small_field = fs::path(RUMEX_SOURCE_DIR) / "data" / "small_field.csv";
  write(dir, "afile", "not a folder\n");
  const fs::path rumex_folder = dir / "earlier";
  const CommandRun earlier = run_rumex_command({"plan", small_field.string(), "--out", rumex_folder.string(), "--quiet"});
  REQUIRE(earlier.code == 0);
  const fs::path cwd = fs::current_path();
  const std::vector<std::pair<std::string, std::string>> cases{
      {(dir / "afile" / "sub").string(), "is not a folder"},
      {"/proc/rumex-out", "cannot be written"},
      {rumex_folder.string(), "the current folder or holds it"},
      {dir.string(), "the current folder or holds it"}};
  for (const auto& [out, message] : cases) {
    INFO(out);
    fs::current_path(rumex_folder);  // rumex run from inside an earlier output folder
    const CommandRun r = run_rumex_command({"run", small_field.string(), "--out", out, "--quiet"});
    fs::current_path(cwd);
    CHECK(r.code != 0);
    CHECK_THAT(r.err, Catch::Contains("--out") && Catch::Contains(message));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.out.empty());  // refused before the plan: no summary
  }
  CHECK(fs::exists(rumex_folder / "plan.json"));  // the earlier run's folder as it was
  fs::remove_all(dir);
}
